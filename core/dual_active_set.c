/*
 * dual_active_set.c - the dual active-set stage of the QP solver, for
 * problems whose solution has few active inequality rows.
 *
 * The least-distance problems of the n0 search keep v = y over much of
 * the surface: there every jump bound holds with a zero multiplier, and
 * the primal-dual method of active_set.c flips such rows in and out for
 * tens of iterations (one banded factorization each) before it settles
 * on the few rows that really bind. This stage is the method of Goldfarb
 * and Idnani (Math. Programming 27, 1983): start at the minimiser under
 * the equality rows alone, add the most violated inequality row, move
 * along the direction that keeps the working rows and reduces that
 * violation, and drop a working row whose multiplier would turn negative
 * (a partial step) or whose normal the new row depends on (a pure dual
 * step). The multipliers stay dual feasible and the dual objective rises,
 * so the iteration ends with an exact solution after about as many steps
 * as rows bind, and a linearly dependent row is never added.
 *
 * Structure: the operator P = "minimiser of 1/2 u'Hu - w'u under the
 * equality rows" is applied by iterative refinement with ONE banded
 * Cholesky of K0 = H + sum_E mu_i C_i'C_i (the equality subproblem of
 * active_set.c with the working set E), factored once per solve. The
 * working inequality rows enter only through the small dense matrix
 * S = N'PN (N: their oriented normals), updated by a row and a column per
 * added row and refactored densely (k^3/6 flops, k <= CF__QP_DUAL_MAX).
 * So one solve costs one banded factorization and two applications of P
 * (a few banded back-solves) per step. When the working set would
 * outgrow the cap, or a step fails numerically, *solved is false, the
 * caller's warm start (b, y, working set) is left as it was, and the
 * other stages take over.
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB
#define KMAX CF__QP_DUAL_MAX
#define PTOL 3.0         /* violations below this (x eps_primal) are 0,
                          * as in the exact phase of active_set.c */
#define DEPENDENT 1e-10  /* z'n_p below this (x n_p'P n_p): dependent */
#define MAX_STEPS KMAX   /* rows brought to their bound per solve: past
                          * this many, the problem has too many active rows
                          * for this stage (the primal-dual one takes over) */

static inline double
dmax(double a, double b)
{
    return a > b ? a : b;
}

static int
width_of(const struct cf__qp *qp, int i)
{
    int w = qp->n - qp->row_start[i];
    return w < W ? w : W;
}

static void
row_axpy(const struct cf__qp *qp, int i, double alpha, double *x)
{
    const double *row = qp->row + W * i;
    double *xi = x + qp->row_start[i];
    for (int a = 0; a < width_of(qp, i); a++)
        xi[a] += alpha * row[a];
}

/* u = P w with w = -c, i.e. u = -H^-1 c: one banded back-solve with the
 * factor of H in qp->k. */
static enum cf_status
apply_p(struct cf__qp *qp, const double *c, double *u, struct cf_error *err)
{
    for (int j = 0; j < qp->n; j++)
        u[j] = -c[j];
    return cf__linalg_band_cholesky_solve(qp->n, CF__QP_KD, qp->k, LD, u, err);
}

/* Violation of inequality row i at x (0 when within its bounds); *side
 * is +1 when the lower bound is violated, -1 for the upper one. */
static double
violation(const struct cf__qp *qp, int i, const double *x, signed char *side)
{
    double v = cf__qp_row_value(qp, i, x);
    if (v < qp->lo[i]) {
        *side = 1;
        return qp->lo[i] - v;
    }
    *side = -1;
    return v > qp->hi[i] ? v - qp->hi[i] : 0.0;
}

/* The most violated inequality row outside the working set (-1: none
 * above tol). */
