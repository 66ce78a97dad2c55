/*
 * bench_presets.c - `make bench`: the auto preset against cleanup on one
 * airfoil file (default sc20714): the median wall time of a whole
 * run_recipe (normalization, steps, analysis) of each preset over
 * repeated runs, their ratio (issue 12 aims at auto under 10x cleanup),
 * and the search's evaluations per surface. Printed as a table and as
 * machine-readable "bench preset=... median_ms=..." lines; no limits
 * asserted.
 */
#include "api/airfoil_io.h"
#include "api/recipe.h"
#include "api/run.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define REPEAT 31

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

/* Median ms of REPEAT runs of preset on af (-1 on error); evals[0..1]
 * get the searches' evaluation counts of the last run (0: none). */
static double
median_run(const struct airfoil_io_data *af, const char *preset, int *evals)
{
    struct recipe r;
    struct cf_error err;
    double t[REPEAT];
    cf_error_init(&err);
    if (recipe_preset(preset, &r, &err) != CF_OK) {
        fprintf(stderr, "bench-presets: %s\n", err.msg);
        return -1.0;
    }
    for (int k = 0; k < REPEAT; k++) {
        struct run_result res;
        run_result_init(&res);
        double t0 = now_ms();
        enum cf_status st = run_recipe(af, true, &r, &res, &err);
        t[k] = now_ms() - t0;
        evals[0] = res.goal ? res.goal[0].n_evals : 0;
        evals[1] = res.goal ? res.goal[1].n_evals : 0;
        run_result_clear(&res);
        if (st != CF_OK) {
            fprintf(stderr, "bench-presets: %s: %s\n", preset, err.msg);
            return -1.0;
        }
    }
    qsort(t, REPEAT, sizeof t[0], cmp_double);
    return t[REPEAT / 2];
}

int
main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "tests/data/airfoils/sc20714.dat";
    struct airfoil_io_data af;
    struct cf_error err;
    airfoil_io_init(&af);
    cf_error_init(&err);
    if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
        fprintf(stderr, "bench-presets: %s: %s\n", path, err.msg);
        return 1;
    }
    int ev_clean[2], ev_auto[2];
    double clean = median_run(&af, "cleanup", ev_clean);
    double aut = median_run(&af, "auto", ev_auto);
    airfoil_io_clear(&af);
    if (clean < 0.0 || aut < 0.0)
        return 1;
    printf("presets on %s (median of %d runs)\n", path, REPEAT);
    printf("  %-8s %10s %s\n", "preset", "ms", "search evaluations");
    printf("  %-8s %10.3f -\n", "cleanup", clean);
    printf("  %-8s %10.3f upper %d, lower %d\n", "auto", aut, ev_auto[0],
           ev_auto[1]);
    printf("  auto / cleanup = %.2f\n", aut / clean);
    printf("bench preset=cleanup median_ms=%.4f\n", clean);
    printf("bench preset=auto median_ms=%.4f evals_upper=%d evals_lower=%d "
           "ratio=%.3f\n",
           aut, ev_auto[0], ev_auto[1], aut / clean);
    return 0;
}
