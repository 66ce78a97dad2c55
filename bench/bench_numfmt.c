/*
 * bench_numfmt.c - time numfmt_double on airfoil-like values.
 *
 * Formats 1e6 doubles shaped like smoother output (half coordinates in
 * [-0.2, 1], half curvatures of magnitude 1e-2 .. 1e3, either sign, all at
 * full precision) five times and prints the median per number:
 *     bench numfmt ns_per_number=<median>
 * Single-threaded; the value set is fixed by a seed, so runs compare.
 */
#include "api/numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define BENCH_COUNT 1000000 /* values per run */
#define BENCH_RUNS 5        /* runs; the median is reported */

/* xorshift64*, fixed seed. */
static uint64_t
rng_next(uint64_t *state)
{
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    return *state * UINT64_C(2685821657736338717);
}

/* Uniform in [0, 1) with 53 random bits. */
static double
rng_unit(uint64_t *state)
{
    return (double)(rng_next(state) >> 11) * 0x1p-53;
}

static double
now_seconds(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;

    return (x > y) - (x < y);
}

int
main(void)
{
    double *values = malloc(BENCH_COUNT * sizeof *values);
    double ns[BENCH_RUNS];
    uint64_t state = UINT64_C(0x2545f4914f6cdd1d);
    size_t total = 0; /* keeps the calls observable */
    char buf[NUMFMT_BUFSIZE];

    if (!values) {
        fprintf(stderr, "bench numfmt: out of memory\n");
        return 1;
    }
    for (long i = 0; i < BENCH_COUNT; i++) {
        double u = rng_unit(&state);

        if (i % 2 == 0) {
            values[i] = -0.2 + 1.2 * u; /* coordinate */
        } else {
            double mag = pow(10.0, -2.0 + 5.0 * u); /* curvature */
            values[i] = rng_next(&state) >> 63 ? -mag : mag;
        }
    }
    for (int r = 0; r < BENCH_RUNS; r++) {
        double t0 = now_seconds();

        for (long i = 0; i < BENCH_COUNT; i++)
            total += numfmt_double(values[i], buf);
        ns[r] = (now_seconds() - t0) * 1e9 / BENCH_COUNT;
    }
    qsort(ns, BENCH_RUNS, sizeof ns[0], compare_doubles);
    printf("bench numfmt ns_per_number=%.1f\n", ns[BENCH_RUNS / 2]);
    free(values);
    return total > 0 ? 0 : 1;
}
