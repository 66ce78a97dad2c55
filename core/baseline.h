/*
 * baseline.h - the two baseline smoothers of method.md 6, for trade
 * studies against CFACS: the classical cubic smoothing spline (paper
 * Eq. 1, r = 2; Reinsch 1967) and Campbell's CDISC local smoothing (Akima
 * 1970 interpolation in Jacobi sweeps; paper Fig. 11).
 *
 * Both run on a cf_smoother workspace (no allocation per call), borrow the
 * airfoil, write the new y of the treated surface into a caller array and
 * report the diagnostics of method.md 4 in a struct cf_step_info, so every
 * method can be put side by side. Points a step may not change are copied
 * bit-identically (CDISC's optional thickness rescaling moves points
 * outside its segment, as the paper describes: see cf_smoother_cdisc).
 * Settings come from *_default and are validated per call (CF_EINVAL
 * naming the field); "epsilon not reached" is an outcome, not an error. Same threading rule as smoother.h: one thread per workspace.
 */
#ifndef CF_BASELINE_H
#define CF_BASELINE_H

#include "smoother.h"

#include <stdbool.h>

/* Largest sweep count of a CDISC step. */
#define CF_CDISC_MAX_SWEEPS 100000

/* The classical smoothing spline: min rho sum (y_i - f(t_i))^2 +
 * int f''(t)^2 dt over natural cubic splines f on the knots t = x^abar,
 * theta = rho / (1 + rho) of Eq. 1, tau_i = 1, with f(t_i) = y_i held at
 * the endpoints, outside [x_start, x_end] and (if asked) at the stations.
 * rho is searched so that E = epsilon, as in a CFACS surface step. */
struct cf_smoothing_spline_settings {
    enum cf_surface surface;          /* which surface to smooth */
    double epsilon;                   /* target E, percent of chord (> 0) */
    double x_start, x_end;            /* segment; 0, 1 = full chord */
    int n_stations;                   /* thickness stations in use */
    double stations[CF_MAX_STATIONS]; /* their x, each in (0, 1) */
    bool thickness_max;   /* also the max-thickness station (needs the
                             * other surface) */
    bool hold_stations;   /* hold the point nearest each station, as
                             * CFACS's nearest mode (Eq. 11); false: the
                             * stations are only reported */
    double alpha_bar;     /* > 0 to override; 0 = from data (Eq. 5) */
    int max_solves;       /* budget of solves (one band Cholesky each) */
    double time_limit_ms; /* wall-time budget of the search; 0 = none */
};

/* Where CDISC's Akima interpolation runs. */
enum cf_cdisc_param {
    CF_CDISC_PARAM_X = 0, /* on (x_i, y_i), as in CDISC */
    CF_CDISC_PARAM_T = 1, /* on (t_i, y_i), t = (x - x_LE)^abar; abar =
                           * 1/2 is Campbell's t = sqrt(x) */
};

/* Campbell's local smoothing: per sweep, for every free point i, y_i* =
 * the Akima interpolant through the four nearest neighbours (i-2, i-1,
 * i+1, i+2; shifted inward at the ends) at x_i, and y_i <- lambda y_i +
 * (1 - lambda) y_i*, all from the previous sweep (Jacobi). Free points:
 * n1 < i < n2 (the segment as in CFACS). */
struct cf_cdisc_settings {
    enum cf_surface surface;          /* which surface to smooth */
    double x_start, x_end;            /* segment; 0, 1 = full chord */
    double lambda;                    /* weight of the old value, (0, 1];
                                       * 1 leaves everything unchanged */
    int sweeps;                       /* 1..CF_CDISC_MAX_SWEEPS */
    double epsilon;                   /* > 0: stop at the first sweep with
                                       * E >= epsilon; 0: run all sweeps */
    enum cf_cdisc_param param;        /* interpolate in x or in t */
    double alpha_bar;                 /* abar of t and of the diagnostics'
                                       * spline; > 0 override, 0 = data */
    int n_stations;                   /* thickness stations in use */
    double stations[CF_MAX_STATIONS]; /* their x, each in (0, 1) */
    bool thickness_max;               /* also the max-thickness station */
    bool rescale_thickness;           /* after the sweeps, scale y to give
                                       * back the thickness at the
                                       * stations (see cf_smoother_cdisc) */
    double time_limit_ms;             /* wall-time budget of the sweeps,
                                       * checked after each one (outcome
                                       * CF_SEARCH_LIMIT); 0 = none */
};

