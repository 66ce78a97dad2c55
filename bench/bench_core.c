/*
 * bench_core.c - `make bench`: median time of one surface step, CFACS
 * and the two baselines of method.md 6 side by side.
 *
 * Cases: the sc20714 upper surface (n = 103, read from the shipped file)
 * and synthetic noisy surfaces (NACA 0012-like thickness on a cosine
 * grid, rounded to 4 decimals like the UIUC SC(2) files) at n = 250 ..
 * 8000. Each case runs a full-chord step (epsilon 0.01; CFACS with
 * automatic knot reduction) and a 0.2-0.7 segment step with each method:
 * CFACS, the smoothing spline (same epsilon search) and CDISC (lambda
 * 0.5, stopping at the first sweep that reaches epsilon, at most 10000
 * sweeps). The median over repeated runs is printed with the QP solves
 * (spline: values of rho; CDISC: sweeps) and factorizations of one run,
 * as a table and as machine-readable "bench step=... method=... n=...
 * median_ms=..." lines. The ratio time(8000) / time(1000) is printed from
 * the table and, steadier on a noisy machine, from interleaved rounds.
 */
#include "api/airfoil_io.h"
#include "core/baseline.h"
#include "core/smoother.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_REPEAT 201

static double
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Synthetic upper surface: NACA 0012 thickness on a cosine grid with
 * deterministic pseudo-random noise of +-3e-4 chord (an LCG, so every run
 * and machine sees the same data), rounded to 4 decimals like the UIUC
 * SC(2) files. */
static void
synthetic(int n, double *x, double *y)
{
    unsigned long long state = 0x2385u + (unsigned long long)n;
    for (int i = 0; i < n; i++) {
        double xi = 0.5 * (1.0 - cos(M_PI * i / (n - 1)));
        double yt = 0.6 * (0.2969 * sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi +
                           0.2843 * xi * xi * xi - 0.1036 * pow(xi, 4));
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        double u = (double)(state >> 11) / 9007199254740992.0; /* [0,1) */
        x[i] = xi;
        y[i] = round((yt + 3e-4 * (2.0 * u - 1.0)) * 1e4) / 1e4;
    }
    y[0] = 0.0;
    x[0] = 0.0;
}

struct measure {
    double median_ms; /* median over the repeats */
    int qp_solves;    /* of one run (spline: rho values; CDISC: sweeps) */
    int factorizations;
    double eps;       /* achieved */
    int ok;           /* step succeeded */
};

/* The methods timed, in table order. */
enum method { M_CFACS, M_SPLINE, M_CDISC, M_COUNT };
static const char *const method_names[M_COUNT] = {"cfacs",
                                                  "smoothing_spline", "cdisc"};

/* One step of method m on the surface (x, y); the iteration count into
 * *iters (QP solves, rho values or sweeps). */
static enum cf_status
run_once(cf_smoother *sm, const struct cf_airfoil *af, enum method m,
         int segment, double *out, struct cf_step_info *info, int *iters,
         struct cf_error *err)
{
    double x0 = segment ? 0.2 : 0.0, x1 = segment ? 0.7 : 1.0;
    enum cf_status st;
    if (m == M_SPLINE) {
        struct cf_smoothing_spline_settings s;
        cf_smoothing_spline_settings_default(&s);
        s.surface = CF_UPPER;
        s.epsilon = 0.01;
        s.x_start = x0;
        s.x_end = x1;
        st = cf_smoother_smoothing_spline(sm, af, &s, out, info, err);
        *iters = info->qp_solves;
    } else if (m == M_CDISC) {
        struct cf_cdisc_settings s;
        struct cf_cdisc_info ci;
        cf_cdisc_settings_default(&s);
        s.surface = CF_UPPER;
        s.epsilon = 0.01;
        s.sweeps = 10000;
        s.x_start = x0;
        s.x_end = x1;
        st = cf_smoother_cdisc(sm, af, &s, out, info, &ci, err);
        *iters = ci.sweeps;
    } else {
        struct cf_surface_settings s;
        cf_surface_settings_default(&s);
        s.surface = CF_UPPER;
        s.epsilon = 0.01;
        s.x_start = x0;
        s.x_end = x1;
        st = cf_smoother_surface(sm, af, &s, out, info, err);
        *iters = info->qp_solves;
    }
    return st;
}

static struct measure
run_case(cf_smoother *sm, const double *x, const double *y, int n,
         enum method m, int segment)
{
    struct measure res = {0};
    struct cf_airfoil af = {n, x, y, 0, NULL, NULL};
    double *out = malloc(sizeof(double) * (size_t)n);
    double times[MAX_REPEAT];
    int reps = 0;
    double total = 0.0;
    while (out && reps < MAX_REPEAT && (reps < 5 || total < 400.0) &&
           !(reps >= 1 && total > 2000.0)) {
        struct cf_step_info info;
        struct cf_error err;
        cf_error_init(&err);
        int iters = 0;
        double t0 = now_ms();
        if (run_once(sm, &af, m, segment, out, &info, &iters, &err) !=
            CF_OK) {
            fprintf(stderr, "bench: %s n=%d: %s\n", method_names[m], n,
                    err.msg);
            free(out);
            return res;
        }
        times[reps] = now_ms() - t0;
        total += times[reps++];
        res.qp_solves = iters;
        res.factorizations = info.factorizations;
        res.eps = info.epsilon_achieved;
    }
    free(out);
    qsort(times, (size_t)reps, sizeof times[0], cmp_double);
    res.median_ms = times[reps / 2];
    res.ok = 1;
    return res;
}

