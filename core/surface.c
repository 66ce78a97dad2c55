/*
 * surface.c - the CFACS surface step (paper Steps 1-3, method.md 2) and
 * the analysis helpers that share its spline machinery.
 *
 * Order of work: validate, parameterize t = (x - x_LE)^abar, prepare the
 * fit (spline, row weights of A, bands), fix the points outside the
 * segment and at thickness stations, choose n0 (knot reduction), search
 * rho for the target epsilon, then copy the result (fixed points
 * bit-identical) and compute the diagnostics of method.md 4.
 */
#include "side_int.h"

#include "curvature.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define THIN_GAP 0.01 /* crossing rows where the surfaces are this close */
#include <time.h>

static double
max_abs_of(const double *v, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fabs(v[i]) > m ? fabs(v[i]) : m;
    return m;
}

static double
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static enum cf_status
check_settings(const struct cf_surface_settings *s, struct cf_error *err)
{
    enum cf_status st =
        cf__side_check_settings(s->surface, s->x_start, s->x_end, s->n_stations,
                                s->stations, s->alpha_bar, err);
    if (st != CF_OK)
        return st;
    if (!isfinite(s->epsilon) || !(s->epsilon > 0.0))
        return CF_ERROR(err, CF_EINVAL, "epsilon must be > 0 (got %g)",
                        s->epsilon);
    if (s->thickness_mode != CF_THICKNESS_NEAREST &&
        s->thickness_mode != CF_THICKNESS_EXACT)
        return CF_ERROR(err, CF_EINVAL, "unknown thickness mode");
    if (!isfinite(s->tau0) || !(s->tau0 > 0.0))
        return CF_ERROR(err, CF_EINVAL, "tau0 must be > 0 (got %g)", s->tau0);
    if (s->tau != CF_TAU_PAPER && s->tau != CF_TAU_UNIFORM)
        return CF_ERROR(err, CF_EINVAL, "unknown tau mode");
    if (s->knot_reduction != CF_KNOTS_AUTO &&
        s->knot_reduction != CF_KNOTS_OFF &&
        s->knot_reduction != CF_KNOTS_FIXED)
        return CF_ERROR(err, CF_EINVAL, "unknown knot reduction mode");
    if (s->max_qp_solves < 1)
        return CF_ERROR(err, CF_EINVAL, "max_qp_solves must be >= 1");
    if (!isfinite(s->time_limit_ms) || s->time_limit_ms < 0.0)
        return CF_ERROR(err, CF_EINVAL, "time_limit_ms must be >= 0");
    if (!isfinite(s->caller_slope))
        return CF_ERROR(err, CF_EINVAL, "caller_slope must be finite");
    return CF_OK;
}

/* Prepares the spline of the other surface in sm->aux / sm->aux_a. */
static enum cf_status
prepare_other(cf_smoother *sm, const struct cf__side *o, struct cf_error *err)
{
    double *t = sm->kap_after; /* free until the diagnostics */
    for (int i = 0; i < o->n; i++)
        t[i] = cf__side_t(o, o->x[i]);
    enum cf_status st = cf__spline_setup(&sm->aux, t, o->n, err);
    if (st != CF_OK)
        return st;
    return cf__spline_interpolate(&sm->aux, o->y, sm->aux_a, err);
}

/* Fixes the points outside [n1, n2] and sets the stations up. */
static void
setup_constraints(cf_smoother *sm, const struct cf_surface_settings *s,
                  const struct cf__side *me, const struct cf__side *o,
                  struct cf_step_info *info)
{
    int n = me->n;
    for (int i = 0; i < n; i++)
        sm->fixed[i] = (i <= info->n1 - 1 || i >= info->n2 - 1);
    int ns = 0;
    for (int k = 0; k < s->n_stations; k++)
        info->station[ns++] = s->stations[k];
    if (s->thickness_max)
        info->station[ns++] =
            cf__side_max_thickness_station(sm, me, o, s->surface);
    info->n_stations = ns;
    sm->n_exact = 0;
    for (int k = 0; k < ns; k++) {
        double xs = info->station[k];
        double xa = me->x[0] + xs;
        info->thickness_before[k] =
            cf__side_thickness_at(sm, me, sm->ay, o, s->surface, xa);
        int idx = cf__side_nearest_index(sm->scratch2, n, xs);
        info->station_index[k] = idx + 1;
        if (sm->fixed[idx] && s->thickness_mode == CF_THICKNESS_NEAREST)
            info->warnings |= CF_WARN_STATION_FIXED;
        bool inside =
            xs > sm->scratch2[info->n1 - 1] && xs < sm->scratch2[info->n2 - 1];
        if (s->thickness_mode == CF_THICKNESS_NEAREST)
            sm->fixed[idx] = 1;
        else if (inside)
            sm->exact_t[sm->n_exact++] = pow(xs, me->abar);
    }
}

