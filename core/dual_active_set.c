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
 * Structure: the operator P = H^-1 is one banded back-solve with ONE
 * Cholesky factor of H per solve (no penalties: the stationarity test is
 * on the original objective); the equality rows join the working set
 * first. The working rows enter only through the small dense matrix
 * S = N'PN (N: their oriented normals), whose Cholesky factor gains a row
 * per added row and takes a rank-one update per dropped one (O(k^2), k at
 * most dual_kmax); the first CF__QP_DUAL_UCOLS working rows also keep
 * their column P n_j. So one solve costs one banded factorization and one
 * or two back-solves per step. The result must pass the primal-dual
 * stage's stationarity test. When the working set would outgrow the cap
 * or a step fails numerically, *solved is false, the caller's warm start
 * (b, y, working set) is left as it was, and the other stages take over.
 * When the iteration finished but its answer fails the accuracy tests
 * (nearly dependent working rows: fixed points with the jump rows next
 * to them), its working set, multipliers and iterate become that warm
 * start instead (qp->dual_handoff): the primal-dual stage's regularised
 * solves cope with such rows and usually settle from there in one or two
 * updates, where from the caller's guess they tend to cycle.
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB
#define PTOL                                                                   \
    3.0                 /* violations below this (x eps_primal) are 0,
                          * as in the exact phase of active_set.c */
#define DEPENDENT 1e-10 /* z'n_p below this (x n_p'P n_p): dependent */
#define INFEASIBLE                                                             \
    1e6 /* a violation above this (x eps_primal, i.e.
                          * 1e-7 of the data) that no step can remove is
                          * reported as infeasibility */
#define EXTRA_STEPS                                                            \
    64 /* rows brought to their bound per solve beyond
                          * twice the capacity: past that many, the
                          * problem has too many active rows for this
                          * stage (the primal-dual one takes over) */

static inline double
dmax(double a, double b)
{
    return a > b ? a : b;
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
        double v = cf__qp_row_value(qp, i, x);
        double over = v < qp->lo[i]   ? qp->lo[i] - v
                      : v > qp->hi[i] ? v - qp->hi[i]
                                      : 0.0;
        if (over > worst) {
            worst = over;
            best = i;
            *side = v < qp->lo[i] ? 1 : -1;
        }
    }
    return best;
}

/* The dense factor L (lower, row i at L + i * ld) of S = N'PN is kept
 * up to date as rows come and go: O(k^2) per change. */

/* Appends row/column k to the factor: d = S(0..k-1, k), npu = S(k, k).
 * False when the new S is not numerically positive definite. */
static bool
chol_append(double *L, int ld, int k, const double *d, double npu)
{
    double *l = L + (size_t)k * ld, ss = 0.0;
    for (int i = 0; i < k; i++) {
        double v = d[i];
        for (int p = 0; p < i; p++)
            v -= L[(size_t)i * ld + p] * l[p];
        l[i] = v / L[(size_t)i * ld + i];
        ss += l[i] * l[i];
    }
    double dd = npu - ss;
    if (!(dd > DEPENDENT * npu))
        return false;
    l[k] = sqrt(dd);
    return true;
}

/* Removes row/column j of the k x k factor: the rows below move up and
 * the trailing block takes the rank-one update with the removed column
 * (x: k scratch). */
static void
chol_delete(double *L, int ld, int k, int j, double *x)
{
    int r = k - j - 1;
    for (int i = 0; i < r; i++)
        x[i] = L[(size_t)(j + 1 + i) * ld + j];
    for (int i = j; i < k - 1; i++) {
        double *dst = L + (size_t)i * ld;
        const double *src = L + (size_t)(i + 1) * ld;
        for (int p = 0; p < j; p++)
            dst[p] = src[p];
        for (int p = j; p <= i; p++)
            dst[p] = src[p + 1];
    }
    for (int p = 0; p < r; p++) {
        double *row = L + (size_t)(j + p) * ld;
        double lpp = row[j + p], rr = hypot(lpp, x[p]);
        double c = rr / lpp, sn = x[p] / lpp;
        row[j + p] = rr;
        for (int i = p + 1; i < r; i++) {
            double *li = L + (size_t)(j + i) * ld + (j + p);
            *li = (*li + sn * x[i]) / c;
            x[i] = c * x[i] - sn * *li;
        }
    }
}

