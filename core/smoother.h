/*
 * smoother.h - the public CFACS smoothing API: one surface step and one
 * leading-edge (LE) section step on an airfoil (method.md 2 and 3).
 *
 * A cf_smoother is an opaque workspace sized once for a maximum number of
 * points per surface; it allocates everything in cf_smoother_create and
 * never again. Steps borrow the airfoil for the call and write the new
 * coordinates of the treated surface(s) into caller arrays. Points that
 * the step may not change are copied bit-identically. Settings are plain
 * structs filled by *_default and validated per call (CF_EINVAL naming the
 * field). "Epsilon not reached" is an outcome in the info struct, not an
 * error. Thread safety: a workspace is used by one thread at a time; any
 * number of workspaces may run concurrently. No I/O, no globals.
 */
#ifndef CF_SMOOTHER_H
#define CF_SMOOTHER_H

#include "airfoil.h"
#include "status.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct cf_smoother cf_smoother;

/* Largest number of points per surface a workspace may be sized for. */
#define CF_MAX_POINTS 100000
/* Largest number of thickness stations per step (plus the optional max). */
#define CF_MAX_STATIONS 16
/* Entries kept of the n0 search history. */
#define CF_N0_HISTORY 64

enum cf_thickness_mode {
    CF_THICKNESS_NEAREST = 0, /* fix the data point nearest the station */
    CF_THICKNESS_EXACT = 1,   /* keep the spline value at the station */
};

enum cf_knot_reduction {
    CF_KNOTS_AUTO = 0,  /* smallest n0 meeting 0.05 epsilon (method.md 2.7) */
    CF_KNOTS_OFF = 1,   /* no knot reduction */
    CF_KNOTS_FIXED = 2, /* the n0 given in the settings */
};

enum cf_tau_mode {
    CF_TAU_PAPER = 0,   /* tau_i = sqrt((tau0 + |x(1-x)|)/tau0), Eq. 15 */
    CF_TAU_UNIFORM = 1, /* tau_i = 1 */
};

/* Outcome of a step's epsilon search. */
enum cf_outcome {
    CF_REACHED = 0,           /* |E/epsilon - 1| <= 1e-6 */
    CF_EPSILON_TOO_LARGE = 1, /* even theta -> 0 gives E < epsilon */
    CF_EPSILON_TOO_SMALL = 2, /* knot reduction alone exceeds epsilon */
    CF_NO_FREE_POINT = 3,     /* LE step: the section has no free point */
    CF_SEARCH_LIMIT = 4,      /* QP budget or time limit hit first */
    CF_ACCURACY_LIMIT = 5,    /* E could not be resolved to 1e-6: the QPs
                               * of this data (nearly every jump bound
                               * binding, bounds down to rounding) are
                               * solved only to about 1e-4 of E; the
                               * closest checked iterate is returned */
};

/* Warning bits reported in cf_step_info.warnings. */
#define CF_WARN_ABAR_DEFAULT 0x1u  /* abar undefined from data, 1/2 used */
#define CF_WARN_N0_NONE 0x2u       /* auto knot reduction found no n0 */
#define CF_WARN_LE_FEW_POINTS 0x4u /* LE: k1 >= k2 - 4 on a surface */
#define CF_WARN_STATION_FIXED 0x8u /* a station fell on a fixed point */
#define CF_WARN_BEST_FEASIBLE                                                  \
    0x10u /* the search's last solution broke a bound to more than rounding:
           * the best iterate that keeps them all is returned (the input
           * itself when none did) */
#define CF_WARN_INTERPOLATED                                                   \
    0x20u /* E could not be resolved to 1e-6 by theta: the checked solution
           * just above epsilon was moved toward the always-feasible point
           * (the input, or the knot reduction's least-distance solution)
           * until E = epsilon; feasible by convexity */

