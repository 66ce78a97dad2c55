/*
 * test_run.c - recipes on every shipped airfoil file: the cleanup preset
 * and a paper-style tailored recipe run without error, points no step
 * moved come back bit-identical in the caller's frame, nothing is
 * non-finite, and every step either reaches its epsilon or ends with a
 * legitimate outcome (epsilon too large or too small, never a search
 * failure); on the files MANIFEST.md marks noisy, the paper's Step 3
 * (raise epsilon until the curvature is satisfactory) brings the upper
 * surface's mid-chord curvature extrema to a quarter (or 6). Also: the
 * normalize = false contract.
 */
#include "../check.h"
#include "api/run.h"
#include "core/curvature.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>

static void
tailored(struct recipe *r)
{
    struct cf_error err;
    cf_error_init(&err);
    struct recipe clean;
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    memset(r, 0, sizeof *r);
    for (int k = 0; k < 2; k++) {
        struct recipe_step *s = &r->steps[k];
        s->surface = RECIPE_UPPER;
        s->method = RECIPE_CFACS;
        cf_surface_settings_default(&s->surf);
        s->surf.surface = CF_UPPER;
        s->surf.x_start = 0.04;
        s->surf.x_end = k == 0 ? 0.5 : 0.9;
        s->surf.epsilon = k == 0 ? 0.02 : 0.01;
    }
    r->n_steps = 2;
    for (int k = 0; k < clean.n_steps; k++)
        r->steps[r->n_steps++] = clean.steps[k];
}

/* Untouched points bit-identical to some input point; all finite. */
static void
check_frame(const char *what, const struct airfoil_io_data *af,
            const struct run_result *r)
{
    const struct run_surface *c[2] = {&r->caller_upper, &r->caller_lower};
    const unsigned char *chg[2] = {r->changed_upper, r->changed_lower};
    const struct airfoil_io_surface *in[2] = {&af->upper, &af->lower};
    int bad = 0, nonfinite = 0, moved = 0;
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < c[k]->n; i++) {
            if (!isfinite(c[k]->x[i]) || !isfinite(c[k]->y[i]))
                nonfinite++;
            if (chg[k][i]) {
                moved++;
                continue;
            }
            bool found = false;
            for (int s = 0; s < 2 && !found; s++)
                for (size_t j = 0; j < in[s]->n && !found; j++)
                    found = memcmp(&in[s]->x[j], &c[k]->x[i], 8) == 0 &&
                            memcmp(&in[s]->y[j], &c[k]->y[i], 8) == 0;
            bad += !found;
        }
    CHECK(bad == 0, "%s: %d unchanged points not bit-identical", what, bad);
    CHECK(nonfinite == 0, "%s: %d non-finite points", what, nonfinite);
    CHECK(moved > 0, "%s: no point moved", what);
}

static void
check_file(const char *name)
{
    char path[160];
    snprintf(path, sizeof path, "tests/data/airfoils/%.100s", name);
    struct airfoil_io_data af;
    airfoil_io_init(&af);
    struct cf_error err;
    cf_error_init(&err);
    if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
        CHECK(0, "%s: %s", name, err.msg);
        return;
    }
    struct recipe clean, tail;
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    tailored(&tail);
    const struct recipe *recipes[2] = {&clean, &tail};
    for (int k = 0; k < 2; k++) {
        char what[96];
        snprintf(what, sizeof what, "%.60s %s", name,
                 k ? "tailored" : "cleanup");
        struct run_result r;
        run_result_init(&r);
        enum cf_status st = run_recipe(&af, true, recipes[k], &r, &err);
        CHECK(st == CF_OK, "%s: %s", what, err.msg);
        if (st == CF_OK) {
            check_frame(what, &af, &r);
            int fails = 0;
            for (int s = 0; s < r.n_steps; s++) {
                const struct cf_step_info *in = &r.step[s];
                bool ok = in->reached
                              ? fabs(in->epsilon_achieved / in->epsilon_target -
                                     1.0) <= 1e-6
                              : in->outcome != CF_SEARCH_LIMIT;
                fails += !ok;
            }
            CHECK(fails == 0, "%s: %d steps ended badly", what, fails);
        }
        run_result_clear(&r);
    }
    airfoil_io_clear(&af);
}