static int
most_violated(const struct cf__qp *qp, const double *x, double tol,
              signed char *side)
{
    int best = -1;
    double worst = tol;
    for (int i = 0; i < qp->m; i++) {
        if (qp->dual_mark[i])
            continue;
        signed char sd;
        double v = violation(qp, i, x, &sd);
        if (v > worst) {
            worst = v;
            best = i;
            *side = sd;
        }
    }
    return best;
}

/* Dense Cholesky of the k x k matrix S (stride KMAX) into L; false when
 * S is not numerically positive definite. */
static bool
dense_factor(const double *S, double *L, int k)
{
    for (int j = 0; j < k; j++) {
        double d = S[j * KMAX + j];
        for (int p = 0; p < j; p++)
            d -= L[j * KMAX + p] * L[j * KMAX + p];
        if (!(d > 1e-14 * S[j * KMAX + j]))
            return false;
        d = sqrt(d);
        L[j * KMAX + j] = d;
        for (int i = j + 1; i < k; i++) {
            double v = S[i * KMAX + j];
            for (int p = 0; p < j; p++)
                v -= L[i * KMAX + p] * L[j * KMAX + p];
            L[i * KMAX + j] = v / d;
        }
    }
    return true;
}

/* r = S^-1 d with the factor L. */
static void
dense_solve(const double *L, int k, const double *d, double *r)
{
    for (int i = 0; i < k; i++) {
        double v = d[i];
        for (int p = 0; p < i; p++)
            v -= L[i * KMAX + p] * r[p];
        r[i] = v / L[i * KMAX + i];
    }
    for (int i = k - 1; i >= 0; i--) {
        double v = r[i];
        for (int p = i + 1; p < k; p++)
            v -= L[p * KMAX + i] * r[p];
        r[i] = v / L[i * KMAX + i];
    }
}

/* The state of one dual active-set solve. Working rows are oriented:
 * n_j = side_j C_j', the row holding as n_j'b = beta_j (beta_j = lo for
 * side +1, -hi for side -1); equality rows have side +1 and a multiplier
 * of either sign, inequality rows a multiplier >= 0. */
struct dual {
    int k;              /* working rows */
    int *row;           /* their indices */
    signed char *side;  /* +1: C_i b >= lo_i (or = for equalities),
                         * -1: C_i b <= hi_i */
    double *lam;        /* their multipliers */
    double *S, *L;      /* N'PN and its factor */
    double *r, *d;      /* dual direction, N'P n_p */
    double *x, *u, *z, *w; /* iterate, P n_p, primal direction, scratch */
};

static bool
is_equality(const struct cf__qp *qp, int i)
{
    return qp->lo[i] == qp->hi[i];
}

/* Residual n_j'x - beta_j of oriented row (i, side) at x. */
static double
oriented_residual(const struct cf__qp *qp, int i, signed char side,
                  const double *x)
{
    double v = cf__qp_row_value(qp, i, x);
    return side > 0 ? v - qp->lo[i] : qp->hi[i] - v;
}

/* Removes working row j (its multiplier has reached zero). */
static bool
drop_row(struct cf__qp *qp, struct dual *ds, int j)
{
    qp->dual_mark[ds->row[j]] = 0;
    for (int a = j; a + 1 < ds->k; a++) {
        ds->row[a] = ds->row[a + 1];
        ds->side[a] = ds->side[a + 1];
        ds->lam[a] = ds->lam[a + 1];
    }
    for (int a = 0; a < ds->k; a++)
        for (int b = j; b + 1 < ds->k; b++)
            ds->S[a * KMAX + b] = ds->S[a * KMAX + b + 1];
    for (int a = j; a + 1 < ds->k; a++)
        memcpy(ds->S + a * KMAX, ds->S + (a + 1) * KMAX,
               sizeof(double) * (size_t)ds->k);
    ds->k--;
    return dense_factor(ds->S, ds->L, ds->k);
}