/* One surface step (paper Steps 1-3). */
struct cf_surface_settings {
    enum cf_surface surface;          /* which surface to smooth */
    double epsilon;                   /* target E, percent of chord (> 0) */
    double x_start, x_end;            /* chord segment; 0, 1 = full chord */
    int n_stations;                   /* thickness stations in use */
    double stations[CF_MAX_STATIONS]; /* their x, each in (0, 1) */
    bool thickness_max;               /* also hold the max-thickness station */
    enum cf_thickness_mode thickness_mode; /* nearest (paper) or exact */
    enum cf_knot_reduction knot_reduction; /* auto, off or fixed */
    int n0;               /* 1-based first reduced row (fixed mode) */
    double tau0;          /* tau scaling, > 0 (default 1e-6) */
    enum cf_tau_mode tau; /* paper or uniform weights */
    double alpha_bar;     /* > 0 to override; 0 = from data */
    int max_qp_solves;    /* budget of QP solves for the step */
    double time_limit_ms; /* wall-time budget of the epsilon
                                  * search, ms; 0 = none */
    double caller_slope;  /* as in cf_le_settings: the caller's frame is
                           * this one rotated (x_caller ~ x - slope y);
                           * near the LE, where that makes x depend on y,
                           * the order of x there is kept, so the result
                           * reads back with the same LE (0: none) */
};

/* One LE section step (paper Steps 4-6). */
struct cf_le_settings {
    double epsilon;       /* target E on x, percent of chord (> 0) */
    double beta;          /* flatness bound for k1 (default 1.0) */
    double delta;         /* minimum y increase for k2 (default 0.001) */
    bool fix_le_point;    /* keep the LE point itself */
    double caller_slope;  /* the frame the caller reads the result in is
                           * this one rotated, x_caller ~ x - caller_slope
                           * y (the tangent of the angle; 0: the same
                           * frame): x stays ordered there too, so the
                           * result reads back with the same LE */
    int max_qp_solves;    /* budget of QP solves for the step */
    double time_limit_ms; /* wall-time budget of the epsilon search, ms;
                           * 0 = none */
};

/* Everything a step reports (method.md 4). Indices are 1-based. */
struct cf_step_info {
    enum cf_outcome outcome; /* see enum */
    bool reached;            /* outcome == CF_REACHED */
    int n;                   /* points in the smoothed data set */
    int n1, n2;              /* segment ends (fixed outside) */
    double alpha_bar;        /* parameterization exponent (1 for LE) */
    double theta;            /* smoothing parameter */
    double one_minus_theta;  /* 1 - theta, accurate near theta = 1 */
    double rho;              /* theta / (1 - theta) */
    int n0;                  /* first reduced jump row, 0 = none */
    double epsilon_target;   /* requested epsilon */
    double epsilon_achieved; /* E of the result */
    double max_abs_change;   /* max |v - y| */
    double rms_change;       /* sqrt(mean (v - y)^2) over all n points */
    double roughness_before; /* S(y) = |A y|^2 */
    double roughness_after;  /* S(v) = |A v|^2 */
    int extrema_before, extrema_after; /* curvature extrema in segment */
    int sign_changes_before, sign_changes_after; /* curvature sign changes */
    int active_bounds; /* jump bounds (12) holding with equality */
    int n_stations;    /* thickness stations reported */
    double station[CF_MAX_STATIONS + 1];          /* their x */
    double thickness_before[CF_MAX_STATIONS + 1]; /* thickness there */
    double thickness_after[CF_MAX_STATIONS + 1];  /* after the step */
    int station_index[CF_MAX_STATIONS + 1];       /* fixed point (nearest) */
    int n0_tries;                                 /* entries in n0_history */
    int n0_history[CF_N0_HISTORY];  /* n0 values tried, in order */
    double n0_error[CF_N0_HISTORY]; /* their minimum E (HUGE_VAL: none) */
    bool n0_bound[CF_N0_HISTORY];   /* n0_error is only a lower bound
                                     * (already above 0.05 epsilon) */
    int k1_lower, k2_lower, k1_upper, k2_upper; /* LE section indices */
    int qp_solves;                              /* QPs solved */
    int factorizations;  /* banded Cholesky factorizations */
    double kkt_residual; /* stationarity residual of the last QP */
    double elapsed_ms;   /* wall time of the step */
    unsigned warnings;   /* CF_WARN_* bits */
};

