/*
 * bench_jsonw.c - time jsonw_doubles on airfoil-like values.
 *
 * Writes 1e6 doubles (the same value mix as bench_numfmt.c: half
 * coordinates in [-0.2, 1], half curvatures of magnitude 1e-2 .. 1e3) as a
 * result-like object of four arrays, five times, and prints the median per
 * number next to numfmt_double alone on the same values, so the writer's
 * overhead is the difference:
 *     bench jsonw ns_per_number=<median> warm=<median> numfmt_only=<median>
 * ns_per_number is the real cost with a fresh ~20 MB buffer each time, which
 * includes the kernel's first-touch page faults (on a VM about as much as
 * the formatting); warm repeats the runs after telling glibc malloc to keep
 * freed memory (mallopt), so the buffer's pages are reused and only the
 * writer's own work is left.
 * Not wired into the Makefile; build by hand, e.g.
 *     cc -O2 -std=c11 -I. bench/bench_jsonw.c api/jsonw.c api/numfmt.c \
 *        core/status.c -lm -o /tmp/bench_jsonw
 * Single-threaded; the value set is fixed by a seed, so runs compare.
 */
#include "api/jsonw.h"
#include "api/numfmt.h"

#include <malloc.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define BENCH_COUNT 1000000 /* values per run */
#define BENCH_ARRAYS 4      /* the values are split into this many arrays */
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

/* One document; returns its length, 0 on failure. */
static size_t
write_once(const double *values)
{
    static const char *const keys[BENCH_ARRAYS] = {"xu", "yu", "xl", "yl"};
    const size_t per = BENCH_COUNT / BENCH_ARRAYS;
    struct jsonw w;
    char *text = NULL;
    size_t len = 0;

    jsonw_init(&w, (size_t)64 << 20);
    jsonw_begin_object(&w);
    for (int a = 0; a < BENCH_ARRAYS; a++) {
        jsonw_key(&w, keys[a]);
        jsonw_doubles(&w, values + (size_t)a * per, per);
    }
    jsonw_end_object(&w);
    if (jsonw_take(&w, &text, &len, NULL) != CF_OK)
        return 0;
    free(text);
    return len;
}

int
main(void)
{
    double *values = malloc(BENCH_COUNT * sizeof *values);
    double ns[BENCH_RUNS], ns_warm[BENCH_RUNS], ns_fmt[BENCH_RUNS];
    uint64_t state = UINT64_C(0x2545f4914f6cdd1d);
    size_t bytes = 0, total = 0;
    char buf[NUMFMT_BUFSIZE];

    if (!values) {
        fprintf(stderr, "bench jsonw: out of memory\n");
        return 1;
    }
    for (long i = 0; i < BENCH_COUNT; i++) {
        double u = (double)(rng_next(&state) >> 11) * 0x1p-53;

        if (i % 2 == 0) {
            values[i] = -0.2 + 1.2 * u;
        } else {
            double mag = pow(10.0, -2.0 + 5.0 * u);
            values[i] = rng_next(&state) >> 63 ? -mag : mag;
        }
    }
    for (int r = 0; r < BENCH_RUNS; r++) {
        double t0 = now_seconds();

        bytes = write_once(values);
        ns[r] = (now_seconds() - t0) * 1e9 / BENCH_COUNT;
        t0 = now_seconds();
        for (long i = 0; i < BENCH_COUNT; i++)
            total += numfmt_double(values[i], buf);
        ns_fmt[r] = (now_seconds() - t0) * 1e9 / BENCH_COUNT;
    }
    /* keep freed blocks in the heap (glibc), so later runs reuse pages */
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    for (int r = 0; r < BENCH_RUNS + 1; r++) {
        double t0 = now_seconds();

        bytes = write_once(values);
        if (r > 0) /* the first run only brings the pages in */
            ns_warm[r - 1] = (now_seconds() - t0) * 1e9 / BENCH_COUNT;
    }
    if (bytes == 0) {
        fprintf(stderr, "bench jsonw: writing failed\n");
        free(values);
        return 1;
    }
    qsort(ns, BENCH_RUNS, sizeof ns[0], compare_doubles);
    qsort(ns_warm, BENCH_RUNS, sizeof ns_warm[0], compare_doubles);
    qsort(ns_fmt, BENCH_RUNS, sizeof ns_fmt[0], compare_doubles);
    printf("bench jsonw ns_per_number=%.1f warm=%.1f numfmt_only=%.1f "
           "bytes=%zu\n",
           ns[BENCH_RUNS / 2], ns_warm[BENCH_RUNS / 2], ns_fmt[BENCH_RUNS / 2],
           bytes);
    free(values);
    return total > 0 ? 0 : 1;
}