/* A rotated caller's frame (method.md 1): there x_caller ~ x - slope y
 * changes with y, and the re-read of the result must find the same LE.
 * Near the LE (where |slope dy| >= 1e-2 dx) a pair whose caller x does not
 * increase is fixed as it is, and the others keep their caller gap
 * (fit.c's ordering rows); a point the step could make farther from the
 * TE midpoint than the LE (y^2 within 0.1 % of 2x - x^2) is fixed. */
/* The room to the other surface o at each point of this one (linear
 * between o's points, the reader's own test of crossing surfaces), where
 * under THIN_GAP of the chord: the surface step keeps 0.1 of it (fit.c's
 * crossing rows), so a step never makes the surfaces cross. */
static void
keep_off_other(cf_smoother *sm, const double *xr, const struct cf__side *o,
               bool upper)
{
    int n = sm->n, j = 0;
    sm->gap_sign = upper ? -1.0 : 1.0;
    for (int i = 0; i < n; i++) {
        sm->gap_other[i] = 0.0;
        double x = xr[i];
        while (j + 1 < o->n && o->x[j + 1] - o->x[0] < x)
            j++;
        if (i == 0 || j + 1 >= o->n)
            continue;
        double x0 = o->x[j] - o->x[0], x1 = o->x[j + 1] - o->x[0];
        if (!(x1 > x0) || x < x0 || x > x1)
            continue;
        double f = (x - x0) / (x1 - x0);
        double yo = o->y[j] + f * (o->y[j + 1] - o->y[j]);
        double gap = sm->gap_sign * (yo - sm->y[i]);
        if (gap > 0.0 && gap < THIN_GAP)
            sm->gap_other[i] = gap;
    }
}

static void
keep_le_rule(cf_smoother *sm, const double *xr, const struct cf__side *o,
             double slope)
{
    int n = sm->n;
    memcpy(sm->xsurf, xr, sizeof(double) * (size_t)n);
    sm->surf_slope = slope;
    sm->surf_xc_point = -1;
    if (slope == 0.0)
        return;
    /* the reader first splits at the smallest caller x (method.md 1):
     * that point stays the smallest, so the split it tries is the same
     * (fit.c's caller-x rows keep the others above it) */
    double xc_min = HUGE_VAL;
    for (int i = 0; i < n; i++)
        if (xr[i] - slope * sm->y[i] < xc_min) {
            xc_min = xr[i] - slope * sm->y[i];
            sm->surf_xc_point = i;
        }
    for (int i = 0; i < o->n; i++)
        if ((o->x[i] - o->x[0]) - slope * o->y[i] < xc_min) {
            xc_min = (o->x[i] - o->x[0]) - slope * o->y[i];
            sm->surf_xc_point = -1;
        }
    sm->surf_xc_min = xc_min;
    if (sm->surf_xc_point >= 0)
        sm->fixed[sm->surf_xc_point] = 1;
    for (int i = 1; i < n; i++) {
        double dx = xr[i] - xr[i - 1], dy = sm->y[i] - sm->y[i - 1];
        if (fabs(slope * dy) >= 1e-2 * dx && !(dx - slope * dy > 0.0))
            sm->fixed[i - 1] = sm->fixed[i] = 1;
        double lim = 2.0 * xr[i] - xr[i] * xr[i];
        if (sm->y[i] * sm->y[i] >= 0.999 * lim)
            sm->fixed[i] = 1;
    }
}