/* What only a CDISC step reports (the rest is in struct cf_step_info). */
struct cf_cdisc_info {
    int sweeps;              /* sweeps run (fewer on an early stop) */
    double epsilon_smoothed; /* E after the sweeps, before rescaling */
    int n_scaled;            /* distinct points of the rescaling, 0 = off */
    int scale_index[CF_MAX_STATIONS + 1]; /* those points, 1-based, rising */
    double scale[CF_MAX_STATIONS + 1];    /* factor s_k applied there */
};

/* Fills s with the defaults: full chord, no stations (not held), abar
 * from data, 200 solves, no time limit; surface and epsilon must still be
 * set. */
void
cf_smoothing_spline_settings_default(struct cf_smoothing_spline_settings *s);

/* Fills s with the defaults: full chord, lambda 0.5, 100 sweeps, no
 * target epsilon, interpolation in x, abar from data, no stations, no
 * rescaling; surface must still be set. */
void cf_cdisc_settings_default(struct cf_cdisc_settings *s);

/* Runs one smoothing-spline step on af (borrowed; the other surface may be
 * absent, n = 0, when no station is given).
 * @param[out] y_out the new y of the treated surface (its n points); the
 *   endpoints and every held point are copied bit-identically
 * @param[out] info diagnostics: theta, 1 - theta and rho of Eq. 1 (rho is
 *   the weight of the fit against int f''^2), epsilon target and achieved,
 *   outcome (CF_REACHED when |E/epsilon - 1| <= 1e-6, CF_EPSILON_TOO_LARGE
 *   when even rho -> 0, the natural spline through the held points alone,
 *   gives E < epsilon (that limit is returned, rho = theta = 0),
 *   CF_EPSILON_TOO_SMALL when rho -> infinity still exceeds it,
 *   CF_SEARCH_LIMIT on the budgets), max and RMS change, roughness S = |A v|^2
 *   with CFACS's jump map before and after, jump rows at or beyond CFACS's
 *   bound (12) (active_bounds), curvature extrema and sign changes in the
 *   segment, thickness at the stations, qp_solves = values of rho tried
 *   (each an exact solve of Eq. 1), factorizations (one per rho, plus one
 *   for the limit when interior points are held), elapsed time; n0 = 0.
 * Errors: CF_EINVAL (bad settings or geometry; the message names the field
 * or point), CF_ELIMIT (more points than the workspace), CF_ENUMERIC.
 * Cost: O(n) per solve (a pentadiagonal band Cholesky, Reinsch's system),
 * Newton steps on ln rho, typically 4-8 solves. */
enum cf_status
cf_smoother_smoothing_spline(cf_smoother *sm, const struct cf_airfoil *af,
                             const struct cf_smoothing_spline_settings *s,
                             double *y_out, struct cf_step_info *info,
                             struct cf_error *err) CF_WARN_UNUSED;

/* Runs one CDISC step on af (borrowed; the other surface is needed only
 * with stations).
 * Thickness rescaling (rescale_thickness): after the sweeps every point
 * but the endpoints, inside the segment or not, is scaled about the LE
 * line, y_i <- y_LE + s(x_i) (y_i - y_LE), s piecewise linear in x through
 * s_k = (y_k - y_LE)/(v_k - y_LE) at the point k nearest each station
 * (input over smoothed: that point gets its input y back, as CFACS's
 * nearest mode holds it), constant ahead of the first such point and
 * falling linearly to 1 at the TE point. This is our reading of the
 * paper's "variable scaling of the airfoil ... to match the thickness
 * constraints", which also moves the shape ahead of the segment (its
 * D2s10: "a blunter LE").
 * @param[out] y_out the new y (n points); without rescaling every point
 *   outside the segment is copied bit-identically
 * @param[out] info common diagnostics as for
 *   cf_smoother_smoothing_spline;
 *   alpha_bar is the interpolation's exponent (1 for CF_CDISC_PARAM_X),
 *   theta = rho = 0 (no smoothing parameter), outcome CF_REACHED (or
 *   CF_EPSILON_TOO_LARGE when a target was not reached in the sweeps);
 *   epsilon_achieved is E of y_out
 * @param[out] cinfo sweeps run, E before rescaling, the scale factors;
 *   may be NULL
 * Errors as cf_smoother_smoothing_spline; CF_EINVAL also when the
 * rescaling has no station or a station's smoothed point lies on the LE
 * line. Cost O(n) per sweep. */
enum cf_status cf_smoother_cdisc(cf_smoother *sm, const struct cf_airfoil *af,
                                 const struct cf_cdisc_settings *s,
                                 double *y_out, struct cf_step_info *info,
                                 struct cf_cdisc_info *cinfo,
                                 struct cf_error *err) CF_WARN_UNUSED;

#endif /* CF_BASELINE_H */