/* Adds row p (side sp, multiplier lp) with d = N'P n_p, npu = n_p'P n_p. */
static bool
add_row(struct cf__qp *qp, struct dual *ds, int p, signed char sp, double lp,
        double npu)
{
    int k = ds->k;
    if (k >= KMAX)
        return false;
    for (int a = 0; a < k; a++)
        ds->S[a * KMAX + k] = ds->S[k * KMAX + a] = ds->d[a];
    ds->S[k * KMAX + k] = npu;
    ds->row[k] = p;
    ds->side[k] = sp;
    ds->lam[k] = lp;
    qp->dual_mark[p] = 1;
    ds->k = k + 1;
    return dense_factor(ds->S, ds->L, ds->k);
}

/* c = -(n_p - sum_j r_j n_j) (apply_p(c) is then P of the bracket). */
static void
direction_rhs(const struct cf__qp *qp, const struct dual *ds, int p,
              signed char sp, bool with_working, double *c)
{
    memset(c, 0, sizeof(double) * (size_t)qp->n);
    row_axpy(qp, p, -(double)sp, c);
    if (with_working)
        for (int j = 0; j < ds->k; j++)
            row_axpy(qp, ds->row[j], ds->r[j] * ds->side[j], c);
}

/* The primal direction z = P(n_p - N r) for candidate p, with u = P n_p,
 * d = N'u, r = S^-1 d; *npu = n_p'u and *zn = n_p'z. */
static enum cf_status
directions(struct cf__qp *qp, struct dual *ds, int p, signed char sp,
           const double **z, double *npu, double *zn, struct cf_error *err)
{
    direction_rhs(qp, ds, p, sp, false, ds->w);
    enum cf_status st = apply_p(qp, ds->w, ds->u, err);
    if (st != CF_OK)
        return st;
    for (int j = 0; j < ds->k; j++)
        ds->d[j] = ds->side[j] * cf__qp_row_value(qp, ds->row[j], ds->u);
    *npu = sp * cf__qp_row_value(qp, p, ds->u);
    *z = ds->u;
    if (ds->k > 0) {
        dense_solve(ds->L, ds->k, ds->d, ds->r);
        direction_rhs(qp, ds, p, sp, true, ds->w);
        st = apply_p(qp, ds->w, ds->z, err);
        if (st != CF_OK)
            return st;
        *z = ds->z;
    }
    *zn = sp * cf__qp_row_value(qp, p, *z);
    return CF_OK;
}

/* Moves x by tx z and the multipliers by t (-r, 1) (p's own in *lp); a
 * pure dual step has tx = 0. */
static void
take_step(const struct cf__qp *qp, struct dual *ds, const double *z,
          double tx, double t, double *lp)
{
    if (tx != 0.0)
        for (int j = 0; j < qp->n; j++)
            ds->x[j] += tx * z[j];
    for (int j = 0; j < ds->k; j++) {
        ds->lam[j] -= t * ds->r[j];
        if (!is_equality(qp, ds->row[j]) && ds->lam[j] < 0.0)
            ds->lam[j] = 0.0;
    }
    *lp += t;
}

/* One row p brought to its bound: partial steps and drops until it is
 * added. Returns 1 when added (or a consistent dependent equality), 0 on
 * numerical failure or a full working set, -1 when p cannot be met. */