/* Fills s with the defaults: full chord, no stations, nearest mode, auto
 * knot reduction, tau0 = 1e-6, paper tau, abar from data, 400 QPs;
 * surface and epsilon must still be set. */
void cf_surface_settings_default(struct cf_surface_settings *s);

/* Fills s with the defaults: beta = 1.0, delta = 0.001, LE point free,
 * caller frame = this frame, 400 QPs; epsilon must still be set. */
void cf_le_settings_default(struct cf_le_settings *s);

/* Creates a workspace for surfaces of up to n_max points (5..CF_MAX_POINTS).
 * Allocates; free with cf_smoother_destroy. NULL on failure (err says why:
 * CF_EINVAL, CF_ELIMIT or CF_ENOMEM). */
cf_smoother *cf_smoother_create(int n_max, struct cf_error *err);

/* Like cf_smoother_create, allocating through the given hooks (tests use
 * this to fail the k-th allocation). */
cf_smoother *cf_smoother_create_with(int n_max, const struct cf_allocator *a,
                                     struct cf_error *err);

/* Frees a workspace; NULL is a no-op. */
void cf_smoother_destroy(cf_smoother *sm);

/* Runs one surface step on af (borrowed; LE at index 0 of both
 * surfaces; the other surface may be absent, n = 0, when the step has no
 * thickness constraint). Writes the new y of the treated surface to y_out (as many
 * entries as that surface has points) and the diagnostics to info.
 * Errors: CF_EINVAL (bad settings or geometry, message names the field or
 * point), CF_ELIMIT (more points than the workspace), CF_ENUMERIC.
 * Cost O(n) per QP iteration. */
enum cf_status cf_smoother_surface(cf_smoother *sm, const struct cf_airfoil *af,
                                   const struct cf_surface_settings *s,
                                   double *y_out, struct cf_step_info *info,
                                   struct cf_error *err) CF_WARN_UNUSED;

/* Runs one LE section step: only x changes. Writes the new x of both
 * surfaces to xu_out (n_upper) and xl_out (n_lower). */
enum cf_status cf_smoother_le(cf_smoother *sm, const struct cf_airfoil *af,
                              const struct cf_le_settings *s, double *xu_out,
                              double *xl_out, struct cf_step_info *info,
                              struct cf_error *err) CF_WARN_UNUSED;

/* Analytic curvature of the representation x = x_0 + t^(1/abar),
 * y = f(t), f the not-a-knot spline through (t_i, y_i), at the points
 * 1 .. n-1 of a surface ordered LE to TE (paper sign convention: convex
 * positive). kappa[0] is left unchanged: at the LE the representation's
 * curvature is finite only for abar <= 1/2 (use cf_curvature_le there).
 * alpha_bar 0 takes abar from the data (Eq. 5); *abar_used reports it.
 * Uses the workspace (invalidates cf_smoother_jump_multipliers). O(n). */
enum cf_status cf_smoother_analytic_curvature(
    cf_smoother *sm, const double *x, const double *y, int n,
    enum cf_surface surface, double alpha_bar, double *kappa, double *abar_used,
    struct cf_error *err) CF_WARN_UNUSED;

/* Roughness S(y) = |A y|^2 of a surface (method.md 2.2) with the step's
 * parameterization (alpha_bar 0: from the data). Same workspace rule. */
enum cf_status cf_smoother_roughness(cf_smoother *sm, const double *x,
                                     const double *y, int n, double alpha_bar,
                                     double *roughness,
                                     struct cf_error *err) CF_WARN_UNUSED;

/* After a successful step: the multipliers of the jump rows of the last
 * QP (for the objective rho sum W (v-y)^2 + |A v|^2 halved; with knot
 * reduction only the first n0 - 1 rows, the reduced ones being removed
 * from the basis) and the n - 4 row weights of A. Borrowed; valid until
 * the next step. */
const double *cf_smoother_jump_multipliers(const cf_smoother *sm, int *count);
const double *cf_smoother_row_weights(const cf_smoother *sm, int *count);

#endif /* CF_SMOOTHER_H */