/* r = S^-1 d with the factor L. */
static void
dense_solve(const double *L, int ld, int k, const double *d, double *r)
{
    for (int i = 0; i < k; i++) {
        double v = d[i];
        for (int p = 0; p < i; p++)
            v -= L[(size_t)i * ld + p] * r[p];
        r[i] = v / L[(size_t)i * ld + i];
    }
    for (int i = k - 1; i >= 0; i--) {
        double v = r[i];
        for (int p = i + 1; p < k; p++)
            v -= L[(size_t)p * ld + i] * r[p];
        r[i] = v / L[(size_t)i * ld + i];
    }
}

/* The state of one dual active-set solve. Working rows are oriented:
 * n_j = side_j C_j', the row holding as n_j'b = beta_j (beta_j = lo for
 * side +1, -hi for side -1); equality rows have side +1 and a multiplier
 * of either sign, inequality rows a multiplier >= 0. */
struct dual {
    int k;                 /* working rows */
    int *row;              /* their indices */
    signed char *side;     /* +1: C_i b >= lo_i (or = for equalities),
                         * -1: C_i b <= hi_i */
    double *lam;           /* their multipliers */
    double *L;             /* factor of N'PN, row stride ld */
    int ld;                /* capacity of the working set */
    double *r, *d, *t;     /* dual direction, N'P n_p, scratch */
    double *x, *u, *z, *w; /* iterate, P n_p, primal direction, scratch */
    /* P n_j of the first working rows, kept while they fit: then the
     * primal direction needs no second back-solve */
    int ucap;          /* columns the pool holds (0: none) */
    bool use_u;        /* every working row has its column */
    int *uslot;        /* pool column of working row j */
    int *ufree, nfree; /* free pool columns */
    double *upool;     /* ucap columns of n */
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
static void
drop_row(struct cf__qp *qp, struct dual *ds, int j)
{
    qp->dual_mark[ds->row[j]] = 0;
    for (int a = j; a + 1 < ds->k; a++) {
        ds->row[a] = ds->row[a + 1];
        ds->side[a] = ds->side[a + 1];
        ds->lam[a] = ds->lam[a + 1];
    }
    chol_delete(ds->L, ds->ld, ds->k, j, ds->t);
    if (ds->use_u) {
        ds->ufree[ds->nfree++] = ds->uslot[j];
        for (int a = j; a + 1 < ds->k; a++)
            ds->uslot[a] = ds->uslot[a + 1];
    }
    ds->k--;
}

/* Adds row p (side sp, multiplier lp) with d = N'P n_p, npu = n_p'P n_p;
 * false when the working set is full or S would not stay definite. */
static bool
add_row(struct cf__qp *qp, struct dual *ds, int p, signed char sp, double lp,
        double npu)
{
    int k = ds->k;
    if (k >= ds->ld || !chol_append(ds->L, ds->ld, k, ds->d, npu))
        return false;
    ds->row[k] = p;
    ds->side[k] = sp;
    ds->lam[k] = lp;
    qp->dual_mark[p] = 1;
    ds->k = k + 1;
    if (ds->use_u && ds->nfree > 0) { /* ds->u holds P n_p */
        int slot = ds->ufree[--ds->nfree];
        ds->uslot[k] = slot;
        memcpy(ds->upool + (size_t)slot * qp->n, ds->u,
               sizeof(double) * (size_t)qp->n);
    } else {
        ds->use_u = false;
    }
    return true;
}

/* c = -(n_p - sum_j r_j n_j) (apply_p(c) is then P of the bracket). */
static void
direction_rhs(const struct cf__qp *qp, const struct dual *ds, int p,
              signed char sp, double *c)
{
    memset(c, 0, sizeof(double) * (size_t)qp->n);
    cf__qp_row_axpy(qp, p, -(double)sp, c);
    for (int j = 0; j < ds->k; j++)
        cf__qp_row_axpy(qp, ds->row[j], ds->r[j] * ds->side[j], c);
}

/* The primal direction z = P(n_p - N r) for candidate p, with u = P n_p,
 * d = N'u, r = S^-1 d; *npu = n_p'u and *zn = n_p'z. */
static enum cf_status
directions(struct cf__qp *qp, struct dual *ds, int p, signed char sp,
           const double **z, double *npu, double *zn, struct cf_error *err)
{
    /* u = P (sp n_p): the row into a zero vector, one back-solve whose
     * forward part starts at the row's first column */
    memset(ds->u, 0, sizeof(double) * (size_t)qp->n);
    cf__qp_row_axpy(qp, p, (double)sp, ds->u);
    enum cf_status st = cf__linalg_band_cholesky_solve_from(
        qp->n, CF__QP_KD, qp->k, LD, ds->u, qp->row_start[p], err);
    if (st != CF_OK)
        return st;
    for (int j = 0; j < ds->k; j++)
        ds->d[j] = ds->side[j] * cf__qp_row_value(qp, ds->row[j], ds->u);
    *npu = sp * cf__qp_row_value(qp, p, ds->u);
    *z = ds->u;
    if (ds->k > 0) {
        dense_solve(ds->L, ds->ld, ds->k, ds->d, ds->r);
        if (ds->use_u) { /* z = P n_p - sum_j r_j P n_j, in one pass */
            int n = qp->n, k = ds->k;
            const double *uj[CF__QP_DUAL_UCOLS];
            for (int j = 0; j < k; j++)
                uj[j] = ds->upool + (size_t)ds->uslot[j] * n;
            for (int i = 0; i < n; i++) {
                double zi = ds->u[i];
                for (int j = 0; j < k; j++)
                    zi -= ds->r[j] * uj[j][i];
                ds->z[i] = zi;
            }
        } else {
            direction_rhs(qp, ds, p, sp, ds->w);
            st = apply_p(qp, ds->w, ds->z, err);
            if (st != CF_OK)
                return st;
        }
        *z = ds->z;
    }
    *zn = sp * cf__qp_row_value(qp, p, *z);
    return CF_OK;
}

/* Moves x by tx z and the multipliers by t (-r, 1) (p's own in *lp); a
 * pure dual step has tx = 0. */
static void
take_step(const struct cf__qp *qp, struct dual *ds, const double *z, double tx,
          double t, double *lp)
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
    for (int guard = 0; guard <= ds->ld + 1; guard++) {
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
        drop_row(qp, ds, drop);
    }
    return 0;
}

