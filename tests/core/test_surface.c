/*
 * test_surface.c - properties of the CFACS surface step on real airfoil
 * files and synthetic data, checked with an independent dense jump map:
 * achieved epsilon, fixed points bit-identical, pointwise bounds
 * |(Av)_r| <= |(Ay)_r|, reduced rows zero, KKT stationarity with the
 * reported multipliers, n0 minimal, curvature total variation reduced,
 * jumps outside a segment unchanged, determinism, and error paths.
 */
#include "../check.h"
#include "core/curvature.h"
#include "core/smoother.h"
#include "testutil.h"

#include <stdio.h>
#include <threads.h>

static cf_smoother *sm;

struct run {
    const char *file;   /* airfoil file */
    enum cf_surface s;  /* surface */
    double eps;         /* epsilon */
    double xs, xe;      /* segment */
};


/* Dense A for the step's sites, with the core's row weights cross-checked. */
static double *
dense_a(const double *x, int n, double abar)
{
    double *t = malloc(sizeof(double) * n);
    for (int i = 0; i < n; i++)
        t[i] = pow(x[i] - x[0], abar);
    double *map = tu_dense_jump_map(t, n);
    if (map)
        tu_weight_rows(map, n);
    free(t);
    return map;
}

/* KKT stationarity at the free points, in y-space with the dense map:
 * rho W (v - y) + A'(A v) + A' lambda = 0, lambda from the core for the
 * kept jump rows. Rows whose multipliers the core does not report (rows
 * inside a fixed end region, which the core replaces by frozen
 * coefficients, and knot-reduced rows, removed from its basis) get
 * multipliers fitted here by least squares. */
static void
check_kkt(const char *what, const double *a, const double *x, const double *y,
          const double *v, int n, const struct cf_step_info *info)
{
    int rows = 0;
    const double *lam = cf_smoother_jump_multipliers(sm, &rows);
    int expect = info->n0 > 0 ? info->n0 - 1 : n - 4;
    CHECK(rows == expect, "%s: %d multipliers, expected %d", what, rows,
          expect);
    int nr = n - 4, left = info->n1, right = n - info->n2 + 1;
    double *av = malloc(sizeof(double) * n), *r0 = calloc(n, sizeof(double));
    double *sc = calloc(n, sizeof(double));
    bool *unk = calloc(nr, sizeof(bool));
    int *uidx = malloc(sizeof(int) * nr), nu = 0;
    tu_apply(a, v, n, av);
    for (int r = 0; r < nr; r++) {
        unk[r] = r >= rows || r + 4 <= left - 1 || r >= n - right;
        if (unk[r])
            uidx[nu++] = r;
        double l = (r < rows && !unk[r]) ? lam[r] : 0.0;
        for (int j = 0; j < n; j++) {
            r0[j] += a[r * n + j] * (av[r] + l);
            sc[j] += fabs(a[r * n + j] * av[r]) + fabs(a[r * n + j] * l);
        }
    }
    bool *freept = calloc(n, sizeof(bool));
    double scale = 0.0;
    for (int i = 0; i < n; i++) {
        double xr = x[i] - x[0];
        double w = 1e-6 / (1e-6 + fabs(xr * (1.0 - xr)));
        double fit = info->rho * w * (v[i] - y[i]);
        r0[i] += fit;
        scale = fmax(scale, sc[i] + fabs(fit));
        freept[i] = !(v[i] == y[i] && (i < info->n1 || i >= info->n2 - 1));
    }
    if (nu > 0) {
        double *mm = calloc((size_t)nu * nu, sizeof(double));
        double *rhs = calloc(nu, sizeof(double));
        for (int p = 0; p < nu; p++)
            for (int i = 0; i < n; i++) {
                if (!freept[i])
                    continue;
                double api = a[uidx[p] * n + i];
                rhs[p] -= api * r0[i];
                for (int q = 0; q < nu; q++)
                    mm[p * nu + q] += api * a[uidx[q] * n + i];
            }
        double tr = 0.0;
        for (int p = 0; p < nu; p++)
            tr += mm[p * nu + p];
        for (int p = 0; p < nu; p++)
            mm[p * nu + p] += 1e-13 * tr / nu;
        if (tu_dense_solve(mm, rhs, nu) == 0)
            for (int p = 0; p < nu; p++)
                for (int i = 0; i < n; i++)
                    r0[i] += a[uidx[p] * n + i] * rhs[p];
        free(mm);
        free(rhs);
    }
    double worst = 0.0;
    for (int i = 0; i < n; i++)
        if (freept[i])
            worst = fmax(worst, fabs(r0[i]));
    /* at the bound, the multiplier sign matches the side */
    int wrong_sign = 0;
    for (int r = 0; r < rows; r++)
        if (!unk[r] && lam[r] != 0.0 && lam[r] * av[r] < 0.0)
            wrong_sign++;
    CHECK(worst <= 1e-6 * scale, "%s: KKT stationarity %.3g of %.3g", what,
          worst, scale);
    CHECK(wrong_sign == 0, "%s: %d multipliers point inwards", what,
          wrong_sign);
    free(av);
    free(r0);
    free(sc);
    free(unk);
    free(uidx);
    free(freept);
}