static enum cf_status
choose_n0(cf_smoother *sm, const struct cf_surface_settings *s,
          struct cf_step_info *info, bool *too_small, struct cf_error *err)
{
    int n = sm->n;
    *too_small = false;
    sm->n0 = 0;
    if (info->n2 != n || s->knot_reduction == CF_KNOTS_OFF)
        return cf__fit_load_rows(sm, err);
    if (s->knot_reduction == CF_KNOTS_FIXED) {
        if (s->n0 < 1 || s->n0 > n - 4)
            return CF_ERROR(err, CF_EINVAL, "n0 = %d outside [1, %d]", s->n0,
                            n - 4);
        sm->n0 = s->n0;
        enum cf_status st = cf__fit_load_rows(sm, err);
        if (st != CF_OK)
            return st;
        double e;
        bool feasible;
        st = cf__fit_least_distance(sm, &e, &feasible, err);
        if (st != CF_OK)
            return st;
        if (!feasible)
            return CF_ERROR(err, CF_EINVAL,
                            "knot reduction from n0 = %d conflicts with the "
                            "fixed points",
                            s->n0);
        info->epsilon_achieved = e;
        *too_small = e > s->epsilon;
        memcpy(sm->v_hi, sm->v, sizeof(double) * (size_t)n);
        sm->hi_ok = true;
        return CF_OK;
    }
    int lo = info->n1 > 2 ? info->n1 - 1 : 1;
    enum cf_status st = cf__fit_search_n0(sm, lo, 0.05 * s->epsilon, info, err);
    if (st != CF_OK)
        return st;
    if (sm->n0 == 0)
        info->warnings |= CF_WARN_N0_NONE;
    return cf__fit_load_rows(sm, err);
}

static enum cf_status
diagnostics(cf_smoother *sm, const struct cf_surface_settings *s,
            const struct cf__side *me, const struct cf__side *o,
            struct cf_step_info *info, struct cf_error *err)
{
    int n = me->n;
    double mx = 0.0, ss = 0.0, c2 = 0.0;
    for (int i = 0; i < n; i++) {
        double d = fabs(sm->v[i] - me->y[i]);
        mx = d > mx ? d : mx;
        ss += d * d;
    }
    info->max_abs_change = mx;
    info->rms_change = sqrt(ss / n);
    for (int r = 0; r < n - 4; r++)
        c2 += sm->c[r] * sm->c[r];
    info->roughness_before = c2;
    enum cf_status st =
        cf__fit_roughness(sm, sm->v, &info->roughness_after, err);
    if (st != CF_OK)
        return st;
    info->active_bounds = cf__fit_active_bounds(sm, sm->v);
    cf_curvature_three_point(me->x, me->y, n, s->surface, sm->kap_before);
    cf_curvature_three_point(me->x, sm->v, n, s->surface, sm->kap_after);
    int from = info->n1 - 1 > 1 ? info->n1 - 1 : 1;
    int to = info->n2 - 1 < n - 2 ? info->n2 - 1 : n - 2;
    cf_curvature_counts(sm->kap_before, from, to, &info->extrema_before,
                        &info->sign_changes_before);
    cf_curvature_counts(sm->kap_after, from, to, &info->extrema_after,
                        &info->sign_changes_after);
    st = cf__spline_interpolate(&sm->sp, sm->v, sm->scratch1, err);
    if (st != CF_OK)
        return st;
    for (int k = 0; k < info->n_stations; k++)
        info->thickness_after[k] = cf__side_thickness_at(
            sm, me, sm->scratch1, o, s->surface, me->x[0] + info->station[k]);
    return CF_OK;
}

