/*
 * lesection.c - the CFACS leading-edge section step (paper Steps 4-6,
 * method.md 3).
 *
 * Near the LE the surface is written x = g(y): the section runs from the
 * lower point k2L through the LE to the upper point k2U with sites t = y
 * (strictly increasing) and values x. Points whose consecutive slope
 * dx/ds stays below beta (k1) form the free part; the section extends
 * while y grows by at least delta per point (k2). The fit uses tau = 1,
 * the segment constraints (10) and the jump bounds (12) only; no
 * parameterization exponent, no knot reduction. Only x changes.
 */
#include "smoother_int.h"

#include "curvature.h"

#include <float.h>
#include <math.h>
#include <string.h>
#include <time.h>

static double
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* k1 and k2 (1-based) of one surface with s = sign * y. */
static void
section_ends(const double *x, const double *y, int n, double sign, double beta,
             double delta, int *k1, int *k2)
{
    int k = 1;
    while (k < n) {
        double dx = x[k] - x[k - 1], ds = sign * (y[k] - y[k - 1]);
        if (!(dx > 0.0 && dx < beta * ds))
            break;
        k++;
    }
    *k1 = k;
    int m = k;
    while (m < n && sign * (y[m] - y[m - 1]) >= delta)
        m++;
    *k2 = m;
}

static enum cf_status
check_le_settings(const struct cf_le_settings *s, struct cf_error *err)
{
    if (!isfinite(s->epsilon) || !(s->epsilon > 0.0))
        return CF_ERROR(err, CF_EINVAL, "epsilon must be > 0 (got %g)",
                        s->epsilon);
    if (!isfinite(s->beta) || !(s->beta > 0.0))
        return CF_ERROR(err, CF_EINVAL, "beta must be > 0 (got %g)", s->beta);
    if (!isfinite(s->delta) || !(s->delta > 0.0))
        return CF_ERROR(err, CF_EINVAL, "delta must be > 0 (got %g)", s->delta);
    if (s->max_qp_solves < 1)
        return CF_ERROR(err, CF_EINVAL, "max_qp_solves must be >= 1");
    if (!isfinite(s->time_limit_ms) || s->time_limit_ms < 0.0)
        return CF_ERROR(err, CF_EINVAL, "time_limit_ms must be >= 0");
    if (!isfinite(s->caller_slope))
        return CF_ERROR(err, CF_EINVAL, "caller_slope must be finite");
    return CF_OK;
}

/* Builds t = y-hat and x-hat of the section into t and xs. */
static int
gather_section(const struct cf_airfoil *af, int k2l, int k2u, double *t,
               double *xs)
{
    int m = 0;
    for (int i = k2l - 1; i >= 1; i--) {
        t[m] = af->yl[i];
        xs[m++] = af->xl[i];
    }
    t[m] = af->yu[0];
    xs[m++] = af->xu[0];
    for (int i = 1; i < k2u; i++) {
        t[m] = af->yu[i];
        xs[m++] = af->xu[i];
    }
    return m;
}

static void
le_diagnostics(cf_smoother *sm, struct cf_step_info *info)
{
    int n = sm->n;
    double mx = 0.0, ss = 0.0, c2 = 0.0;
    for (int i = 0; i < n; i++) {
        double d = fabs(sm->v[i] - sm->y[i]);
        mx = d > mx ? d : mx;
        ss += d * d;
    }
    info->max_abs_change = mx;
    info->rms_change = sqrt(ss / n);
    for (int r = 0; r < n - 4; r++)
        c2 += sm->c[r] * sm->c[r];
    info->roughness_before = c2;
    if (cf__fit_roughness(sm, sm->v, &info->roughness_after, NULL) != CF_OK)
        info->roughness_after = c2;
    info->active_bounds = cf__fit_active_bounds(sm, sm->v);
    /* curvature along the section, lower to upper: x = g(t) */
    for (int i = 1; i + 1 < n; i++) {
        sm->kap_before[i] =
            -cf_curvature_menger(sm->y[i - 1], sm->t[i - 1], sm->y[i], sm->t[i],
                                 sm->y[i + 1], sm->t[i + 1]);
        sm->kap_after[i] =
            -cf_curvature_menger(sm->v[i - 1], sm->t[i - 1], sm->v[i], sm->t[i],
                                 sm->v[i + 1], sm->t[i + 1]);
    }
    int from = info->n1 - 1 > 1 ? info->n1 - 1 : 1;
    int to = info->n2 - 1 < n - 2 ? info->n2 - 1 : n - 2;
    cf_curvature_counts(sm->kap_before, from, to, &info->extrema_before,
                        &info->sign_changes_before);
    cf_curvature_counts(sm->kap_after, from, to, &info->extrema_after,
                        &info->sign_changes_after);
}

/* Writes the section's x back into the two surfaces' outputs. */
static void
scatter_section(const cf_smoother *sm, const struct cf_airfoil *af, int k2l,
                double *xu_out, double *xl_out)
{
    memcpy(xu_out, af->xu, sizeof(double) * (size_t)af->n_upper);
    memcpy(xl_out, af->xl, sizeof(double) * (size_t)af->n_lower);
    int le = k2l - 1; /* 0-based index of the LE point in the section */
    double noise = 0.0;
    for (int m = 0; m < sm->n; m++)
        noise = fabs(sm->y[m]) > noise ? fabs(sm->y[m]) : noise;
    noise *= 8.0 * DBL_EPSILON; /* rounding-level changes are no change */
    for (int m = 0; m < sm->n; m++) {
        if (sm->fixed[m] || fabs(sm->v[m] - sm->y[m]) <= noise)
            continue;
        if (m < le)
            xl_out[le - m] = sm->v[m];
        else if (m == le)
            xu_out[0] = xl_out[0] = sm->v[m];
        else
            xu_out[m - le] = sm->v[m];
    }
}