/* The ratio time(8000) / time(1000) of the full-chord CFACS step from
 * rounds that time both sizes back to back (the median of 9 runs at 1000,
 * one at 8000), so that both see the same state of a noisy machine; the
 * median over the rounds. 0 on failure. */
static double
interleaved_ratio(cf_smoother *sm, double *x, double *y)
{
    enum { ROUNDS = 15, SMALL = 9 };
    double ratios[ROUNDS];
    for (int k = 0; k < ROUNDS; k++) {
        double t[2] = {0.0, 0.0};
        for (int s = 0; s < 2; s++) {
            int n = s ? 8000 : 1000, reps = s ? 1 : SMALL;
            double times[SMALL];
            synthetic(n, x, y);
            struct cf_airfoil af = {n, x, y, 0, NULL, NULL};
            double *out = malloc(sizeof(double) * (size_t)n);
            for (int r = 0; r < reps; r++) {
                struct cf_step_info info;
                struct cf_error err;
                int iters;
                cf_error_init(&err);
                double t0 = now_ms();
                enum cf_status st =
                    out ? run_once(sm, &af, M_CFACS, 0, out, &info, &iters, &err)
                        : CF_ENOMEM;
                times[r] = now_ms() - t0;
                if (st != CF_OK) {
                    free(out);
                    return 0.0;
                }
            }
            free(out);
            qsort(times, (size_t)reps, sizeof times[0], cmp_double);
            t[s] = times[reps / 2];
        }
        ratios[k] = t[1] / t[0];
    }
    qsort(ratios, ROUNDS, sizeof ratios[0], cmp_double);
    return ratios[ROUNDS / 2];
}

int
main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "tests/data/airfoils/sc20714.dat";
    setvbuf(stdout, NULL, _IOLBF, 0);
    struct airfoil_io_data af;
    struct cf_error err;
    airfoil_io_init(&af);
    cf_error_init(&err);
    if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
        fprintf(stderr, "bench: %s\n", err.msg);
        return 2;
    }
    static const int sizes[] = {0, 250, 500, 1000, 2000, 4000, 8000};
    cf_smoother *sm = cf_smoother_create(8000, &err);
    double *x = malloc(sizeof(double) * 8000), *y = malloc(sizeof(double) * 8000);
    if (!sm || !x || !y) {
        fprintf(stderr, "bench: out of memory\n");
        return 3;
    }
    printf("%-8s %-16s %6s %12s %9s %15s\n", "step", "method", "n",
           "median_ms", "qp_solves", "factorizations");
    double full[7] = {0};
    for (int k = 0; k < 7; k++) {
        int n = sizes[k];
        if (n == 0) {
            n = (int)af.upper.n;
            memcpy(x, af.upper.x, sizeof(double) * (size_t)n);
            memcpy(y, af.upper.y, sizeof(double) * (size_t)n);
        } else {
            synthetic(n, x, y);
        }
        for (int seg = 0; seg < 2; seg++)
            for (int me = 0; me < M_COUNT; me++) {
                const char *step = seg ? "segment" : "full";
                struct measure m = run_case(sm, x, y, n, (enum method)me,
                                            seg);
                if (!m.ok) {
                    printf("%-8s %-16s %6d failed (see stderr)\n", step,
                           method_names[me], n);
                    continue;
                }
                if (!seg && me == M_CFACS)
                    full[k] = m.median_ms;
                printf("%-8s %-16s %6d %12.4f %9d %15d\n", step,
                       method_names[me], n, m.median_ms, m.qp_solves,
                       m.factorizations);
                printf("bench step=%s method=%s n=%d median_ms=%.4f "
                       "qp_solves=%d factorizations=%d\n",
                       step, method_names[me], n, m.median_ms, m.qp_solves,
                       m.factorizations);
            }
    }
    printf("cfacs ratio time(8000)/time(1000) full: %.2f (target <= 10)\n",
           full[6] / full[3]);
    double ratio = interleaved_ratio(sm, x, y);
    if (ratio > 0.0)
        printf("cfacs ratio time(8000)/time(1000) full, interleaved: %.2f "
               "(target <= 10)\n"
               "bench ratio n=8000/1000 median=%.3f\n",
               ratio, ratio);
    printf("sc20714 upper full-chord median: %.4f ms (target <= 1 ms)\n",
           full[0]);
    cf_smoother_destroy(sm);
    free(x);
    free(y);
    airfoil_io_clear(&af);
    return 0;
}
