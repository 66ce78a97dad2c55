/*
 * test_run.c - recipes on every shipped airfoil file: the cleanup preset
 * and a paper-style tailored recipe run without error, points no step
 * moved come back bit-identical in the caller's frame, nothing is
 * non-finite, and every step either reaches its epsilon or ends with a
 * legitimate outcome (epsilon too large or too small, never a search
 * failure); on the files MANIFEST.md marks noisy, the paper's Step 3
 * (raise epsilon until the curvature is satisfactory) brings the upper
 * surface's mid-chord curvature extrema to a quarter (or 6), and so does
 * the auto preset on its own, within its epsilon and its jump bounds
 * (issue 12's proof). Also: the normalize = false contract.
 */
#include "../check.h"
#include "../core/testutil.h"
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

/* What the auto preset's upper step did, seen by the observer. */
struct upper_seen {
    int rows;         /* jump rows compared */
    int broken;       /* rows whose jump grew beyond the original's */
    double e, eps;    /* E and the epsilon the step ran with */
    bool seen;        /* the upper step ran */
};

/* Observer: for the first step (the upper surface's search), the
 * third-derivative jumps of the independent dense not-a-knot spline on
 * t = x^abar, before and after, row by row (bound (12)). */
static void
upper_step_done(void *ctx, int k, const struct recipe_step *step,
                const struct cf_airfoil *before,
                const struct cf_airfoil *after,
                const struct cf_step_info *info)
{
    struct upper_seen *u = ctx;
    (void)step;
    if (k != 0)
        return;
    int n = before->n_upper;
    double *t = malloc(sizeof(double) * (size_t)n);
    double *jy = malloc(sizeof(double) * (size_t)n);
    double *jv = malloc(sizeof(double) * (size_t)n);
    u->seen = true;
    u->e = info->epsilon_achieved;
    u->eps = info->epsilon_target;
    for (int i = 0; t && i < n; i++)
        t[i] = pow(before->xu[i] - before->xu[0], info->alpha_bar);
    if (t && jy && jv && tu_jumps(t, before->yu, n, jy) == 0 &&
        tu_jumps(t, after->yu, n, jv) == 0) {
        double big = 0.0;
        for (int r = 0; r < n - 4; r++)
            big = fmax(big, fabs(jy[r]));
        for (int r = 0; r < n - 4; r++, u->rows++)
            if (fabs(jv[r]) > fabs(jy[r]) * (1.0 + 1e-6) + 1e-6 * big)
                u->broken++;
    } else {
        u->broken = -1;
    }
    free(t);
    free(jy);
    free(jv);
}

/* The proof of the auto preset on the noisy files: the upper
 * surface's mid-chord curvature extrema (0.05 < x < 0.95, counted as
 * the result document counts them) at most max(6, a quarter of the
 * input's), every step met (exit 0), E of the upper step within the
 * epsilon it chose, and no jump of the result larger than the
 * original's (checked on an independent spline). du84132v is one of
 * them. */