static enum cf_status
run_surface(cf_smoother *sm, const struct cf_airfoil *af,
            const struct cf_surface_settings *s, struct cf_step_info *info,
            struct cf__side *me, struct cf_error *err)
{
    struct cf__side o;
    bool upper = s->surface == CF_UPPER;
    *me = (struct cf__side){upper ? af->xu : af->xl, upper ? af->yu : af->yl,
                            upper ? af->n_upper : af->n_lower, 0.5};
    o = (struct cf__side){upper ? af->xl : af->xu, upper ? af->yl : af->yu,
                          upper ? af->n_lower : af->n_upper, 0.5};
    bool need_other = s->n_stations > 0 || s->thickness_max;
    enum cf_status st = cf_airfoil_check_surface(
        me->x, me->y, me->n, upper ? "upper" : "lower", err);
    if (st == CF_OK && (o.n > 0 || need_other))
        st = cf_airfoil_check_surface(o.x, o.y, o.n, upper ? "lower" : "upper",
                                      err);
    if (st != CF_OK)
        return st;
    if (o.n > 0 && (o.x[0] != me->x[0] || o.y[0] != me->y[0]))
        return CF_ERROR(err, CF_EINVAL, "the surfaces must share the LE point");
    if (me->n > sm->n_max || o.n > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT,
                        "surface of %d points exceeds the "
                        "workspace size %d",
                        me->n > o.n ? me->n : o.n, sm->n_max);
    if (s->alpha_bar > 0.0)
        me->abar = s->alpha_bar;
    else if (!cf_airfoil_alpha_bar(me->x, me->y, me->n, &me->abar))
        info->warnings |= CF_WARN_ABAR_DEFAULT;
    if (o.n > 0)
        (void)cf_airfoil_alpha_bar(o.x, o.y, o.n, &o.abar);
    info->alpha_bar = me->abar;
    int n = me->n;
    double *t = sm->kap_before, *w = sm->kap_after, *xr = sm->scratch2;
    for (int i = 0; i < n; i++) {
        xr[i] = me->x[i] - me->x[0];
        t[i] = cf__side_t(me, me->x[i]);
        double xx = fabs(xr[i] * (1.0 - xr[i]));
        w[i] = s->tau == CF_TAU_UNIFORM ? 1.0 : s->tau0 / (s->tau0 + xx);
    }
    st = cf__fit_prepare(sm, t, me->y, w, n, err);
    if (st != CF_OK)
        return st;
    info->n1 =
        s->x_start <= 0.0 ? 1 : cf__side_nearest_index(xr, n, s->x_start) + 1;
    info->n2 =
        s->x_end >= 1.0 ? n : cf__side_nearest_index(xr, n, s->x_end) + 1;
    if (!(info->n1 < info->n2 - 1))
        return CF_ERROR(err, CF_EINVAL,
                        "segment [%g, %g] maps to points %d..%d: no free point",
                        s->x_start, s->x_end, info->n1, info->n2);
    if (o.n > 0 && need_other) { /* only thickness needs the other side */
        st = prepare_other(sm, &o, err);
        if (st != CF_OK)
            return st;
    }
    setup_constraints(sm, s, me, &o, info);
    keep_le_rule(sm, xr, &o, s->caller_slope);
    keep_off_other(sm, xr, &o, upper);
    bool too_small;
    st = choose_n0(sm, s, info, &too_small, err);
    if (st != CF_OK)
        return st;
    info->n0 = sm->n0;
    if (too_small) {
        info->outcome = CF_EPSILON_TOO_SMALL;
        info->theta = 1.0;
        info->one_minus_theta = 0.0;
        info->rho = HUGE_VAL;
        cf__fit_keep_promises(sm, info);
    } else {
        info->rho = 1.0;
        st = cf__fit_search_epsilon(sm, s->epsilon, info, err);
        if (st != CF_OK)
            return st;
    }
    return diagnostics(sm, s, me, &o, info, err);
}

enum cf_status
cf_smoother_surface(cf_smoother *sm, const struct cf_airfoil *af,
                    const struct cf_surface_settings *s, double *y_out,
                    struct cf_step_info *info, struct cf_error *err)
{
    double t0 = now_ms();
    memset(info, 0, sizeof *info);
    info->n1 = info->n2 = 0;
    if (!sm || !af || !s || !y_out)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    enum cf_status st = check_settings(s, err);
    if (st != CF_OK)
        return st;
    info->epsilon_target = s->epsilon;
    sm->qp_solves = sm->factorizations = 0;
    sm->max_qp = s->max_qp_solves;
    sm->deadline_ms = s->time_limit_ms > 0.0 ? t0 + s->time_limit_ms : 0.0;
    struct cf__side me;
    st = run_surface(sm, af, s, info, &me, err);
    if (st != CF_OK)
        return st;
    info->n = me.n;
    /* a change at rounding level is no change: such points stay
     * bit-identical (a step that cannot move anything moves nothing) */
    double noise = 8.0 * DBL_EPSILON * max_abs_of(me.y, me.n);
    for (int i = 0; i < me.n; i++)
        y_out[i] = sm->fixed[i] || fabs(sm->v[i] - me.y[i]) <= noise ? me.y[i]
                                                                     : sm->v[i];
    info->reached = info->outcome == CF_REACHED;
    info->qp_solves = sm->qp_solves;
    info->factorizations = sm->factorizations;
    info->kkt_residual = sm->kkt;
    info->elapsed_ms = now_ms() - t0;
    return CF_OK;
}