static void
check_run(const struct run *rc)
{
    char what[128];
    snprintf(what, sizeof what, "%s %s eps=%g [%g,%g]", rc->file,
             rc->s == CF_UPPER ? "upper" : "lower", rc->eps, rc->xs, rc->xe);
    struct tu_airfoil af;
    if (tu_load_normalized(rc->file, &af) != 0) {
        CHECK(0, "%s: cannot load", what);
        tu_airfoil_free(&af);
        return;
    }
    struct cf_airfoil a = af.view;
    const double *x = rc->s == CF_UPPER ? a.xu : a.xl;
    const double *y = rc->s == CF_UPPER ? a.yu : a.yl;
    int n = rc->s == CF_UPPER ? a.n_upper : a.n_lower;
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.surface = rc->s;
    s.epsilon = rc->eps;
    s.x_start = rc->xs;
    s.x_end = rc->xe;
    double *v = malloc(sizeof(double) * n), *v2 = malloc(sizeof(double) * n);
    struct cf_step_info info, info2;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = cf_smoother_surface(sm, &a, &s, v, &info, &err);
    CHECK(st == CF_OK, "%s: %s", what, err.msg);
    if (st != CF_OK)
        goto done;
    CHECK(!info.reached || fabs(info.epsilon_achieved / rc->eps - 1) <= 1e-6,
          "%s: E = %.9g", what, info.epsilon_achieved);
    /* "epsilon too large" is a correct outcome when even theta -> 0
     * cannot reach epsilon (every jump bound binds) */
    bool too_large = info.outcome == CF_EPSILON_TOO_LARGE &&
                     info.epsilon_achieved < rc->eps;
    CHECK(info.reached || too_large, "%s: outcome %d, E %.6g", what,
         info.outcome, info.epsilon_achieved);
    /* fixed points bit-identical */
    int moved = 0;
    for (int i = 0; i < n; i++)
        if ((i <= info.n1 - 1 || i >= info.n2 - 1) &&
            memcmp(&v[i], &y[i], sizeof(double)) != 0)
            moved++;
    CHECK(moved == 0, "%s: %d fixed points changed", what, moved);
    /* bounds, reduced rows, segment ends, via the dense map */
    double *A = dense_a(x, n, info.alpha_bar);
    double *ay = malloc(sizeof(double) * n), *av = malloc(sizeof(double) * n);
    tu_apply(A, y, n, ay);
    tu_apply(A, v, n, av);
    double amax = 0.0;
    for (int r = 0; r < n - 4; r++)
        amax = fmax(amax, fabs(ay[r]));
    int over = 0, nonzero = 0, changed_out = 0;
    for (int r = 0; r < n - 4; r++) {
        bool reduced = info.n0 > 0 && r + 1 >= info.n0;
        if (reduced) {
            nonzero += fabs(av[r]) > 1e-9 * amax;
            continue;
        }
        /* 1e-10 relative to the scale of A y: a row's value carries a
         * rounding error of about 1e-16 of its terms, far above 1e-10 of
         * the tiniest jumps themselves */
        over += fabs(av[r]) > fabs(ay[r]) + 1e-10 * amax;
        int knot = r + 3; /* 1-based knot of row r + 1 */
        if (knot + 1 <= info.n1 || knot - 1 >= info.n2)
            changed_out += fabs(av[r] - ay[r]) > 1e-9 * amax;
    }
    CHECK(over == 0, "%s: %d jump bounds violated", what, over);
    CHECK(nonzero == 0, "%s: %d reduced rows not zero", what, nonzero);
    CHECK(changed_out == 0, "%s: %d jumps outside the segment changed", what,
          changed_out);
    check_kkt(what, A, x, y, v, n, &info);
    /* the reported roughness is |A y|^2 with the dense map too */
    double s_dense = 0.0;
    for (int r = 0; r < n - 4; r++)
        s_dense += ay[r] * ay[r];
    CHECK_REL(info.roughness_before, s_dense, 1e-6, "S(y) against dense");
    /* curvature total variation falls in the segment */
    double *k0 = calloc(n, sizeof(double)), *k1 = calloc(n, sizeof(double));
    cf_curvature_three_point(x, y, n, rc->s, k0);
    cf_curvature_three_point(x, v, n, rc->s, k1);
    int from = info.n1 > 1 ? info.n1 - 1 : 1;
    int to = info.n2 - 1 < n - 2 ? info.n2 - 1 : n - 2;
    double tv0 = cf_curvature_total_variation(k0, from, to);
    double tv1 = cf_curvature_total_variation(k1, from, to);
    CHECK(info.max_abs_change == 0.0 ? tv1 == tv0 : tv1 < tv0, "%s: curvature TV %.6g -> %.6g", what, tv0, tv1);
    CHECK(info.max_abs_change == 0.0
             ? info.roughness_after == info.roughness_before
             : info.roughness_after < info.roughness_before, "%s: S %.3g -> %.3g",
          what, info.roughness_before, info.roughness_after);
    /* n0 minimal: one row fewer reduced cannot meet 0.05 epsilon */
    if (info.n0 > 1) {
        struct cf_surface_settings s2 = s;
        s2.knot_reduction = CF_KNOTS_FIXED;
        s2.n0 = info.n0 - 1;
        s2.epsilon = 0.05 * rc->eps;
        struct cf_step_info i3;
        CHECK(cf_smoother_surface(sm, &a, &s2, v2, &i3, &err) == CF_OK,
              "%s: %s", what, err.msg);
        CHECK(i3.outcome == CF_EPSILON_TOO_SMALL,
              "%s: n0 - 1 = %d reaches %.6g <= %.6g", what, s2.n0,
              i3.epsilon_achieved, s2.epsilon);
    }
    /* deterministic: a second run gives the same bits */
    CHECK(cf_smoother_surface(sm, &a, &s, v2, &info2, &err) == CF_OK, "%s",
          what);
    CHECK(memcmp(v, v2, sizeof(double) * n) == 0, "%s: runs differ", what);
    free(A);
    free(ay);
    free(av);
    free(k0);
    free(k1);
done:
    free(v);
    free(v2);
    tu_airfoil_free(&af);
}