static enum cf_status
run_le(cf_smoother *sm, const struct cf_airfoil *af,
       const struct cf_le_settings *s, struct cf_step_info *info,
       struct cf_error *err)
{
    section_ends(af->xu, af->yu, af->n_upper, 1.0, s->beta, s->delta,
                 &info->k1_upper, &info->k2_upper);
    section_ends(af->xl, af->yl, af->n_lower, -1.0, s->beta, s->delta,
                 &info->k1_lower, &info->k2_lower);
    if (info->k1_upper >= info->k2_upper - 4 ||
        info->k1_lower >= info->k2_lower - 4)
        info->warnings |= CF_WARN_LE_FEW_POINTS;
    int n = info->k2_upper + info->k2_lower - 1;
    info->n = n;
    info->n1 = info->k2_lower - info->k1_lower + 1;
    info->n2 = n - info->k2_upper + info->k1_upper;
    info->alpha_bar = 1.0;
    if (n < 5 || !(info->n1 < info->n2 - 1)) {
        info->outcome = CF_NO_FREE_POINT;
        return CF_OK;
    }
    double *t = sm->kap_before, *xs = sm->kap_after, *w = sm->scratch2;
    gather_section(af, info->k2_lower, info->k2_upper, t, xs);
    for (int i = 0; i < n; i++)
        w[i] = 1.0;
    enum cf_status st = cf__fit_prepare(sm, t, xs, w, n, err);
    if (st != CF_OK)
        return st;
    for (int i = 0; i < n; i++)
        sm->fixed[i] = (i <= info->n1 - 1 || i >= info->n2 - 1);
    if (s->fix_le_point)
        sm->fixed[info->k2_lower - 1] = 1;
    sm->order_le = info->k2_lower - 1;
    sm->order_slope = s->caller_slope;
    /* neighbours whose x ties (or runs backwards) in the caller's frame
     * stay as they are: moved, rounding in that frame could break the tie
     * the other way and the result would read back with another LE */
    for (int i = 0; s->caller_slope != 0.0 && i + 1 < n; i++) {
        double sign = i < sm->order_le ? -1.0 : 1.0;
        double gap_c = sign * ((sm->y[i + 1] - sm->y[i]) -
                               s->caller_slope * (sm->t[i + 1] - sm->t[i]));
        if (!(gap_c > 0.0))
            sm->fixed[i] = sm->fixed[i + 1] = 1;
    }
    st = cf__fit_load_rows(sm, err);
    if (st != CF_OK)
        return st;
    info->rho = 1.0;
    st = cf__fit_search_epsilon(sm, s->epsilon, info, err);
    if (st != CF_OK)
        return st;
    le_diagnostics(sm, info);
    return CF_OK;
}

enum cf_status
cf_smoother_le(cf_smoother *sm, const struct cf_airfoil *af,
               const struct cf_le_settings *s, double *xu_out, double *xl_out,
               struct cf_step_info *info, struct cf_error *err)
{
    double t0 = now_ms();
    memset(info, 0, sizeof *info);
    if (!sm || !af || !s || !xu_out || !xl_out)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    enum cf_status st = check_le_settings(s, err);
    if (st == CF_OK)
        st =
            cf_airfoil_check_surface(af->xu, af->yu, af->n_upper, "upper", err);
    if (st == CF_OK)
        st =
            cf_airfoil_check_surface(af->xl, af->yl, af->n_lower, "lower", err);
    if (st != CF_OK)
        return st;
    if (af->xu[0] != af->xl[0] || af->yu[0] != af->yl[0])
        return CF_ERROR(err, CF_EINVAL, "the surfaces must share the LE point");
    if (af->n_upper + af->n_lower - 1 > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT,
                        "LE section may exceed the workspace "
                        "size %d",
                        sm->n_max);
    info->epsilon_target = s->epsilon;
    sm->qp_solves = sm->factorizations = 0;
    sm->max_qp = s->max_qp_solves;
    sm->deadline_ms = s->time_limit_ms > 0.0 ? t0 + s->time_limit_ms : 0.0;
    sm->n = 0;
    st = run_le(sm, af, s, info, err);
    if (st != CF_OK)
        return st;
    if (info->outcome == CF_NO_FREE_POINT) {
        memcpy(xu_out, af->xu, sizeof(double) * (size_t)af->n_upper);
        memcpy(xl_out, af->xl, sizeof(double) * (size_t)af->n_lower);
    } else {
        scatter_section(sm, af, info->k2_lower, xu_out, xl_out);
    }
    info->reached = info->outcome == CF_REACHED;
    info->qp_solves = sm->qp_solves;
    info->factorizations = sm->factorizations;
    info->kkt_residual = sm->kkt;
    info->elapsed_ms = now_ms() - t0;
    return CF_OK;
}
