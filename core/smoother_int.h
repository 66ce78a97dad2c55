/*
 * smoother_int.h - the workspace behind cf_smoother and the fitting
 * machinery shared by the surface and LE steps (internal to core).
 *
 * A "fit" is one CFACS data set: sites t, values y, fit weights W
 * (1/tau^2), fixed points, extra equality rows, and the first reduced jump
 * row n0. In B-spline coefficients a = a_y + b the QP of method.md 2.4,
 * divided by 2(1 - theta), is
 *   min 1/2 b'(rho B'WB + G'G) b + (G'c)'b,  G = D J, c = A y,
 * subject to (B b)_i = 0 at fixed points, e(t_s)'b = 0 at exact stations,
 * G_r b = -c_r for reduced rows and -|c_r| - c_r <= G_r b <= |c_r| - c_r
 * for the others. The least-distance problem of the n0 search uses
 * H = B'B and q = 0 with the same rows. Everything lives in one block
 * allocated by cf_smoother_create.
 */
#ifndef CF_SMOOTHER_INT_H
#define CF_SMOOTHER_INT_H

#include "bspline_int.h"
#include "qp_int.h"
#include "smoother.h"

#include <stdbool.h>

/* Constraint rows of a data set of n points, at most: jump rows, fixed
 * points or frozen coefficients, the ordering rows of the LE step (or of
 * a surface step: caller-x and farthest-point rows in a rotated frame,
 * rows that keep it off the other surface), stations. */
#define CF__FIT_ROWS(n) (5 * (n) + CF_MAX_STATIONS + 1)

/* The LE step keeps every gap of x along each surface at least this part
 * of the original gap (ordering rows; beyond the paper, core/README.md). */
#define CF__LE_MIN_GAP 0.1

struct cf_smoother {
    int n_max;                 /* capacity per data set */
    struct cf_allocator alloc; /* hooks the block came from */
    void *block;               /* the single allocation */
    struct cf__spline sp;      /* spline of the data set being fitted */
    struct cf__spline aux;     /* spline of the other surface (thickness) */
    struct cf__spline red;     /* reduced basis when n0 > 0 (knot reduction) */
    const struct cf__spline *basis; /* sp or red: the QP's variables */
    int basis_n0;                   /* n0 the bands were built for; -1 none */
    int rows_n0;                    /* n0 the jump rows were loaded for; 0 none
                                * (or the full basis) */
    int nj;                         /* jump rows kept (not reduced) */
    int frozen_lo, frozen_hi;       /* coefficients frozen at each end */
    double *v_lo, *v_hi;            /* least-distance solutions of the n0
                                * search: largest bad n0, smallest good */
    bool lo_ok, hi_ok;              /* v_lo, v_hi hold solutions */
    double *v_best;                 /* the best iterate of the epsilon search
                                * that keeps every bound (checked) */
    bool best_ok;                   /* v_best holds one */
    bool record_best;               /* the search's solves are candidates
                                * (not while the jump bounds are dropped) */
    double best_e, best_s;          /* its E and ln rho */
    double *v_above;                /* the checked iterate with the smallest
                                * E >= epsilon ... */
    bool above_ok;                  /* ... if any, */
    double above_e, above_s;        /* its E and ln rho */
    double *y_save;                 /* 3 m_max: multipliers and bounds kept
                                * aside (y, lo, hi) */
    int m_save;                     /* m_max, the stride of y_save */
    signed char *act_save;          /* m_max: working set kept aside */
    struct cf__qp qp;               /* solver */
    struct cf__qp_settings qs;      /* its stopping rules for this fit */
    void *jm_scratch;               /* row-weight scratch */
    int n;                          /* points of the current fit */
    double *t, *y, *w;              /* sites, original values, fit weights */
    double *dw;                     /* n - 4 row weights of A */
    double *ay, *c;                 /* coefficients of y, c = A y */
    double *p1, *p1u, *p2;          /* bands: B'WB, B'B, G'G */
    double *q;                      /* G'c0: roughness linear term */
    double *qf, *qfu;               /* fit linear terms -B'We, -B'e */
    double *e;                      /* fit target y - B a0 of the variables */
    double *a_ref;                  /* a0 of a reduced basis (ref_on) */
    bool ref_on;                    /* n0 > 0 and the variables are a - a_ref
                                * (the epsilon search), else a itself */
    const double *ref_v;            /* the values a_ref was fitted to */
    unsigned char *fixed;           /* 1 where v_i = y_i */
    double *v, *aux_a;              /* result values; coefficients of aux */
    double *scratch1, *scratch2;    /* n-sized scratch */
    double *kap_before, *kap_after; /* curvature diagnostics */
    int n_exact;                    /* exact-station rows in use */
    int order_le;                   /* LE step: 0-based index of the LE point
                                * in the section, whose x must stay
                                * ordered (decreasing before it, increasing
                                * after); -1: no ordering rows */
    double order_slope;             /* ... and in the caller's frame, x -
                                * order_slope y (cf_le_settings) */
    double *xsurf;                  /* surface step: x - x_LE of the points */
    double surf_slope;              /* ... and its caller's frame slope
                                * (cf_surface_settings); 0: none */
    double *gap_other;              /* surface step: room to the other
                                * surface at each point, toward it (0:
                                * none, no row) */
    double gap_sign;                /* +1: the other lies above, -1: below */
    double surf_xc_min;             /* ... the smallest caller x, x - slope
                                * y, over both surfaces (kept smallest) */
    int surf_xc_point;              /* ... its point here (fixed); -1: on
                                * the other surface */
    double exact_t[CF_MAX_STATIONS + 1]; /* their sites */
    int n0;                        /* first reduced row, 1-based; 0 = none */
    int qp_solves, factorizations; /* counters of the current step */
    int max_qp;                    /* budget of the current step */
    double deadline_ms;            /* CLOCK_MONOTONIC ms the epsilon search
                                * stops at (CF_SEARCH_LIMIT); 0 = none */
    double kkt;                    /* last QP's dual residual */
    double search_tol;             /* |E/eps - 1| the epsilon search stops at */
    bool exact_qp;                 /* the epsilon search solves with the dual
                                * stage first (after E jumped) */
    bool jumped;                   /* the refinement met a jump of E */
    const double *feas_v;          /* a feasible point (values) ... */
    bool feas_pending;             /* ... to give the solver when its primal
                                * stage needs one (cf__fit_request_
                                * feasible_start) */
};

