/*
 * baseline_int.h - what the two baseline smoothers share (internal to
 * core): validation of the common settings, the set-up of a step on the
 * cf_smoother workspace (parameterization, CFACS's jump map for the
 * roughness diagnostic, segment, stations) and the diagnostics of
 * method.md 4 for a result. Reentrant; one workspace per thread.
 *
 * Workspace use: cf__bl_begin fills the fit arrays of cf__fit_prepare
 * (t, y, w, dw, ay, c, fixed, sp), the other surface's spline (aux,
 * aux_a). Until cf__bl_finish the methods may use q, v, qf, qfu, e,
 * v_lo, v_hi and the bands p1, p1u, p2 freely; cf__bl_finish overwrites
 * scratch1, scratch2 and the curvature arrays.
 */
#ifndef CF_BASELINE_INT_H
#define CF_BASELINE_INT_H

#include "baseline.h"
#include "side_int.h"

#include <stdbool.h>

/* One surface and its parameterization exponent. */

/* The settings both baselines have. */
struct cf__bl_common {
    enum cf_surface surface; /* treated surface */
    double x_start, x_end;   /* segment */
    int n_stations;          /* stations given */
    const double *stations;  /* their x (borrowed) */
    bool thickness_max;      /* add the max-thickness station */
    bool stations_act;       /* the method uses the stations (held or
                              * rescaled), not only reports them */
    double alpha_bar;        /* > 0 override, 0 from data */
};

/* A baseline step in progress. */
struct cf__bl_step {
    enum cf_surface surface; /* treated surface */
    struct cf__side me;      /* treated surface */
    struct cf__side o;       /* the other one (n = 0: absent) */
    bool other;              /* o's spline is in sm->aux / sm->aux_a */
    double t0_ms;            /* CLOCK_MONOTONIC ms at the start */
};

/* CLOCK_MONOTONIC in ms. */
double cf__bl_now_ms(void);

/* Validates the common settings (CF_EINVAL naming the field). */
enum cf_status cf__bl_check_common(const struct cf__bl_common *c,
                                   struct cf_error *err) CF_WARN_UNUSED;

/* Starts a step: checks the geometry, sets abar (info->alpha_bar and
 * CF_WARN_ABAR_DEFAULT), prepares CFACS's fit of the treated surface with
 * tau = 1 (its A gives the roughness), maps the segment to n1, n2 (as
 * method.md 2.4 (10); CF_EINVAL when no point is free), marks sm->fixed
 * outside it, and lists the stations with their thickness before and
 * their nearest points (info). */
enum cf_status cf__bl_begin(cf_smoother *sm, const struct cf_airfoil *af,
                            const struct cf__bl_common *c,
                            struct cf__bl_step *st, struct cf_step_info *info,
                            struct cf_error *err) CF_WARN_UNUSED;

/* Diagnostics of the result v (n values): changes, roughness before and
 * after, jump rows at or beyond CFACS's bound (12), curvature counts in
 * the segment, thickness after, n and elapsed time. Leaves the workspace
 * without a CFACS solution (cf_smoother_jump_multipliers gives none). */
enum cf_status cf__bl_finish(cf_smoother *sm, const struct cf__bl_step *st,
                             const double *v, struct cf_step_info *info,
                             struct cf_error *err) CF_WARN_UNUSED;

/* E = 100 |v - y| / sqrt(n) (method.md 2.6). */
double cf__bl_epsilon(const double *v, const double *y, int n);

#endif /* CF_BASELINE_INT_H */
