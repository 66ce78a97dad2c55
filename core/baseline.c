/*
 * baseline.c - settings defaults of the baseline smoothers and the step
 * frame they share: geometry checks, parameterization, segment, stations
 * and the diagnostics of method.md 4, computed exactly as the CFACS
 * surface step computes them (same jump map A, same thickness of the
 * spline representation, same max-thickness station), so that a
 * comparison sees differences of method only.
 */
#include "baseline_int.h"

#include "curvature.h"

#include <math.h>
#include <string.h>
#include <time.h>

void
cf_smoothing_spline_settings_default(struct cf_smoothing_spline_settings *s)
{
    memset(s, 0, sizeof *s);
    s->surface = CF_UPPER;
    s->epsilon = 0.0;
    s->x_start = 0.0;
    s->x_end = 1.0;
    s->hold_stations = false;
    s->alpha_bar = 0.0;
    s->max_solves = 200;
    s->time_limit_ms = 0.0;
}

void
cf_cdisc_settings_default(struct cf_cdisc_settings *s)
{
    memset(s, 0, sizeof *s);
    s->surface = CF_UPPER;
    s->x_start = 0.0;
    s->x_end = 1.0;
    s->lambda = 0.5;
    s->sweeps = 100;
    s->epsilon = 0.0;
    s->param = CF_CDISC_PARAM_X;
    s->alpha_bar = 0.0;
    s->rescale_thickness = false;
}

double
cf__bl_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

double
cf__bl_epsilon(const double *v, const double *y, int n)
{
    double ss = 0.0;
    for (int i = 0; i < n; i++)
        ss += (v[i] - y[i]) * (v[i] - y[i]);
    return 100.0 * sqrt(ss / n);
}

enum cf_status
cf__bl_check_common(const struct cf__bl_common *c, struct cf_error *err)
{
    return cf__side_check_settings(c->surface, c->x_start, c->x_end,
                                   c->n_stations, c->stations, c->alpha_bar,
                                   err);
}

/* Thickness at x of the representation: the treated surface's
 * not-a-knot spline in t (coefficients a in sm->sp) against the other's
 * (sm->aux), as the CFACS step measures it. */
static double
thickness_at(const cf_smoother *sm, const struct cf__bl_step *st,
             const double *a, double x)
{
    return cf__side_thickness_at(sm, &st->me, a, &st->o, st->surface, x);
}

/* Station (x - x_LE) of maximum thickness of the incoming geometry, by
 * the CFACS step's rule. */
static double
max_thickness_station(const cf_smoother *sm, const struct cf__bl_step *st)
{
    return cf__side_max_thickness_station(sm, &st->me, &st->o, st->surface);
}

/* Spline of the other surface in sm->aux / sm->aux_a. */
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

static enum cf_status
check_geometry(cf_smoother *sm, const struct cf_airfoil *af, bool need_other,
               struct cf__bl_step *st, struct cf_error *err)
{
    bool upper = st->surface == CF_UPPER;
    st->me = (struct cf__side){upper ? af->xu : af->xl, upper ? af->yu : af->yl,
                               upper ? af->n_upper : af->n_lower, 0.5};
    st->o = (struct cf__side){upper ? af->xl : af->xu, upper ? af->yl : af->yu,
                              upper ? af->n_lower : af->n_upper, 0.5};
    enum cf_status rc = cf_airfoil_check_surface(
        st->me.x, st->me.y, st->me.n, upper ? "upper" : "lower", err);
    if (rc == CF_OK && (st->o.n > 0 || need_other))
        rc = cf_airfoil_check_surface(st->o.x, st->o.y, st->o.n,
                                      upper ? "lower" : "upper", err);
    if (rc != CF_OK)
        return rc;
    if (st->o.n > 0 && (st->o.x[0] != st->me.x[0] || st->o.y[0] != st->me.y[0]))
        return CF_ERROR(err, CF_EINVAL, "the surfaces must share the LE point");
    if (st->me.n > sm->n_max || st->o.n > sm->n_max)
        return CF_ERROR(err, CF_ELIMIT,
                        "surface of %d points exceeds the workspace size %d",
                        st->me.n > st->o.n ? st->me.n : st->o.n, sm->n_max);
    return CF_OK;
}