/* MANIFEST.md class "noisy" */
static const char *const noisy[] = {
    "whitcomb.dat",
    "sc20410.dat",
    "sc20412.dat",
    "sc20414.dat",
    "sc20610.dat",
    "sc20612.dat",
    "sc20710.dat",
    "sc20712.dat",
    "sc20714.dat",
    "sc21010.dat",
    "nasasc2-0714.dat",
    "rcsc2.dat",
    "se2a_root.dat",
    "b737a_lednicer.dat",
    "clarky_lednicer.dat",
    "du84132v.dat",
    "fx77w343.dat",
    "s1223.dat",
    "rae2822_grid.dat",
    "rae2822_cmesh_grid.dat",
    "naca64a010_inv_grid.dat",
    "naca4412_grid.dat",
};

/* Extrema of the upper surface's three-point curvature in 0.05 < x <
 * 0.95 (the MANIFEST's "mid" count). */
static int
mid_extrema(const struct run_surface *s)
{
    double *k = calloc((size_t)s->n, sizeof(double));
    cf_curvature_three_point(s->x, s->y, s->n, CF_UPPER, k);
    int from = -1, to = -1, ext = 0;
    for (int i = 1; i < s->n - 1; i++)
        if (s->x[i] > 0.05 && s->x[i] < 0.95) {
            from = from < 0 ? i : from;
            to = i;
        }
    if (from >= 0)
        cf_curvature_counts(k, from, to, &ext, NULL);
    free(k);
    return ext;
}

/* The paper's Step 3 on the noisy files: the tailored recipe (upper
 * 0.04-0.5 at 0.02, upper 0.04-0.96 at eps2, then the clean-up), with
 * eps2 raised from 0.01 by doublings until the upper surface's mid-chord
 * curvature extrema fall to a quarter of the input's, or to 6. It must
 * succeed with eps2 <= 0.32 (0.32 percent of chord RMS). */
static void
check_noisy_tailoring(void)
{
    for (size_t f = 0; f < sizeof noisy / sizeof noisy[0]; f++) {
        char path[160];
        snprintf(path, sizeof path, "tests/data/airfoils/%.100s", noisy[f]);
        struct airfoil_io_data af;
        airfoil_io_init(&af);
        struct cf_error err;
        cf_error_init(&err);
        if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
            CHECK(0, "%s: %s", noisy[f], err.msg);
            continue;
        }
        struct recipe r;
        tailored(&r);
        r.steps[1].surf.x_end = 0.96;
        int before = -1, after = -1;
        double eps2 = 0.01;
        for (; eps2 <= 0.32; eps2 *= 2.0) {
            r.steps[1].surf.epsilon = eps2;
            struct run_result res;
            run_result_init(&res);
            if (run_recipe(&af, true, &r, &res, &err) != CF_OK) {
                CHECK(0, "%s at %g: %s", noisy[f], eps2, err.msg);
                run_result_clear(&res);
                break;
            }
            before = mid_extrema(&res.in_upper);
            after = mid_extrema(&res.out_upper);
            run_result_clear(&res);
            if (after <= before / 4 || after <= 6)
                break;
        }
        CHECK(eps2 <= 0.32 && after >= 0 && (after <= before / 4 || after <= 6),
              "%s: upper mid extrema %d -> %d (eps2 %g)", noisy[f], before,
              after, eps2);
        airfoil_io_clear(&af);
    }
}

