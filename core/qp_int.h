/*
 * qp_int.h - the banded convex QP solver of the CFACS core (internal).
 *
 * Problem:   minimise 1/2 b^T H b + q^T b   subject to  lo <= C b <= hi
 * H is symmetric positive (semi)definite with half-bandwidth CF__QP_KD,
 * stored lower in LAPACK band layout; each row of C has at most
 * CF__QP_ROW_WIDTH consecutive nonzeros starting at row_start[i];
 * equalities have lo = hi; -HUGE_VAL / HUGE_VAL mark a missing side.
 *
 * Method (in stages, see qp.c): the dual active-set method of Goldfarb
 * and Idnani and a primal-dual active-set method whose equality
 * subproblems are solved by iterative refinement of the regularised KKT
 * system (one banded Cholesky of H + C_W'M C_W each), which tolerates the
 * linearly dependent and implicit equalities of method.md 2.5; when their
 * guesses cycle, a primal active-set method from a caller-supplied
 * feasible point, and last (hundreds of nearly dependent rows binding at
 * once) a primal-dual interior-point method (Mehrotra), polished by the
 * active-set method from the working set it identifies.
 * All storage is allocated by the owner once (cf__qp_size); solves never
 * allocate. Warm starts: b, the multipliers and the penalties are kept
 * between solves.
 */
#ifndef CF_QP_INT_H
#define CF_QP_INT_H

#include "status.h"

#include <stdbool.h>
#include <stddef.h>

#define CF__QP_KD 4          /* half-bandwidth of H and of C^T C */
#define CF__QP_LDAB 5        /* CF__QP_KD + 1 */
#define CF__QP_ROW_WIDTH 5   /* nonzeros per constraint row */
#define CF__QP_DUAL_MAX 256  /* working rows of the dual stage (at most) */
#define CF__QP_DUAL_UCOLS 16 /* of them with a stored column P n_j */

/* Stopping rules and limits of one solve. */
struct cf__qp_settings {
    double eps_primal; /* max allowed |C b - proj(C b)| (absolute) */
    double eps_dual;   /* max allowed |H b + q + C^T y| (absolute) */
    double mu_init;    /* initial penalty, relative to diag(H) / |C_i|^2 */
    double mu_max;     /* largest penalty, same scale */
    int max_outer;     /* multiplier updates */
    int max_newton;    /* Newton steps per inner problem */
};

/* Outcome of one solve (not an error: the status is CF_OK). */
enum cf__qp_outcome {
    CF__QP_SOLVED = 0,     /* both residuals within tolerance */
    CF__QP_MAX_ITER = 1,   /* limits reached first */
    CF__QP_INFEASIBLE = 2, /* primal residual stalled at maximal penalty */
};

/* Counters and residuals of one solve. */
struct cf__qp_info {
    enum cf__qp_outcome outcome; /* see enum */
    int outer;                   /* multiplier updates done */
    int newton;                  /* Newton steps (one banded solve each) */
    int factorizations;          /* Newton matrices factored (a step whose
                                  * active set, penalties and sigma equal
                                  * the previous one reuses its factor) */
    double primal_res;           /* final max constraint violation */
    double dual_res;             /* final max stationarity residual */
};