static void
check_errors(void)
{
    double x[8] = {0, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9, 1.0};
    double y[8] = {0, 0.03, 0.045, 0.05, 0.048, 0.035, 0.015, 0.001};
    double v[8];
    struct cf_airfoil a = {8, x, y, 0, NULL, NULL};
    struct cf_surface_settings s;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    cf_surface_settings_default(&s);
    s.epsilon = 0.01;
    a.n_upper = 4;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "at least 5"),
          "n < 5: %s", err.msg);
    a.n_upper = 8;
    x[3] = 0.2;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "strictly increasing at point 4"),
          "non-increasing x: %s", err.msg);
    x[3] = 0.35;
    y[2] = NAN;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "not finite"),
          "NaN: %s", err.msg);
    y[2] = INFINITY;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "Inf: %s", err.msg);
    y[2] = 0.045;
    s.epsilon = 0.0;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "epsilon"),
          "epsilon 0: %s", err.msg);
    s.epsilon = -1.0;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "epsilon < 0");
    s.epsilon = NAN;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "epsilon NaN");
    s.epsilon = 0.01;
    s.x_start = 0.34;
    s.x_end = 0.36;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "no free point"),
          "empty segment: %s", err.msg);
    s.x_start = 0.6;
    s.x_end = 0.2;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "reversed segment: %s", err.msg);
    s.x_start = 0.0;
    s.x_end = 1.0;
    s.n_stations = 1;
    s.stations[0] = 1.2;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "(0, 1)"),
          "station outside: %s", err.msg);
    s.stations[0] = 0.5;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "station without the other surface: %s", err.msg);
    s.n_stations = 0;
    s.tau0 = 0.0;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL,
          "tau0 0");
    s.tau0 = 1e-6;
    s.knot_reduction = CF_KNOTS_FIXED;
    s.n0 = 9;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "n0"),
          "n0 out of range: %s", err.msg);
    CHECK(cf_smoother_create(3, &err) == NULL && err.code == CF_EINVAL,
          "tiny workspace refused");
    CHECK(cf_smoother_create(CF_MAX_POINTS + 1, &err) == NULL &&
              err.code == CF_ELIMIT,
          "huge workspace refused");
}