static void
check_no_normalize(void)
{
    struct airfoil_io_data af;
    airfoil_io_init(&af);
    struct cf_error err;
    cf_error_init(&err);
    CHECK(airfoil_io_load("tests/data/airfoils/b737a_lednicer.dat",
                          AIRFOIL_IO_AUTO, &af, &err) == CF_OK,
          "load b737a");
    struct recipe clean;
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    struct run_result r;
    run_result_init(&r);
    /* its LE is at y = 0.0177: not usable as given */
    CHECK(run_recipe(&af, false, &clean, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "(0, 0)"),
          "normalize false needs the LE at the origin: %s", err.msg);
    /* crossed surfaces are refused, naming the place */
    struct airfoil_io_data x;
    airfoil_io_init(&x);
    const char *crossed = "crossed\n1 -0.01\n0.5 -0.05\n0.25 -0.03\n0.1 "
                          "-0.02\n0.02 -0.005\n0 0\n0.02 0.01\n0.1 0.02\n"
                          "0.25 0.03\n0.5 0.04\n1 0.01\n";
    CHECK(airfoil_io_parse(crossed, strlen(crossed), AIRFOIL_IO_SELIG, &x,
                           &err) == CF_OK,
          "crossed file parses: %s", err.msg);
    CHECK(run_recipe(&x, true, &clean, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "cross"),
          "crossed surfaces refused: %s", err.msg);
    airfoil_io_clear(&x);
    /* normalized, the LE moves to the origin and the rest follows */
    CHECK(run_recipe(&af, true, &clean, &r, &err) == CF_OK, "%s", err.msg);
    CHECK(r.normalized && r.in_upper.x[0] == 0.0 && r.in_upper.y[0] == 0.0,
          "normalized LE at the origin");
    run_result_clear(&r);
    airfoil_io_clear(&af);
}

/* The observer's budget: stops before the step it names, and records
 * the budget each step received. */
struct budget_log {
    int stop_at;     /* step index that gets 0 */
    int calls;       /* budget calls */
    double given[8]; /* what each step got */
};

static double
budget_of(void *ctx, int k)
{
    struct budget_log *b = ctx;
    b->calls++;
    double ms = k == b->stop_at ? 0.0 : 1000.0 + k;
    if (k < 8)
        b->given[k] = ms;
    return ms;
}

static void
check_budget(void)
{
    struct airfoil_io_data af;
    airfoil_io_init(&af);
    struct cf_error err;
    cf_error_init(&err);
    CHECK(airfoil_io_load("tests/data/airfoils/rae2822.dat", AIRFOIL_IO_AUTO,
                          &af, &err) == CF_OK,
          "load: %s", err.msg);
    struct recipe clean;
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    struct run_result r;
    run_result_init(&r);
    struct budget_log b = {1, 0, {0}};
    struct run_observer obs = {NULL, budget_of, &b};
    enum cf_status st = run_recipe_observed(&af, true, &clean, &obs, &r, &err);
    CHECK(clean.n_steps >= 2 && st == CF_ELIMIT &&
              strstr(err.msg, "before step 2") && b.calls == 2,
          "a budget of 0 before step 2 stops the run: %d %s (%d calls)",
          (int)st, err.msg, b.calls);
    CHECK(r.n_steps == 0 && r.out_upper.x == NULL,
          "the stopped run's result is cleared");
    b = (struct budget_log){99, 0, {0}};
    st = run_recipe_observed(&af, true, &clean, &obs, &r, &err);
    CHECK(st == CF_OK && b.calls == clean.n_steps,
          "a positive budget lets every step run: %s (%d calls, %d steps)",
          err.msg, b.calls, clean.n_steps);
    run_result_clear(&r);
    airfoil_io_clear(&af);
}

int
main(void)
{
    check_budget();
    DIR *d = opendir("tests/data/airfoils");
    CHECK(d != NULL, "data folder");
    int files = 0;
    struct dirent *e;
    while (d && (e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len > 4 && strcmp(e->d_name + len - 4, ".dat") == 0) {
            check_file(e->d_name);
            files++;
        }
    }
    if (d)
        closedir(d);
    CHECK(files == 35, "%d airfoil files", files);
    check_no_normalize();
    check_noisy_tailoring();
    return check_summary("test_run");
}