/* The solution of the finished iteration into the solver's state (the
 * multipliers from original_multipliers). */
static void
commit(struct cf__qp *qp, const struct dual *ds)
{
    for (int i = 0; i < qp->m; i++) {
        qp->act[i] = is_equality(qp, i) ? 2 : 0;
        qp->y[i] = qp->dual_ye[i]; /* Hb + q + C'y = 0 */
    }
    for (int j = 0; j < ds->k; j++) {
        int i = ds->row[j];
        if (!is_equality(qp, i))
            qp->act[i] = ds->side[j] > 0 ? -1 : 1;
    }
    memcpy(qp->b, ds->x, sizeof(double) * (size_t)qp->n);
    qp->act_valid = 1;
    if (qp->m > qp->act_m)
        qp->act_m = qp->m;
}

/* x = -H^-1 c, with up to two steps of iterative refinement on the
 * residual c + H x: the iterate must meet the stationarity test, and H
 * can be ill-conditioned (theta near 0). */
static enum cf_status
solve_refined(struct cf__qp *qp, const double *c, double *x, double *r,
              struct cf_error *err)
{
    int n = qp->n;
    enum cf_status st = apply_p(qp, c, x, err);
    for (int it = 0; it < 2 && st == CF_OK; it++) {
        cf__qp_band_times(qp->h, n, x, r);
        double rmax = 0.0, scale = 0.0;
        for (int j = 0; j < n; j++) {
            scale = dmax(scale, fabs(r[j]) + fabs(c[j]));
            r[j] += c[j];
            rmax = dmax(rmax, fabs(r[j]));
        }
        if (rmax <= 1e-14 * scale)
            break;      /* at rounding level already: no correction */
        double *dx = r; /* in place: r becomes the correction */
        st = apply_p(qp, r, dx, err);
        double dmx = 0.0, xmx = 0.0;
        for (int j = 0; j < n; j++) {
            x[j] += dx[j];
            dmx = dmax(dmx, fabs(dx[j]));
            xmx = dmax(xmx, fabs(x[j]));
        }
        if (dmx <= 1e-15 * xmx)
            break;
    }
    return st;
}