/* Thickness constraints (11) in all three modes, and the knot-reduction
 * modes (13), on real files. */
static void
check_thickness_and_knots(void)
{
    struct tu_airfoil af;
    if (tu_load_normalized("sc20714.dat", &af) != 0) {
        CHECK(0, "load sc20714");
        tu_airfoil_free(&af);
        return;
    }
    const struct cf_airfoil *a = &af.view;
    int n = a->n_upper;
    double *v = malloc(sizeof(double) * n), *v2 = malloc(sizeof(double) * n);
    struct cf_surface_settings s;
    struct cf_step_info info, i2;
    struct cf_error err;
    cf_error_init(&err);

    /* nearest: the data point nearest each station is fixed */
    cf_surface_settings_default(&s);
    s.epsilon = 0.02;
    s.n_stations = 2;
    s.stations[0] = 0.15;
    s.stations[1] = 0.6;
    CHECK(cf_smoother_surface(sm, a, &s, v, &info, &err) == CF_OK, "%s",
          err.msg);
    CHECK(info.reached && info.n_stations == 2, "nearest: outcome %d",
          info.outcome);
    for (int k = 0; k < 2; k++) {
        int idx = info.station_index[k] - 1;
        CHECK(idx >= 0 && idx < n && v[idx] == a->yu[idx] &&
                  fabs(a->xu[idx] - s.stations[k]) <= 0.006,
              "nearest: station %g held at point %d", s.stations[k], idx + 1);
    }
    /* exact: the thickness at the station itself is kept */
    s.thickness_mode = CF_THICKNESS_EXACT;
    s.stations[0] = 0.153;
    s.stations[1] = 0.617;
    CHECK(cf_smoother_surface(sm, a, &s, v, &info, &err) == CF_OK, "%s",
          err.msg);
    CHECK(info.reached, "exact: outcome %d", info.outcome);
    for (int k = 0; k < 2; k++)
        CHECK_ABS(info.thickness_after[k], info.thickness_before[k],
                  1e-12 * info.thickness_before[k], "exact station thickness");
    /* max: the station of maximum thickness is found and held */
    s.n_stations = 0;
    s.thickness_max = true;
    CHECK(cf_smoother_surface(sm, a, &s, v, &info, &err) == CF_OK, "%s",
          err.msg);
    CHECK(info.n_stations == 1 && info.station[0] > 0.3 &&
              info.station[0] < 0.45,
          "max thickness of SC(2)-0714 at x = %g", info.station[0]);
    CHECK_REL(info.thickness_before[0], 0.14, 0.01,
              "SC(2)-0714 is 14 percent thick");
    CHECK_ABS(info.thickness_after[0], info.thickness_before[0],
              1e-12, "max thickness kept");
    /* knot reduction: off gives n0 = 0, an explicit n0 the auto result */
    cf_surface_settings_default(&s);
    s.epsilon = 0.01;
    CHECK(cf_smoother_surface(sm, a, &s, v, &info, &err) == CF_OK, "%s",
          err.msg);
    s.knot_reduction = CF_KNOTS_FIXED;
    s.n0 = info.n0;
    CHECK(info.n0 > 0 &&
              cf_smoother_surface(sm, a, &s, v2, &i2, &err) == CF_OK,
          "explicit n0 = %d: %s", info.n0, err.msg);
    double dmax = 0.0, chg = 0.0;
    for (int i = 0; i < n; i++) {
        dmax = fmax(dmax, fabs(v[i] - v2[i]));
        chg = fmax(chg, fabs(v[i] - a->yu[i]));
    }
    /* both meet epsilon to 1e-6, at slightly different theta */
    CHECK(i2.reached && i2.n0 == info.n0 && dmax <= 1e-4 * chg,
          "explicit n0 reproduces auto (%.3g of %.3g)", dmax, chg);
    s.knot_reduction = CF_KNOTS_OFF;
    CHECK(cf_smoother_surface(sm, a, &s, v2, &i2, &err) == CF_OK &&
              i2.n0 == 0 && i2.reached,
          "knot reduction off: n0 %d", i2.n0);
    free(v);
    free(v2);
    tu_airfoil_free(&af);
}