static void
check_noisy_auto(void)
{
    struct recipe r;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(recipe_preset("auto", &r, &err) == CF_OK, "auto preset: %s",
          err.msg);
    for (size_t f = 0; f < sizeof noisy / sizeof noisy[0]; f++) {
        char path[160];
        snprintf(path, sizeof path, "tests/data/airfoils/%.100s", noisy[f]);
        struct airfoil_io_data af;
        airfoil_io_init(&af);
        if (airfoil_io_load(path, AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
            CHECK(0, "%s: %s", noisy[f], err.msg);
            continue;
        }
        struct upper_seen u = {0, 0, 0.0, 0.0, false};
        struct run_observer obs = {upper_step_done, NULL, &u};
        struct run_result res;
        run_result_init(&res);
        if (run_recipe_observed(&af, true, &r, &obs, &res, &err) != CF_OK) {
            CHECK(0, "%s: %s", noisy[f], err.msg);
            airfoil_io_clear(&af);
            continue;
        }
        int before = mid_extrema(&res.in_upper);
        int after = mid_extrema(&res.out_upper);
        int limit = before / 4 > 6 ? before / 4 : 6;
        CHECK(after <= limit, "%s: auto: upper mid extrema %d -> %d (limit %d)",
              noisy[f], before, after, limit);
        CHECK(res.all_met && res.goal && res.goal[0].met && res.goal[1].met,
              "%s: auto: every step met", noisy[f]);
        CHECK(u.seen && u.eps == res.goal[0].epsilon &&
                  u.e <= u.eps * (1.0 + 1e-6),
              "%s: auto: E %g within the chosen epsilon %g", noisy[f], u.e,
              u.eps);
        CHECK(u.broken == 0 && u.rows > 0,
              "%s: auto: %d of %d jumps larger than the original's", noisy[f],
              u.broken, u.rows);
        run_result_clear(&res);
        airfoil_io_clear(&af);
    }
}

/* Messy but real input (issue 12): a crossing by noise within the last
 * points next to a closed TE is smoothed with a warning naming the
 * place; a deeper one, or one away from the TE, stays an error; points
 * all at one x are reported as zero chord. */
static void
check_messy_input(void)
{
    struct airfoil_io_data af;
    struct cf_error err;
    struct recipe clean;
    struct run_result r;
    airfoil_io_init(&af);
    cf_error_init(&err);
    run_result_init(&r);
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    CHECK(airfoil_io_load("tests/data/airfoils/rae2822.dat", AIRFOIL_IO_AUTO,
                          &af, &err) == CF_OK,
          "load rae2822 (sharp TE)");
    size_t nl = af.lower.n;
    double y0 = af.lower.y[nl - 2];
    /* the upper surface's y at the lower point's x, by its chord */
    double xu = af.lower.x[nl - 2], yu = 0.0;
    for (size_t i = 1; i < af.upper.n; i++)
        if (af.upper.x[i] >= xu) {
            double w = (xu - af.upper.x[i - 1]) /
                       (af.upper.x[i] - af.upper.x[i - 1]);
            yu = af.upper.y[i - 1] + w * (af.upper.y[i] - af.upper.y[i - 1]);
            break;
        }
    af.lower.y[nl - 2] = yu + 4e-5;
    enum cf_status st = run_recipe(&af, true, &clean, &r, &err);
    /* rae2822's surfaces share their x: the deepest place is seen from
     * the upper point there first */
    CHECK(st == CF_OK && (r.warnings & RUN_WARN_TE_CROSSING) &&
              r.te_cross_point == (int)nl - 1 &&
              r.te_cross_depth > 3e-5 && r.te_cross_depth < 5e-5,
          "noise crossing at the TE: status %d, warnings %#x, point %d, "
          "depth %g (%s)",
          st, r.warnings, r.te_cross_point, r.te_cross_depth, err.msg);
    run_result_clear(&r);
    af.lower.y[nl - 2] = yu + 3e-3;
    CHECK(run_recipe(&af, true, &clean, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "cross"),
          "a gross crossing at the TE stays an error: %s", err.msg);
    af.lower.y[nl - 2] = y0;
    size_t mid = nl / 2;
    double ym = af.lower.y[mid];
    af.lower.y[mid] = 0.2;
    CHECK(run_recipe(&af, true, &clean, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "cross"),
          "a mid-chord crossing stays an error: %s", err.msg);
    af.lower.y[mid] = ym;
    for (size_t i = 0; i < af.upper.n; i++)
        af.upper.x[i] = 0.5;
    for (size_t i = 0; i < nl; i++)
        af.lower.x[i] = 0.5;
    CHECK(run_recipe(&af, true, &clean, &r, &err) == CF_EINVAL &&
              strstr(err.msg, "zero chord"),
          "zero chord named: %s", err.msg);
    airfoil_io_clear(&af);
}

/* v0141's lower step at 0.01 once ended accuracy_limit with E = 0.22 on
 * the core of issue 11's first half (E at small rho was rounding of the
 * reduced-basis coefficients); the retries below an upper limit were made
 * for that. On this core it ends epsilon_too_large with E = 0.0030: the
 * limit is met at once, with no retry, and the same epsilon given
 * exactly is not met (a remedy says why). */
static void
check_limit_backoff(void)
{
    struct airfoil_io_data af;
    struct cf_error err;
    struct recipe clean;
    struct run_result r;
    airfoil_io_init(&af);
    cf_error_init(&err);
    run_result_init(&r);
    CHECK(recipe_preset("cleanup", &clean, &err) == CF_OK, "preset");
    if (airfoil_io_load("tests/data/outcomes/v0141_limit_above.dat",
                        AIRFOIL_IO_AUTO, &af, &err) != CF_OK) {
        CHECK(0, "load v0141: %s", err.msg);
        return;
    }
    enum cf_status st = run_recipe(&af, true, &clean, &r, &err);
    CHECK(st == CF_OK && r.n_steps == 3, "cleanup on v0141: %s", err.msg);
    if (st == CF_OK) {
        CHECK(r.step_retries[1] == 0 && r.step_met[1] && r.all_met &&
                  r.step_given[1] == 0.01 &&
                  r.step[1].outcome == CF_EPSILON_TOO_LARGE &&
                  r.step[1].epsilon_achieved <= 0.01 &&
                  r.step[1].epsilon_target == 0.01,
              "limit met at once: retries %d, E %g at %g",
              r.step_retries[1], r.step[1].epsilon_achieved,
              r.step[1].epsilon_target);
        CHECK(r.step_retries[0] == 0 && r.step_retries[2] == 0,
              "steps within their limit run once");
    }
    run_result_clear(&r);
    /* the lower step at exactly 0.01: not reached, so not met */
    struct recipe one;
    memset(&one, 0, sizeof one);
    one.n_steps = 1;
    one.steps[0] = clean.steps[1];
    one.steps[0].eps_kind = RECIPE_EPS_EXACT;
    st = run_recipe(&af, true, &one, &r, &err);
    CHECK(st == CF_OK && !r.step_met[0] && !r.all_met &&
              r.step_retries[0] == 0 &&
              r.step[0].outcome == CF_EPSILON_TOO_LARGE &&
              r.step[0].epsilon_achieved < 0.01,
          "exact 0.01: not met (E %g, outcome %d)", r.step[0].epsilon_achieved,
          r.step[0].outcome);
    run_result_clear(&r);
    airfoil_io_clear(&af);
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
    check_messy_input();
    check_limit_backoff();
    check_noisy_tailoring();
    check_noisy_auto();
    return check_summary("test_run");
}