static int
satisfy_row(struct cf__qp *qp, struct dual *ds, int p, signed char sp,
            double tol, struct cf__qp_info *info, enum cf_status *st,
            struct cf_error *err)
{
    bool eq = is_equality(qp, p);
    double lp = 0.0;
    for (int guard = 0; guard <= KMAX + 1; guard++) {
        const double *z;
        double npu, zn;
        *st = directions(qp, ds, p, sp, &z, &npu, &zn, err);
        if (*st != CF_OK)
            return 0;
        info->newton++;
        bool dependent = !(npu > 0.0) || !(zn > DEPENDENT * npu);
        double res = oriented_residual(qp, p, sp, ds->x); /* < 0: violated */
        if (eq) {
            /* equalities enter first, one full step of either sign */
            if (dependent)
                return fabs(res) <= tol ? 1 : -1;
            take_step(qp, ds, z, -res / zn, -res / zn, &lp);
            return add_row(qp, ds, p, sp, lp, npu) ? 1 : 0;
        }
        double t1 = HUGE_VAL, rmax = 0.0;
        int drop = -1;
        for (int j = 0; j < ds->k; j++)
            rmax = dmax(rmax, fabs(ds->r[j]));
        for (int j = 0; j < ds->k; j++)
            if (!is_equality(qp, ds->row[j]) && ds->r[j] > 1e-13 * rmax &&
                ds->lam[j] / ds->r[j] < t1) {
                t1 = ds->lam[j] / ds->r[j];
                drop = j;
            }
        double t2 = dependent ? HUGE_VAL : dmax(-res, 0.0) / zn;
        if (!isfinite(t1) && !isfinite(t2))
            return -1;
        if (t2 <= t1) {
            take_step(qp, ds, z, t2, t2, &lp);
            return add_row(qp, ds, p, sp, lp, npu) ? 1 : 0;
        }
        /* a partial step, or a pure dual step (the multipliers alone)
         * when p depends on the working rows */
        take_step(qp, ds, z, isfinite(t2) ? t1 : 0.0, t1, &lp);
        ds->lam[drop] = 0.0;
        if (!drop_row(qp, ds, drop))
            return 0;
    }
    return 0;
}

/* The solution of the finished iteration into the solver's state. */
static void
commit(struct cf__qp *qp, const struct dual *ds)
{
    for (int i = 0; i < qp->m; i++) {
        qp->act[i] = is_equality(qp, i) ? 2 : 0;
        qp->y[i] = 0.0;
    }
    for (int j = 0; j < ds->k; j++) {
        int i = ds->row[j];
        if (!is_equality(qp, i))
            qp->act[i] = ds->side[j] > 0 ? -1 : 1;
        qp->y[i] = -ds->side[j] * ds->lam[j]; /* Hb + q + C'y = 0 */
    }
    memcpy(qp->b, ds->x, sizeof(double) * (size_t)qp->n);
    qp->act_valid = 1;
    if (qp->m > qp->act_m)
        qp->act_m = qp->m;
}

/* x = P(N lam - q) from the multipliers alone, then refinement of the
 * multipliers (lam += S^-1 (beta - N'x)) until the working rows hold to
 * eps_primal. False when they do not. */
static enum cf_status
recompute(struct cf__qp *qp, const struct cf__qp_settings *s, struct dual *ds,
          bool *ok, struct cf_error *err)
{
    *ok = false;
    for (int it = 0; it < 4; it++) {
        memcpy(ds->w, qp->q, sizeof(double) * (size_t)qp->n);
        for (int j = 0; j < ds->k; j++)
            row_axpy(qp, ds->row[j], -ds->side[j] * ds->lam[j], ds->w);
        enum cf_status st = apply_p(qp, ds->w, ds->x, err);
        if (st != CF_OK)
            return st;
        double res = 0.0;
        for (int j = 0; j < ds->k; j++) {
            ds->d[j] = -oriented_residual(qp, ds->row[j], ds->side[j], ds->x);
            res = dmax(res, fabs(ds->d[j]));
        }
        if (res <= s->eps_primal) {
            *ok = true;
            return CF_OK;
        }
        dense_solve(ds->L, ds->k, ds->d, ds->r);
        for (int j = 0; j < ds->k; j++)
            ds->lam[j] += ds->r[j];
    }
    return CF_OK;
}

/* Whether the inequality multipliers kept their sign through the
 * refinement (within rounding of the largest). */