/* The problem data and solver state; arrays are bound to one block. */
struct cf__qp {
    int n_max, m_max; /* capacity */
    int n, m;         /* current sizes */
    double *h;        /* LDAB x n band of H (lower) */
    double *q;        /* n: linear term */
    int *row_start;   /* m: first column of row i */
    double *row;      /* WIDTH x m: entries of row i */
    double *lo, *hi;  /* m: bounds */
    double *b;        /* n: primal iterate (warm start in, solution out) */
    double *y;        /* m: multipliers (warm start in, solution out) */
    /* scratch */
    double *k;        /* LDAB x n Newton matrix */
    double *g, *d;    /* n: gradient, direction */
    double *cb;       /* m: C b (scratch) */
    double *bprox;    /* n: the interior-point iterate kept aside ... */
    double *viol;     /* m: ... and its multipliers, while the polish
                          * runs */
    signed char *act; /* m: active-set state: 0 free, +1 at hi, -1 at lo,
                          * 2 equality (primal-dual active-set method) */
    int act_valid;    /* act describes a previous solve (warm start) */
    int act_m;        /* rows whose act entry was ever set */
    double *pmu;      /* m: penalties of the equality subproblems */
    double *rhs;      /* n: right-hand side scratch */
    double *bfeas;    /* n: a feasible point supplied by the caller */
    int has_feas;     /* bfeas is set (enables the primal stage) */
    /* called by cf__qp_solve when the primal stage is reached and
     * has_feas is 0; may set bfeas and has_feas (a feasible point can
     * cost a factorization that the other stages mostly make needless).
     * NULL: none */
    void (*feas_source)(void *ctx);
    void *feas_ctx;
    double *x;             /* n: primal active-set iterate */
    int k_valid;           /* k holds a factor a stage may reuse (cleared
                          * whenever another stage overwrites k) */
    int polish;            /* the primal-dual stage runs as the polish of
                          * the interior-point one: fewer iterations */
    int use_dual;          /* the dual active-set stage: 0 after the primal-dual
                      * one (when its guesses cycle), 1 first */
    int may_be_infeasible; /* the dual stage may report infeasibility */
    /* the last matrix factored by cf__qp_factor and its factor */
    double *kraw, *kfac;   /* LDAB x n_max each */
    int kprev_n;           /* its size; 0: none */
    int kept_cols;         /* leading columns the last cf__qp_factor kept
                          * (their factor equals the one before) */
    double *pen_r, *pen_z; /* n_max each: right-hand side and forward
                            * solution L z = r of the last penalised solve
                            * (pen_n columns; 0: none, and after any
                            * other factorization): its leading part is
                            * reusable as far as factor and r are
                            * unchanged */
    int pen_n;
    int reuse_factor; /* keep them (a caller's hint: the next problem
                          * differs only in its last columns) */
    /* dual active-set stage (dual_active_set.c) */
    int dual_kmax;             /* capacity: min(CF__QP_DUAL_MAX, n_max) */
    double *dual_l;            /* kmax^2: factor of N'PN of the working rows */
    double *dual_vec;          /* 4 kmax: multipliers, directions, scratch */
    int *dual_row;             /* kmax: working rows */
    signed char *dual_side;    /* kmax: their active side */
    int *dual_eq;              /* m: the equality rows */
    int dual_ne;               /* their number */
    double *dual_ye, *dual_re; /* m: their multipliers and residuals */
    unsigned char *dual_mark;  /* m: row not a candidate (working, equality
                                * or unbounded) */
    double *dual_x, *dual_u, *dual_z, *dual_w; /* n: iterate and directions */
    int dual_ucap;                             /* columns of dual_upool */
    int dual_handoff;   /* the last dual solve ended inaccurate and
                              * left its working set as the warm start */
    double *dual_upool; /* ucap x n: P n_j of working rows */
    /* interior-point stage (interior_point.c): its per-row arrays */
    double *ipm;
    int *dual_uslot, *dual_ufree; /* ucap: their slots, free slots */
};

/* Bytes for a solver of n_max variables and m_max rows. */
size_t cf__qp_size(int n_max, int m_max);

/* Binds the arrays of qp to mem (cf__qp_size bytes). */
void cf__qp_bind(struct cf__qp *qp, void *mem, int n_max, int m_max);

/* Default stopping rules (tolerances must be scaled by the caller). */
void cf__qp_settings_default(struct cf__qp_settings *s);

/* Resets the warm start for up to n variables and m rows: b = 0,
 * multipliers 0, penalties and working set to be set by the next solve. */
void cf__qp_reset(struct cf__qp *qp, int n, int m);