/* Whether values v keep the promises of the step (method.md 2.4): every
 * jump within its bound (12) and the knot-reduced jumps zero (13), to
 * 1e-9 of the largest bound plus the rounding of a jump evaluated in
 * double (2e3 eps of the largest |v|), exact-mode stations (11) to 1e3
 * eps of it, and the LE step's x order. Uses scratch1, scratch2. O(n). */
bool cf__fit_keeps_bounds(cf_smoother *sm, const double *v);

/* Makes sm->v keep the step's promises (cf__fit_keeps_bounds): when it
 * does not, the best checked iterate of the epsilon search replaces it,
 * or the input when there is none; info's E, theta and outcome follow
 * and CF_WARN_BEST_FEASIBLE is set. */
void cf__fit_keep_promises(cf_smoother *sm, struct cf_step_info *info);

/* Prepares a fit of values y at sites t with fit weights w (all n):
 * spline, row weights, c, the Hessian bands and q. */
enum cf_status cf__fit_prepare(cf_smoother *sm, const double *t,
                               const double *y, const double *w, int n,
                               struct cf_error *err) CF_WARN_UNUSED;

/* Loads the constraint rows for the current fixed mask, exact stations
 * and n0 into the solver (building the reduced basis and the bands when
 * n0 changed); keeps the warm start. */
enum cf_status cf__fit_load_rows(cf_smoother *sm,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Solves the QP at rho (> 0); on return sm->v holds the values (fixed
 * points copied) and *e the error E = 100 |v - y| / sqrt(n). *feasible is
 * false if the constraints cannot be met (knot reduction conflicts). */
enum cf_status cf__fit_solve_rho(cf_smoother *sm, double rho, double *e,
                                 bool *feasible,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Solves the least-distance problem (minimum E under the rows). */
enum cf_status cf__fit_least_distance(cf_smoother *sm, double *e,
                                      bool *feasible,
                                      struct cf_error *err) CF_WARN_UNUSED;

/* Largest |v_i| of n values (0 for none). */
double cf__fit_max_abs(const double *v, int n);

/* v from the solver's b (fixed points copied exactly) and
 * E = 100 |v - y| / sqrt(n) into *e; CF_ENUMERIC when not finite. */
enum cf_status cf__fit_values_and_error(cf_smoother *sm, double *e,
                                        struct cf_error *err) CF_WARN_UNUSED;

/* What cf__fit_drop_jump_bounds keeps aside besides the arrays in
 * sm->y_save (bounds, multipliers) and sm->act_save (working set). */
struct cf__fit_kept {
    int act_valid, act_m;
};

/* The relaxation of the loaded problem: the jump rows' bounds dropped,
 * the working set cleared; bounds, multipliers and working set kept
 * aside for cf__fit_restore_jump_bounds, which undoes it (the primal
 * iterate b stays the relaxation's). */
struct cf__fit_kept cf__fit_drop_jump_bounds(cf_smoother *sm);
void cf__fit_restore_jump_bounds(cf_smoother *sm, struct cf__fit_kept kept);

/* Gives the solver a feasible starting point for the solves that follow,
 * until the basis changes: 0 in the full basis (v = y is feasible there),
 * else the least-squares coefficients of v (a solution for a smaller n0,
 * feasible for this one; a factorization, made only if a solve reaches
 * the primal stage) or none (v NULL; v must stay valid while pending). */
void cf__fit_request_feasible_start(cf_smoother *sm, const double *v);

/* Searches rho so that E = epsilon (|E/eps - 1| <= 1e-6); fills theta,
 * rho, outcome and epsilon_achieved of info; sm->v holds the result. */
enum cf_status cf__fit_search_epsilon(cf_smoother *sm, double epsilon,
                                      struct cf_step_info *info,
                                      struct cf_error *err) CF_WARN_UNUSED;

/* Smallest n0 in [lo, n-4] whose least-distance E is <= target, recorded
 * in info's n0 history; 0 if none. Leaves sm->n0 set to the result
 * (knot_search.c). */
enum cf_status cf__fit_search_n0(cf_smoother *sm, int lo, double target,
                                 struct cf_step_info *info,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* |A v|^2 for the current fit's weights and values v (uses scratch). */
enum cf_status cf__fit_roughness(cf_smoother *sm, const double *v, double *s,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Number of jump rows (not reduced) at their bound for values v. */
int cf__fit_active_bounds(cf_smoother *sm, const double *v);

#endif /* CF_SMOOTHER_INT_H */