enum cf_status
cf__bl_begin(cf_smoother *sm, const struct cf_airfoil *af,
             const struct cf__bl_common *c, struct cf__bl_step *st,
             struct cf_step_info *info, struct cf_error *err)
{
    memset(st, 0, sizeof *st);
    st->t0_ms = cf__bl_now_ms();
    st->surface = c->surface;
    bool need_other = c->n_stations > 0 || c->thickness_max;
    enum cf_status rc = check_geometry(sm, af, need_other, st, err);
    if (rc != CF_OK)
        return rc;
    struct cf__side *me = &st->me;
    if (c->alpha_bar > 0.0)
        me->abar = c->alpha_bar;
    else if (!cf_airfoil_alpha_bar(me->x, me->y, me->n, &me->abar))
        info->warnings |= CF_WARN_ABAR_DEFAULT;
    if (st->o.n > 0)
        (void)cf_airfoil_alpha_bar(st->o.x, st->o.y, st->o.n, &st->o.abar);
    info->alpha_bar = me->abar;
    int n = me->n;
    double *t = sm->kap_before, *w = sm->kap_after, *xr = sm->scratch1;
    for (int i = 0; i < n; i++) {
        xr[i] = me->x[i] - me->x[0];
        t[i] = cf__side_t(me, me->x[i]);
        w[i] = 1.0;
    }
    rc = cf__fit_prepare(sm, t, me->y, w, n, err);
    if (rc != CF_OK)
        return rc;
    info->n = n;
    info->n1 =
        c->x_start <= 0.0 ? 1 : cf__side_nearest_index(xr, n, c->x_start) + 1;
    info->n2 =
        c->x_end >= 1.0 ? n : cf__side_nearest_index(xr, n, c->x_end) + 1;
    if (!(info->n1 < info->n2 - 1))
        return CF_ERROR(err, CF_EINVAL,
                        "segment [%g, %g] maps to points %d..%d: no free point",
                        c->x_start, c->x_end, info->n1, info->n2);
    for (int i = 0; i < n; i++)
        sm->fixed[i] = (i <= info->n1 - 1 || i >= info->n2 - 1);
    if (st->o.n > 0) {
        rc = prepare_other(sm, &st->o, err);
        if (rc != CF_OK)
            return rc;
        st->other = true;
    }
    int ns = 0;
    for (int k = 0; k < c->n_stations; k++)
        info->station[ns++] = c->stations[k];
    if (c->thickness_max)
        info->station[ns++] = max_thickness_station(sm, st);
    info->n_stations = ns;
    for (int k = 0; k < ns; k++) {
        double xs = info->station[k];
        int idx = cf__side_nearest_index(xr, n, xs);
        info->thickness_before[k] = thickness_at(sm, st, sm->ay, me->x[0] + xs);
        info->station_index[k] = idx + 1;
        if (c->stations_act && sm->fixed[idx])
            info->warnings |= CF_WARN_STATION_FIXED;
    }
    return CF_OK;
}

enum cf_status
cf__bl_finish(cf_smoother *sm, const struct cf__bl_step *st, const double *v,
              struct cf_step_info *info, struct cf_error *err)
{
    const struct cf__side *me = &st->me;
    int n = me->n;
    double mx = 0.0, ss = 0.0, c2 = 0.0;
    for (int i = 0; i < n; i++) {
        double d = fabs(v[i] - me->y[i]);
        mx = d > mx ? d : mx;
        ss += d * d;
    }
    info->n = n;
    info->max_abs_change = mx;
    info->rms_change = sqrt(ss / n);
    info->epsilon_achieved = 100.0 * info->rms_change;
    for (int r = 0; r < n - 4; r++)
        c2 += sm->c[r] * sm->c[r];
    info->roughness_before = c2;
    enum cf_status rc = cf__fit_roughness(sm, v, &info->roughness_after, err);
    if (rc != CF_OK)
        return rc;
    info->active_bounds = cf__fit_active_bounds(sm, v);
    cf_curvature_three_point(me->x, me->y, n, st->surface, sm->kap_before);
    cf_curvature_three_point(me->x, v, n, st->surface, sm->kap_after);
    int from = info->n1 - 1 > 1 ? info->n1 - 1 : 1;
    int to = info->n2 - 1 < n - 2 ? info->n2 - 1 : n - 2;
    cf_curvature_counts(sm->kap_before, from, to, &info->extrema_before,
                        &info->sign_changes_before);
    cf_curvature_counts(sm->kap_after, from, to, &info->extrema_after,
                        &info->sign_changes_after);
    if (info->n_stations > 0) {
        rc = cf__spline_interpolate(&sm->sp, v, sm->scratch1, err);
        if (rc != CF_OK)
            return rc;
        for (int k = 0; k < info->n_stations; k++)
            info->thickness_after[k] =
                thickness_at(sm, st, sm->scratch1, me->x[0] + info->station[k]);
    }
    sm->nj = 0; /* no CFACS multipliers to hand out */
    info->elapsed_ms = cf__bl_now_ms() - st->t0_ms;
    return CF_OK;
}