/* Solves the problem currently held in qp from the current b and y.
 * Returns CF_ENUMERIC when a factorization fails even with
 * regularisation, CF_OK otherwise (outcome in info). O(n) per Newton
 * step. */
enum cf_status cf__qp_solve(struct cf__qp *qp, const struct cf__qp_settings *s,
                            struct cf__qp_info *info,
                            struct cf_error *err) CF_WARN_UNUSED;

/* Solves the loaded problem by the primal-dual active-set method alone
 * (the first stage of cf__qp_solve): *solved is false when it neither
 * converged nor was sure of its answer, and b, y are then a warm start. */
enum cf_status cf__qp_solve_active_set(struct cf__qp *qp,
                                       const struct cf__qp_settings *s,
                                       struct cf__qp_info *info, bool *solved,
                                       struct cf_error *err) CF_WARN_UNUSED;

/* Solves the loaded problem by a primal active-set method from the
 * feasible point qp->bfeas: steps to the minimiser of the working set,
 * cut by the ratio test, one row added (blocking) or released (most
 * wrong-signed multiplier) per iteration, so the working set stays
 * linearly independent and the objective never increases. *solved is
 * false when bfeas is not feasible or the iteration limit is reached. */
enum cf_status cf__qp_solve_primal(struct cf__qp *qp,
                                   const struct cf__qp_settings *s,
                                   struct cf__qp_info *info, bool *solved,
                                   struct cf_error *err) CF_WARN_UNUSED;

/* Solves the loaded problem by the dual active-set method of Goldfarb and
 * Idnani (dual_active_set.c): one banded factorization, then steps that
 * each add or drop one inequality row, with the working rows in a dense
 * Schur complement of at most dual_kmax rows. For problems with few
 * active rows at the solution (least-distance problems). On success b, y
 * and the working set hold the exact solution. Otherwise (*solved false)
 * they are untouched after the cap, an infeasible row or a numerical
 * failure; after an iteration that finished but failed the accuracy
 * tests they hold its working set as a warm start and qp->dual_handoff
 * is 1 (0 in every other case). */