static bool
signs_hold(const struct cf__qp *qp, struct dual *ds)
{
    double lmax = 0.0;
    for (int j = 0; j < ds->k; j++)
        if (!is_equality(qp, ds->row[j]))
            lmax = dmax(lmax, fabs(ds->lam[j]));
    for (int j = 0; j < ds->k; j++) {
        if (is_equality(qp, ds->row[j]))
            continue;
        if (ds->lam[j] < -1e-11 * lmax)
            return false;
        ds->lam[j] = dmax(ds->lam[j], 0.0);
    }
    return true;
}

/* Factors H into qp->k and marks the rows that are never candidates
 * (equalities, handled first, and rows without finite bounds). Returns
 * the number of equality rows, -1 when H is not positive definite. */
static int
prepare(struct cf__qp *qp, struct cf__qp_info *info)
{
    int ne = 0;
    for (int i = 0; i < qp->m; i++) {
        bool eq = is_equality(qp, i);
        ne += eq;
        qp->dual_mark[i] = eq || (!isfinite(qp->lo[i]) && !isfinite(qp->hi[i]));
    }
    memcpy(qp->k, qp->h, sizeof(double) * LD * (size_t)qp->n);
    qp->k_valid = 0;
    info->factorizations++;
    if (cf__linalg_band_cholesky(qp->n, CF__QP_KD, qp->k, LD, NULL) != CF_OK)
        return -1;
    return ne;
}

/* Adds every equality row (full steps of either sign); 1 when done. */
static int
add_equalities(struct cf__qp *qp, struct dual *ds, double tol,
               struct cf__qp_info *info, enum cf_status *st,
               struct cf_error *err)
{
    for (int i = 0; i < qp->m; i++) {
        if (!is_equality(qp, i))
            continue;
        int added = satisfy_row(qp, ds, i, 1, tol, info, st, err);
        if (*st != CF_OK || added <= 0)
            return 0;
        qp->dual_mark[i] = 1; /* also when dependent and skipped */
    }
    return 1;
}

enum cf_status
cf__qp_solve_dual(struct cf__qp *qp, const struct cf__qp_settings *s,
                  struct cf__qp_info *info, bool *solved, struct cf_error *err)
{
    *solved = false;
    int ne = prepare(qp, info);
    if (ne < 0 || ne > KMAX / 2)
        return CF_OK; /* many equality rows: the other stages */
    struct dual ds = {.k = 0,
                      .row = qp->dual_row,
                      .side = qp->dual_side,
                      .lam = qp->dual_vec,
                      .S = qp->dual_s,
                      .L = qp->dual_l,
                      .r = qp->dual_vec + KMAX,
                      .d = qp->dual_vec + 2 * KMAX,
                      .x = qp->dual_x,
                      .u = qp->dual_u,
                      .z = qp->dual_z,
                      .w = qp->dual_w};
    enum cf_status st = apply_p(qp, qp->q, ds.x, err);
    double tol = PTOL * s->eps_primal;
    if (st != CF_OK || !add_equalities(qp, &ds, tol, info, &st, err))
        return st;
    for (int it = 0; it < MAX_STEPS; it++) {
        info->outer = it + 1;
        signed char sp = 0;
        int p = most_violated(qp, ds.x, tol, &sp);
        if (p < 0) {
            /* the iterate accumulated its steps: recompute it from the
             * multipliers and check that point */
            bool ok;
            st = recompute(qp, s, &ds, &ok, err);
            if (st != CF_OK || !ok || !signs_hold(qp, &ds))
                return st;
            p = most_violated(qp, ds.x, tol, &sp);
            if (p < 0) {
                commit(qp, &ds);
                cf__qp_final_residuals(qp, info);
                info->outcome = CF__QP_SOLVED;
                *solved = true;
                return CF_OK;
            }
        }
        int added = satisfy_row(qp, &ds, p, sp, tol, info, &st, err);
        if (st != CF_OK || added <= 0)
            return st; /* infeasible or stuck: the other stages decide */
    }
    return CF_OK;
}