/* Sites t = (x - x_0)^abar of one surface into t; abar from the data
 * unless given. */
static enum cf_status
surface_sites(const double *x, const double *y, int n, double alpha_bar,
              double *t, double *abar, struct cf_error *err)
{
    enum cf_status st = cf_airfoil_check_surface(x, y, n, "surface", err);
    if (st != CF_OK)
        return st;
    if (!isfinite(alpha_bar) || alpha_bar < 0.0)
        return CF_ERROR(err, CF_EINVAL, "alpha_bar must be > 0 (or 0: auto)");
    if (alpha_bar > 0.0)
        *abar = alpha_bar;
    else
        (void)cf_airfoil_alpha_bar(x, y, n, abar);
    for (int i = 0; i < n; i++)
        t[i] = i == 0 ? 0.0 : pow(x[i] - x[0], *abar);
    return CF_OK;
}

enum cf_status
cf_smoother_analytic_curvature(cf_smoother *sm, const double *x,
                               const double *y, int n, enum cf_surface surface,
                               double alpha_bar, double *kappa,
                               double *abar_used, struct cf_error *err)
{
    if (!sm || !kappa)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    if (n > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT, "%d points exceed the workspace (%d)",
                        n, sm->n_max);
    double abar = 0.5;
    enum cf_status st =
        surface_sites(x, y, n, alpha_bar, sm->scratch1, &abar, err);
    if (st != CF_OK)
        return st;
    sm->n = sm->nj = 0; /* the fit state is gone */
    st = cf__spline_setup(&sm->aux, sm->scratch1, n, err);
    if (st == CF_OK)
        st = cf__spline_interpolate(&sm->aux, y, sm->aux_a, err);
    if (st != CF_OK)
        return st;
    double p = 1.0 / abar, sign = surface == CF_UPPER ? -1.0 : 1.0;
    for (int i = 1; i < n; i++) {
        double t = sm->scratch1[i], f1, f2;
        cf__spline_eval(&sm->aux, sm->aux_a, t, NULL, &f1, &f2);
        double x1 = p * pow(t, p - 1.0), x2 = p * (p - 1.0) * pow(t, p - 2.0);
        double den = pow(x1 * x1 + f1 * f1, 1.5);
        kappa[i] = den > 0.0 ? sign * (x1 * f2 - f1 * x2) / den : 0.0;
        if (!isfinite(kappa[i]))
            return CF_ERROR(err, CF_ENUMERIC,
                            "analytic curvature not finite at point %d", i + 1);
    }
    if (abar_used)
        *abar_used = abar;
    return CF_OK;
}

enum cf_status
cf_smoother_roughness(cf_smoother *sm, const double *x, const double *y, int n,
                      double alpha_bar, double *roughness, struct cf_error *err)
{
    if (!sm || !roughness)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    if (n > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT, "%d points exceed the workspace (%d)",
                        n, sm->n_max);
    double abar = 0.5;
    enum cf_status st =
        surface_sites(x, y, n, alpha_bar, sm->kap_before, &abar, err);
    if (st != CF_OK)
        return st;
    for (int i = 0; i < n; i++)
        sm->kap_after[i] = 1.0;
    st = cf__fit_prepare(sm, sm->kap_before, y, sm->kap_after, n, err);
    if (st != CF_OK)
        return st;
    double sum = 0.0;
    for (int r = 0; r < n - 4; r++)
        sum += sm->c[r] * sm->c[r];
    *roughness = sum;
    return CF_OK;
}