/* Allocation failure: the k-th allocation fails, nothing leaks (ASan). */
static int alloc_budget;
static void *
failing_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return alloc_budget-- > 0 ? malloc(bytes) : NULL;
}
static void
plain_free(void *ctx, void *p)
{
    (void)ctx;
    free(p);
}

static void
check_alloc_failures(void)
{
    struct cf_allocator al = {failing_alloc, plain_free, NULL};
    for (int k = 0; k < 2; k++) {
        struct cf_error err;
        cf_error_init(&err);
        alloc_budget = k;
        cf_smoother *s = cf_smoother_create_with(100, &al, &err);
        CHECK(s == NULL && err.code == CF_ENOMEM, "allocation %d fails: %s",
              k + 1, err.msg);
    }
    alloc_budget = 2;
    cf_smoother *s = cf_smoother_create_with(100, &al, NULL);
    CHECK(s != NULL, "two allocations suffice");
    cf_smoother_destroy(s);
    cf_smoother_destroy(NULL);
}

/* Threads: each with its own workspace, all computing the same step;
 * the results must be bit-identical to the serial one. */
struct job {
    const struct cf_airfoil *af;           /* shared input */
    const struct cf_surface_settings *s;  /* shared settings */
    double *out;                           /* own output */
    int status;                            /* cf_status of the step */
};

static int
run_job(void *arg)
{
    struct job *j = arg;
    struct cf_error err;
    cf_smoother *w = cf_smoother_create(j->af->n_upper, &err);
    struct cf_step_info info;
    j->status = w ? (int)cf_smoother_surface(w, j->af, j->s, j->out, &info,
                                            &err)
                  : -1;
    cf_smoother_destroy(w);
    return 0;
}

static void
check_threads(void)
{
    struct tu_airfoil af;
    if (tu_load_normalized("sc20714.dat", &af) != 0) {
        CHECK(0, "load sc20714");
        tu_airfoil_free(&af);
        return;
    }
    struct cf_airfoil a = af.view;
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.epsilon = 0.01;
    int n = a.n_upper;
    double *ref = malloc(sizeof(double) * n);
    struct job serial = {&a, &s, ref, 0};
    run_job(&serial);
    enum { T = 4 };
    struct job jobs[T];
    thrd_t th[T];
    for (int k = 0; k < T; k++) {
        jobs[k] = (struct job){&a, &s, malloc(sizeof(double) * n), 0};
        CHECK(thrd_create(&th[k], run_job, &jobs[k]) == thrd_success,
              "thread %d", k);
    }
    for (int k = 0; k < T; k++) {
        thrd_join(th[k], NULL);
        CHECK(jobs[k].status == CF_OK &&
                  memcmp(jobs[k].out, ref, sizeof(double) * n) == 0,
              "thread %d result differs from the serial one", k);
        free(jobs[k].out);
    }
    free(ref);
    tu_airfoil_free(&af);
}

/* The wall-time budget: a budget too small for one more QP ends the
 * epsilon search with CF_SEARCH_LIMIT (an outcome, the result still a
 * valid fit), a negative one is refused, and a generous one changes
 * nothing. */
static void
check_time_limit(void)
{
    struct tu_airfoil af;
    if (tu_load_normalized("sc20714.dat", &af) != 0) {
        CHECK(0, "load sc20714");
        tu_airfoil_free(&af);
        return;
    }
    struct cf_airfoil a = af.view;
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.epsilon = 0.01;
    int n = a.n_upper;
    double *ref = malloc(sizeof(double) * n), *v = malloc(sizeof(double) * n);
    struct cf_step_info info;
    struct cf_error err;
    CHECK(cf_smoother_surface(sm, &a, &s, ref, &info, &err) == CF_OK &&
              info.outcome == CF_REACHED,
          "no limit: reached");
    s.time_limit_ms = 1e6;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_OK &&
              info.outcome == CF_REACHED &&
              memcmp(v, ref, sizeof(double) * n) == 0,
          "a generous limit changes nothing");
    s.time_limit_ms = 1e-6;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_OK &&
              info.outcome == CF_SEARCH_LIMIT,
          "a tiny limit stops the search (outcome %d)", (int)info.outcome);
    s.time_limit_ms = -1.0;
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_EINVAL &&
              strstr(err.msg, "time_limit_ms"),
          "negative limit refused: %s", err.msg);
    free(ref);
    free(v);
    tu_airfoil_free(&af);
}