/* x = P(N lam - q) from the multipliers alone, then refinement of the
 * multipliers (lam += S^-1 (beta - N'x)) until the working rows hold to
 * 1e-3 tol (tol: eps_primal), or at least to tol when that stalls. False
 * when they do not. */
static enum cf_status
recompute(struct cf__qp *qp, double tol, struct dual *ds, bool *ok,
          struct cf_error *err)
{
    *ok = false;
    double prev = HUGE_VAL;
    for (int it = 0; it < 6; it++) {
        memcpy(ds->w, qp->q, sizeof(double) * (size_t)qp->n);
        for (int j = 0; j < ds->k; j++)
            cf__qp_row_axpy(qp, ds->row[j], -ds->side[j] * ds->lam[j], ds->w);
        enum cf_status st = solve_refined(qp, ds->w, ds->x, ds->u, err);
        if (st != CF_OK)
            return st;
        double res = 0.0; /* in units of tol */
        for (int j = 0; j < ds->k; j++) {
            ds->d[j] = -oriented_residual(qp, ds->row[j], ds->side[j], ds->x);
            res = dmax(res, fabs(ds->d[j]) / tol);
        }
        if (res <= 1e-3 || (res <= 1.0 && res > 0.5 * prev)) {
            *ok = true;
            return CF_OK;
        }
        prev = res;
        dense_solve(ds->L, ds->ld, ds->k, ds->d, ds->r);
        for (int j = 0; j < ds->k; j++)
            ds->lam[j] += ds->r[j];
    }
    return CF_OK;
}

/* The multipliers into qp->dual_ye (m): y = -side lam on the working
 * rows, 0 elsewhere. */
static void
original_multipliers(struct cf__qp *qp, const struct dual *ds)
{
    memset(qp->dual_ye, 0, sizeof(double) * (size_t)qp->m);
    for (int j = 0; j < ds->k; j++)
        qp->dual_ye[ds->row[j]] += -ds->side[j] * ds->lam[j];
}

/* Whether x and the multipliers (original_multipliers) meet the original
 * problem's stationarity H x + q + C'y = 0 to the primal-dual stage's own
 * test: 1e-11 of the largest term. */
static bool
stationary(const struct cf__qp *qp, const struct dual *ds)
{
    int n = qp->n;
    double *g = ds->u;
    cf__qp_band_times(qp->h, n, ds->x, g);
    double scale = 0.0;
    for (int j = 0; j < n; j++) {
        scale = dmax(scale, fabs(g[j]) + fabs(qp->q[j]));
        g[j] += qp->q[j];
    }
    for (int i = 0; i < qp->m; i++) {
        double y = qp->dual_ye[i];
        if (y == 0.0)
            continue;
        cf__qp_row_axpy(qp, i, y, g);
        const double *row = qp->row + W * i;
        for (int a = 0; a < cf__qp_row_width(qp, i); a++)
            scale = dmax(scale, fabs(y * row[a]));
    }
    double gmax = 0.0;
    for (int j = 0; j < n; j++)
        gmax = dmax(gmax, fabs(g[j]));
    return gmax <= 1e-11 * scale;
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
    if (cf__qp_factor(qp, NULL) != CF_OK)
        return -1;
    return ne;
}

/* Adds every equality row (full steps of either sign); 1 when done. */
static int
add_equalities(struct cf__qp *qp, struct dual *ds, double tol, double eps,
               struct cf__qp_info *info, enum cf_status *st,
               struct cf_error *err)
{
    for (int i = 0; i < qp->m; i++) {
        if (!is_equality(qp, i))
            continue;
        int added = satisfy_row(qp, ds, i, 1, tol, info, st, err);
        if (*st == CF_OK && added < 0 && qp->may_be_infeasible &&
            fabs(oriented_residual(qp, i, 1, ds->x)) > INFEASIBLE * eps) {
            info->outcome = CF__QP_INFEASIBLE; /* conflicting equalities */
            info->primal_res = fabs(oriented_residual(qp, i, 1, ds->x));
        }
        if (*st != CF_OK || added <= 0)
            return 0;
        qp->dual_mark[i] = 1; /* also when dependent and skipped */
    }
    return 1;
}