enum cf_status cf__qp_solve_dual(struct cf__qp *qp,
                                 const struct cf__qp_settings *s,
                                 struct cf__qp_info *info, bool *solved,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Solves the loaded problem by a primal-dual interior-point method
 * (interior_point.c, Mehrotra's predictor-corrector): one banded
 * factorization per iteration, a few dozen iterations whatever the
 * number of binding rows. Starts from the current b (need not be
 * feasible). *solved is true when the residuals and the complementarity
 * met the tolerances; in any case b is the last iterate (its bounds hold
 * up to info->primal_res) and y, act the working set its multipliers
 * identify (a warm start for the active-set stages). */
enum cf_status cf__qp_solve_interior(struct cf__qp *qp,
                                     const struct cf__qp_settings *s,
                                     struct cf__qp_info *info, bool *solved,
                                     struct cf_error *err) CF_WARN_UNUSED;

/* Bytes of the interior-point stage's per-row arrays for m_max rows. */
size_t cf__qp_ipm_size(int m_max);

/* Factors the band matrix held in qp->k (qp->n columns, unfactored on
 * entry) in place, like cf__linalg_band_cholesky, with the same result
 * bit for bit: leading columns equal to those of the matrix this function
 * factored last keep their factor, and only the rest is factored (after
 * the Schur update its first columns take from the kept ones). The n0
 * search's problems differ only near the TE, so there most of the work
 * is skipped. */
enum cf_status cf__qp_factor(struct cf__qp *qp,
                             struct cf_error *err) CF_WARN_UNUSED;

/* Solves a problem whose rows are equalities or unbounded (the
 * relaxations of the n0 search) by one equality subproblem of the
 * primal-dual stage, without its working-set passes over every row.
 * *solved false when the subproblem does not converge. */
enum cf_status cf__qp_solve_equality(struct cf__qp *qp,
                                     const struct cf__qp_settings *s,
                                     struct cf__qp_info *info, bool *solved,
                                     struct cf_error *err) CF_WARN_UNUSED;

/* k = H + sum over the equality rows of mu_i C_i'C_i (the penalties of
 * the equality subproblems, also set in pmu) and qt = q - sum mu_i lo_i
 * C_i': the objective that equals the original one wherever the equality
 * rows hold; its matrix is the one the equality subproblem factors (so
 * cf__qp_factor can keep it across both). */
void cf__qp_penalize_equalities(struct cf__qp *qp, double *qt);

/* b = minimiser of 1/2 b'Hb + q'b + sum over the equality rows of
 * mu_i/2 (C_i b - lo_i)^2, the equality subproblem's penalties without
 * its refinement: one factorization, one solve. Its objective is a lower
 * bound on the equality-constrained minimum. The working set and the
 * multipliers are left as they were. CF_ENUMERIC when the factorization
 * fails. */
enum cf_status cf__qp_solve_penalized(struct cf__qp *qp,
                                      struct cf_error *err) CF_WARN_UNUSED;

/* Penalties pmu of the equality subproblems (active_set.c): 1e10 over
 * C_i diag(H)^-1 C_i'. */
void cf__qp_set_penalties(struct cf__qp *qp, double hscale);

/* Primal and dual residuals of (b, y) into info. */
void cf__qp_final_residuals(struct cf__qp *qp, struct cf__qp_info *info);

/* out = H x for the band H of the solver. */
void cf__qp_band_times(const double *h, int n, const double *x, double *out);

/* Adds w C_i' C_i to the band matrix k. */
void cf__qp_add_row_outer(const struct cf__qp *qp, double *k, int i, double w);

/* max and min without libm's NaN handling (fmax is a library call at
 * -O2); shared by the stages. */
static inline double
cf__qp_max(double a, double b)
{
    return a > b ? a : b;
}

static inline double
cf__qp_min(double a, double b)
{
    return a < b ? a : b;
}

/* C_i b for one row. */
/* Entries of row i inside the variables (5, fewer at the last columns). */
static inline int
cf__qp_row_width(const struct cf__qp *qp, int i)
{
    int w = qp->n - qp->row_start[i];
    return w < CF__QP_ROW_WIDTH ? w : CF__QP_ROW_WIDTH;
}

/* x += alpha C_i'. */
static inline void
cf__qp_row_axpy(const struct cf__qp *qp, int i, double alpha, double *x)
{
    const double *row = qp->row + CF__QP_ROW_WIDTH * i;
    double *xi = x + qp->row_start[i];
    for (int a = 0; a < cf__qp_row_width(qp, i); a++)
        xi[a] += alpha * row[a];
}

/* Largest diagonal entry of H (0 when none is positive; NaN entries are
 * passed over): the scale of penalties and tolerances. */
static inline double
cf__qp_diag_max(const struct cf__qp *qp)
{
    double m = 0.0;
    for (int j = 0; j < qp->n; j++)
        if (qp->h[CF__QP_LDAB * j] > m)
            m = qp->h[CF__QP_LDAB * j];
    return m;
}

static inline double
cf__qp_row_value(const struct cf__qp *qp, int i, const double *b)
{
    /* inline: the working-set scans call it for every row; the sum runs
     * from 0 in column order either way (same bits) */
    const double *row = qp->row + CF__QP_ROW_WIDTH * i;
    const double *bi = b + qp->row_start[i];
    int width = qp->n - qp->row_start[i];
    double s = 0.0;
    if (width >= CF__QP_ROW_WIDTH) {
        s += row[0] * bi[0];
        s += row[1] * bi[1];
        s += row[2] * bi[2];
        s += row[3] * bi[3];
        s += row[4] * bi[4];
        return s;
    }
    for (int j = 0; j < width; j++)
        s += row[j] * bi[j];
    return s;
}

/* r = C b for the current rows (m values). */
void cf__qp_rows_times(const struct cf__qp *qp, const double *b, double *r);

#endif /* CF_QP_INT_H */