/* A smooth full-precision surface (NACA 0012 evaluated in double, 2500
 * cosine-spaced points): its roughness is near rounding, and the bound
 * on E at the search's floor (fit.c) settles "epsilon too large" with
 * one solve at rho = 1e-9 instead of a search, whose E keeps the bound
 * and whose result keeps every promise. */
static void
check_smooth_floor(void)
{
    enum { N = 2500 };
    double *xs = malloc(sizeof(double) * N * 4), *yu = xs + N, *yl = yu + N,
           *v = yl + N;
    if (!xs) {
        CHECK(0, "smooth floor: no memory");
        return;
    }
    for (int i = 0; i < N; i++) {
        double x = 0.5 * (1.0 - cos(M_PI * i / (N - 1)));
        double t = 0.6 * (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                          0.2843 * x * x * x - 0.1036 * x * x * x * x);
        xs[i] = x;
        yu[i] = i == 0 ? 0.0 : t;
        yl[i] = -yu[i];
    }
    struct cf_airfoil a = {N, xs, yu, N, xs, yl};
    struct cf_surface_settings s;
    cf_surface_settings_default(&s);
    s.epsilon = 0.05;
    s.knot_reduction = CF_KNOTS_OFF;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(cf_smoother_surface(sm, &a, &s, v, &info, &err) == CF_OK, "%s",
          err.msg);
    CHECK(info.outcome == CF_EPSILON_TOO_LARGE && info.qp_solves <= 2,
          "smooth floor: outcome %d after %d QPs (roughness %.3g)",
          info.outcome, info.qp_solves, info.roughness_before);
    double ss = 0.0;
    for (int i = 0; i < N; i++)
        ss += (v[i] - yu[i]) * (v[i] - yu[i]);
    double e = 100.0 * sqrt(ss / N);
    CHECK(e < s.epsilon && fabs(e - info.epsilon_achieved) <=
                               1e-9 * s.epsilon,
          "smooth floor: E %.6g (reported %.6g)", e, info.epsilon_achieved);
    CHECK(info.roughness_after <= info.roughness_before,
          "smooth floor: roughness %.6g -> %.6g", info.roughness_before,
          info.roughness_after);
    free(xs);
}

int
main(void)
{
    struct cf_error err;
    sm = cf_smoother_create(4000, &err);
    if (!sm)
        return 3;
    const struct run runs[] = {
        {"sc20714.dat", CF_UPPER, 0.01, 0.0, 1.0},
        {"sc20714.dat", CF_LOWER, 0.01, 0.0, 1.0},
        {"sc20714.dat", CF_UPPER, 0.02, 0.04, 0.5},
        {"sc20410.dat", CF_UPPER, 0.01, 0.2, 0.7},
        {"sc20612.dat", CF_LOWER, 0.005, 0.0, 1.0},
        {"rae2822.dat", CF_LOWER, 0.01, 0.0, 1.0},
        {"rae2822_grid.dat", CF_UPPER, 0.005, 0.0, 1.0},
        {"naca0012_inv_grid.dat", CF_UPPER, 0.001, 0.1, 0.9},
        {"se2a_root.dat", CF_UPPER, 0.01, 0.0, 1.0},
        /* fixed points next to free jump rows: the dual stage's answer is
         * inaccurate there and hands its working set on (the second
         * stopped at the QP budget before) */
        {"prefoil_rae2822.dat", CF_LOWER, 0.05, 0.04, 0.96},
        {"s1223.dat", CF_LOWER, 0.02, 0.5, 1.0},
    };
    for (size_t k = 0; k < sizeof runs / sizeof runs[0]; k++)
        check_run(&runs[k]);
    check_errors();
    check_thickness_and_knots();
    check_alloc_failures();
    check_threads();
    check_time_limit();
    check_smooth_floor();
    cf_smoother_destroy(sm);
    return check_summary("test_surface");
}