/* The finished iteration's working set, multipliers and iterate into the
 * solver's state as the primal-dual stage's warm start, when they are not
 * accurate enough to be the answer (see the top of this file). */
static void
hand_off(struct cf__qp *qp, const struct dual *ds)
{
    original_multipliers(qp, ds);
    commit(qp, ds);
    qp->dual_handoff = 1;
}

enum cf_status
cf__qp_solve_dual(struct cf__qp *qp, const struct cf__qp_settings *s,
                  struct cf__qp_info *info, bool *solved, struct cf_error *err)
{
    *solved = false;
    qp->dual_handoff = 0;
    info->outcome = CF__QP_MAX_ITER; /* until solved or proven infeasible */
    bool bounded = false;
    for (int i = 0; i < qp->m && !bounded; i++)
        bounded = qp->lo[i] != qp->hi[i] &&
                  (isfinite(qp->lo[i]) || isfinite(qp->hi[i]));
    if (!bounded)
        return CF_OK; /* equality rows only: cf__qp_solve_equality */
    int kmax = qp->dual_kmax, ne = prepare(qp, info);
    if (ne < 0 || ne > kmax - 8)
        return CF_OK; /* too many equality rows: the other stages */
    struct dual ds = {.k = 0,
                      .row = qp->dual_row,
                      .side = qp->dual_side,
                      .lam = qp->dual_vec,
                      .L = qp->dual_l,
                      .ld = kmax,
                      .r = qp->dual_vec + kmax,
                      .d = qp->dual_vec + 2 * kmax,
                      .t = qp->dual_vec + 3 * kmax,
                      .x = qp->dual_x,
                      .u = qp->dual_u,
                      .z = qp->dual_z,
                      .w = qp->dual_w,
                      .ucap = qp->dual_ucap,
                      .use_u = qp->dual_ucap > 0,
                      .uslot = qp->dual_uslot,
                      .ufree = qp->dual_ufree,
                      .nfree = qp->dual_ucap,
                      .upool = qp->dual_upool};
    for (int j = 0; j < ds.ucap; j++)
        ds.ufree[j] = ds.ucap - 1 - j;
    enum cf_status st = apply_p(qp, qp->q, ds.x, err);
    double tol = PTOL * s->eps_primal;
    if (st != CF_OK ||
        !add_equalities(qp, &ds, tol, s->eps_primal, info, &st, err))
        return st;
    for (int it = 0; it < 2 * kmax + EXTRA_STEPS; it++) {
        info->outer = it + 1;
        signed char sp = 0;
        int p = most_violated(qp, ds.x, tol, &sp);
        if (p < 0) {
            /* the iterate accumulated its steps: recompute it from the
             * multipliers and check that point */
            bool ok;
            st = recompute(qp, s->eps_primal, &ds, &ok, err);
            if (st != CF_OK)
                return st;
            if (!ok || !signs_hold(qp, &ds)) {
                hand_off(qp, &ds);
                return CF_OK;
            }
            p = most_violated(qp, ds.x, tol, &sp);
            if (p < 0) {
                original_multipliers(qp, &ds);
                if (!stationary(qp, &ds)) {
                    hand_off(qp, &ds); /* not accurate enough */
                    return CF_OK;
                }
            }
            if (p < 0) {
                commit(qp, &ds);
                cf__qp_final_residuals(qp, info);
                info->outcome = CF__QP_SOLVED;
                *solved = true;
                return CF_OK;
            }
        }
        int added = satisfy_row(qp, &ds, p, sp, tol, info, &st, err);
        if (st == CF_OK && added < 0) {
            /* p cannot be met while the working rows hold: a certificate
             * of infeasibility, trusted where the violation is far above
             * rounding (the caller's own threshold for "infeasible"), in
             * the problems the caller says may be infeasible (the
             * least-distance ones, H well conditioned; the epsilon
             * search's are feasible by design) */
            double viol = -oriented_residual(qp, p, sp, ds.x);
            if (qp->may_be_infeasible && viol > INFEASIBLE * s->eps_primal) {
                info->outcome = CF__QP_INFEASIBLE;
                info->primal_res = viol;
            }
            return CF_OK;
        }
        if (st != CF_OK || added == 0)
            return st; /* stuck: the other stages decide */
    }
    return CF_OK;
}
