/*
 * interior_point.c - the QP solver's primal-dual interior-point stage.
 *
 * For the QPs the active-set stages cannot finish: large smooth surfaces,
 * where hundreds of jump bounds bind at once, nearly dependent, with
 * bounds that span twelve decades (1e-4 at the LE, 1e-16 at the TE). An
 * active-set method changes its working set row by row or guesses it
 * from signs that sit at rounding level there; an interior-point method
 * needs no working set at all: every iteration is one banded Cholesky of
 * H + sum_i Sigma_i C_i'C_i (the rows are 5 wide, so the matrix keeps
 * half-bandwidth 4), and the iteration count (Mehrotra's predictor-
 * corrector, Nocedal and Wright, Numerical Optimization, 2006, 16.6) is
 * a few dozen whatever n and however many rows bind.
 *
 * Inequality rows get a slack and a multiplier per finite side; equality
 * rows enter through a regularised KKT block [K C_E'; C_E -delta] whose
 * multiplier correction is refined up to three times per solve (the
 * proximal method of multipliers on the linear system), which tolerates
 * dependent rows. An interval narrower than 8 primal tolerances (4e-13
 * of the data) is widened to that about its middle: at rounding width
 * the barrier terms are unbounded in floating point, and the step's
 * bound check (fit.c) accepts that much as rounding. The iterate's
 * slacks stay positive, so the result keeps every bound up to the final
 * primal residual. It ends when the complementarity has dropped by 1e-8
 * and the last step moved b by less than 1e-9 of it: the primal answer
 * is then as accurate as the solves allow (its dual residual stalls
 * near 1e-11 on the hardest data, which is why qp.c polishes it).
 * Deterministic (fixed loop order).
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB
#define MAX_ITER 60        /* interior-point iterations */
#define STEP_TO_EDGE 0.995 /* fraction of the step to the boundary */
#define EQ_WEIGHT 1e9      /* 1/delta of the equality block, x hscale/|C_i|^2 */
#define EQ_REFINE 3        /* multiplier refinements of the equality block */
#define MIN_WIDTH 8.0      /* narrowest interval, x eps_primal */
#define ACTIVE_FRAC 1e-4   /* slack/interval below which a row is active */
#define MU_DROP 1e-8       /* converged: complementarity down by this ... */
#define MOVE_TOL 1e-9      /* ... and the last move below this of max |b| */

/* Row kinds. */
enum { ROW_FREE = 0, ROW_EQ, ROW_LO, ROW_HI, ROW_BOX };

/* The per-row arrays of the stage, bound to qp->ipm. */
struct ipm_rows {
    double *sl, *su, *zl, *zu; /* slacks and multipliers per side */
    double *dsl, *dsu, *dzl, *dzu;
    double *target; /* equality rows: their value */
    double *lam;    /* equality rows: multipliers */
    double *dlam;
    double *cb;        /* C b */
    double *g;         /* per-row right-hand side term */
    double *sig;       /* Sigma_i */
    double *lo, *hi;   /* the bounds, rounding-width ones widened */
    signed char *kind; /* ROW_* */
};

static void
bind_rows(struct cf__qp *qp, struct ipm_rows *r)
{
    int m = qp->m_max > 1 ? qp->m_max : 1;
    double *p = qp->ipm;
    r->sl = p;
    r->su = p + m;
    r->zl = p + 2 * m;
    r->zu = p + 3 * m;
    r->dsl = p + 4 * m;
    r->dsu = p + 5 * m;
    r->dzl = p + 6 * m;
    r->dzu = p + 7 * m;
    r->target = p + 8 * m;
    r->lam = p + 9 * m;
    r->dlam = p + 10 * m;
    r->cb = p + 11 * m;
    r->g = p + 12 * m;
    r->sig = p + 13 * m;
    r->lo = p + 14 * m;
    r->hi = p + 15 * m;
    r->kind = (signed char *)(p + 16 * m);
}

size_t
cf__qp_ipm_size(int m_max)
{
    size_t m = (size_t)(m_max > 1 ? m_max : 1);
    return sizeof(double) * m * 16 + m + 8;
}

static double
row_norm2(const struct cf__qp *qp, int i)
{
    const double *row = qp->row + W * i;
    double s = 0.0;
    for (int a = 0; a < W; a++)
        s += row[a] * row[a];
    return s > 0.0 ? s : 1.0;
}

/* Classifies the rows; returns the number of inequality sides. */
static int
classify(struct cf__qp *qp, struct ipm_rows *r, double min_width)
{
    int sides = 0;
    for (int i = 0; i < qp->m; i++) {
        double lo = qp->lo[i], hi = qp->hi[i];
        if (lo < hi && hi - lo < min_width) {
            double mid = 0.5 * (lo + hi);
            lo = mid - 0.5 * min_width;
            hi = mid + 0.5 * min_width;
        }
        r->lo[i] = lo;
        r->hi[i] = hi;
        bool fl = isfinite(lo), fh = isfinite(hi);
        if (fl && fh && lo == hi) {
            r->kind[i] = ROW_EQ;
            r->target[i] = lo;
        } else if (fl && fh) {
            r->kind[i] = ROW_BOX;
            sides += 2;
        } else if (fl) {
            r->kind[i] = ROW_LO;
            sides++;
        } else if (fh) {
            r->kind[i] = ROW_HI;
            sides++;
        } else {
            r->kind[i] = ROW_FREE;
        }
    }
    return sides;
}

/* Dual residual rd = H b + q - sum C_i'(zl - zu) + sum_E C_i' lam; returns
 * its max norm. */
static double
dual_residual(struct cf__qp *qp, const struct ipm_rows *r, double *rd)
{
    cf__qp_band_times(qp->h, qp->n, qp->b, rd);
    for (int j = 0; j < qp->n; j++)
        rd[j] += qp->q[j];
    for (int i = 0; i < qp->m; i++) {
        double f = 0.0;
        switch (r->kind[i]) {
        case ROW_EQ:
            f = r->lam[i];
            break;
        case ROW_LO:
            f = -r->zl[i];
            break;
        case ROW_HI:
            f = r->zu[i];
            break;
        case ROW_BOX:
            f = r->zu[i] - r->zl[i];
            break;
        default:
            continue;
        }
        cf__qp_row_axpy(qp, i, f, rd);
    }
    double mx = 0.0;
    for (int j = 0; j < qp->n; j++)
        mx = cf__qp_max(mx, fabs(rd[j]));
    return mx;
}

/* Primal residuals (max norm) of the rows at cb. */
static double
primal_residual(const struct cf__qp *qp, const struct ipm_rows *r)
{
    double mx = 0.0;
    for (int i = 0; i < qp->m; i++) {
        double c = r->cb[i];
        switch (r->kind[i]) {
        case ROW_EQ:
            mx = cf__qp_max(mx, fabs(c - r->target[i]));
            break;
        case ROW_LO:
            mx = cf__qp_max(mx, fabs(c - r->sl[i] - r->lo[i]));
            break;
        case ROW_HI:
            mx = cf__qp_max(mx, fabs(c + r->su[i] - r->hi[i]));
            break;
        case ROW_BOX:
            mx = cf__qp_max(mx, fabs(c - r->sl[i] - r->lo[i]));
            mx = cf__qp_max(mx, fabs(c + r->su[i] - r->hi[i]));
            break;
        default:
            break;
        }
    }
    return mx;
}

/* Builds and factors K = H + sum Sigma_i C_i'C_i + sum_E w_i C_i'C_i
 * (+ a regularisation if needed) in qp->k. */
static enum cf_status
factor(struct cf__qp *qp, const struct ipm_rows *r, double hscale,
       struct cf__qp_info *info, struct cf_error *err)
{
    int n = qp->n;
    double reg = 0.0;
    for (int attempt = 0; attempt < 8; attempt++) {
        memcpy(qp->k, qp->h, sizeof(double) * LD * (size_t)n);
        for (int i = 0; i < qp->m; i++)
            if (r->kind[i] != ROW_FREE)
                cf__qp_add_row_outer(qp, qp->k, i, r->sig[i]);
        double kmax = 0.0;
        for (int j = 0; j < n; j++)
            kmax = cf__qp_max(kmax, qp->k[LD * j]);
        for (int j = 0; j < n; j++)
            qp->k[LD * j] += reg;
        info->factorizations++;
        struct cf_error local;
        cf_error_init(&local);
        if (cf__linalg_band_cholesky(n, CF__QP_KD, qp->k, LD, &local) == CF_OK)
            return CF_OK;
        reg = reg > 0.0 ? reg * 100.0 : 1e-14 * cf__qp_max(kmax, hscale);
        if (!isfinite(reg))
            break;
    }
    return CF_ERROR(err, CF_ENUMERIC,
                    "interior-point matrix not positive definite");
}

/* One Newton direction for complementarity targets (cl, cu) per side:
 * fills db (qp->d) and the row directions. rd is the dual residual. */
static enum cf_status
direction(struct cf__qp *qp, struct ipm_rows *r, const double *rd,
          const double *cl, const double *cu, struct cf_error *err)
{
    int n = qp->n;
    double *db = qp->d, *rhs = qp->rhs;
    /* per-row terms g_i: (cl - zl rl)/sl - (cu + zu ru)/su, where rl, ru
     * are the primal residuals of the sides */
    for (int i = 0; i < qp->m; i++) {
        double c = r->cb[i], g = 0.0;
        int kd = r->kind[i];
        if (kd == ROW_LO || kd == ROW_BOX) {
            double rl = c - r->sl[i] - r->lo[i];
            g += (cl[i] - r->zl[i] * rl) / r->sl[i];
        }
        if (kd == ROW_HI || kd == ROW_BOX) {
            double ru = c + r->su[i] - r->hi[i];
            g -= (cu[i] + r->zu[i] * ru) / r->su[i];
        }
        r->g[i] = g;
        r->dlam[i] = 0.0;
    }
    /* the equality block by refinement: K db = -rd + sum C_i' g_i
     * - sum_E C_i'(dlam_i + w_i re_i) with dlam_i += w_i (C_i db + re_i)
     * after each solve */
    for (int pass = 0; pass < EQ_REFINE; pass++) {
        for (int j = 0; j < n; j++)
            rhs[j] = -rd[j];
        for (int i = 0; i < qp->m; i++) {
            int kd = r->kind[i];
            if (kd == ROW_FREE)
                continue;
            double f;
            if (kd == ROW_EQ)
                f = -(r->dlam[i] + r->sig[i] * (r->cb[i] - r->target[i]));
            else
                f = r->g[i];
            cf__qp_row_axpy(qp, i, f, rhs);
        }
        memcpy(db, rhs, sizeof(double) * (size_t)n);
        enum cf_status st =
            cf__linalg_band_cholesky_solve(n, CF__QP_KD, qp->k, LD, db, err);
        if (st != CF_OK)
            return st;
        double worst = 0.0, scale = 0.0;
        for (int i = 0; i < qp->m; i++) {
            if (r->kind[i] != ROW_EQ)
                continue;
            double re = r->cb[i] - r->target[i];
            double v = cf__qp_row_value(qp, i, db) + re;
            r->dlam[i] += r->sig[i] * v;
            worst = cf__qp_max(worst, fabs(v));
            scale = cf__qp_max(scale, fabs(re));
        }
        if (worst <= 1e-14 * cf__qp_max(scale, 1e-300))
            break;
    }
    /* the rows' directions from db */
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        double cd = kd == ROW_FREE ? 0.0 : cf__qp_row_value(qp, i, db);
        double c = r->cb[i];
        if (kd == ROW_LO || kd == ROW_BOX) {
            double rl = c - r->sl[i] - r->lo[i];
            r->dsl[i] = cd + rl;
            r->dzl[i] = (cl[i] - r->zl[i] * r->dsl[i]) / r->sl[i];
        }
        if (kd == ROW_HI || kd == ROW_BOX) {
            double ru = c + r->su[i] - r->hi[i];
            r->dsu[i] = -ru - cd;
            r->dzu[i] = (cu[i] - r->zu[i] * r->dsu[i]) / r->su[i];
        }
    }
    return CF_OK;
}

/* Max residual of the equality rows at b + a d (d = qp->d). */
static double
eq_residual(const struct cf__qp *qp, const struct ipm_rows *r, const double *b,
            double a)
{
    double mx = 0.0;
    for (int i = 0; i < qp->m; i++) {
        if (r->kind[i] != ROW_EQ)
            continue;
        double v = cf__qp_row_value(qp, i, b) - r->target[i];
        if (a != 0.0)
            v += a * cf__qp_row_value(qp, i, qp->d);
        mx = cf__qp_max(mx, fabs(v));
    }
    return mx;
}

/* Largest step in (0, 1] keeping v + a dv >= 0 for all sides. */
static double
max_step(const struct cf__qp *qp, const struct ipm_rows *r)
{
    double a = 1.0;
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        if (kd == ROW_LO || kd == ROW_BOX) {
            if (r->dsl[i] < 0.0)
                a = cf__qp_min(a, -r->sl[i] / r->dsl[i]);
            if (r->dzl[i] < 0.0)
                a = cf__qp_min(a, -r->zl[i] / r->dzl[i]);
        }
        if (kd == ROW_HI || kd == ROW_BOX) {
            if (r->dsu[i] < 0.0)
                a = cf__qp_min(a, -r->su[i] / r->dsu[i]);
            if (r->dzu[i] < 0.0)
                a = cf__qp_min(a, -r->zu[i] / r->dzu[i]);
        }
    }
    return a;
}

/* Mean complementarity after a step a (a = 0: now). */
static double
mean_gap(const struct cf__qp *qp, const struct ipm_rows *r, double a, int sides)
{
    double s = 0.0;
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        if (kd == ROW_LO || kd == ROW_BOX)
            s += (r->sl[i] + a * r->dsl[i]) * (r->zl[i] + a * r->dzl[i]);
        if (kd == ROW_HI || kd == ROW_BOX)
            s += (r->su[i] + a * r->dsu[i]) * (r->zu[i] + a * r->dzu[i]);
    }
    return sides > 0 ? s / sides : 0.0;
}

/* Starting slacks and multipliers from the current b. */
static void
start_point(struct cf__qp *qp, struct ipm_rows *r, double zscale,
            double floor_s)
{
    for (int i = 0; i < qp->m; i++) {
        double c = r->cb[i], lo = r->lo[i], hi = r->hi[i];
        int kd = r->kind[i];
        r->lam[i] = 0.0;
        if (kd == ROW_BOX) {
            double w = hi - lo, fl = 0.1 * w;
            r->sl[i] = cf__qp_max(c - lo, fl);
            r->su[i] = cf__qp_max(hi - c, fl);
        } else if (kd == ROW_LO) {
            r->sl[i] = cf__qp_max(c - lo, cf__qp_max(floor_s, 1e-3 * fabs(lo)));
        } else if (kd == ROW_HI) {
            r->su[i] = cf__qp_max(hi - c, cf__qp_max(floor_s, 1e-3 * fabs(hi)));
        }
    }
    /* multipliers balanced with the slacks: s z the same for all sides,
     * at the mean of zscale s (a well-centred start) */
    double sum = 0.0;
    int cnt = 0;
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        if (kd == ROW_LO || kd == ROW_BOX)
            sum += r->sl[i], cnt++;
        if (kd == ROW_HI || kd == ROW_BOX)
            sum += r->su[i], cnt++;
    }
    double mu0 = cnt > 0 ? zscale * sum / cnt : 0.0;
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        if (kd == ROW_LO || kd == ROW_BOX)
            r->zl[i] = mu0 / r->sl[i];
        if (kd == ROW_HI || kd == ROW_BOX)
            r->zu[i] = mu0 / r->su[i];
    }
}

/* The working set the interior-point solution identifies, as the
 * active-set stages read it (act, act_valid) and the multipliers y. */
static void
export_solution(struct cf__qp *qp, const struct ipm_rows *r)
{
    for (int i = 0; i < qp->m; i++) {
        int kd = r->kind[i];
        double y = 0.0;
        signed char act = 0;
        if (kd == ROW_EQ) {
            y = r->lam[i];
            act = r->lo[i] == r->hi[i] ? 2 : (y > 0.0 ? 1 : -1);
        } else if (kd == ROW_BOX) {
            /* at a solution one slack of an active row vanishes while the
             * other spans the interval; an inactive row keeps both a
             * fair part of it */
            double w = r->sl[i] + r->su[i];
            if (r->su[i] <= ACTIVE_FRAC * w && r->zu[i] > r->zl[i])
                act = 1;
            else if (r->sl[i] <= ACTIVE_FRAC * w && r->zl[i] > r->zu[i])
                act = -1;
            y = act ? r->zu[i] - r->zl[i] : 0.0;
        } else if (kd == ROW_LO || kd == ROW_HI) {
            double sl = kd == ROW_LO ? r->sl[i] : r->su[i];
            double z = kd == ROW_LO ? r->zl[i] : r->zu[i];
            double ref = fabs(kd == ROW_LO ? r->lo[i] : r->hi[i]) +
                         fabs(r->cb[i]) + 1e-300;
            if (sl <= ACTIVE_FRAC * ref) {
                act = kd == ROW_LO ? -1 : 1;
                y = kd == ROW_LO ? -z : z;
            }
        }
        qp->y[i] = y;
        qp->act[i] = act;
    }
    qp->act_valid = 1;
    if (qp->m > qp->act_m)
        qp->act_m = qp->m;
}

enum cf_status
cf__qp_solve_interior(struct cf__qp *qp, const struct cf__qp_settings *s,
                      struct cf__qp_info *info, bool *solved,
                      struct cf_error *err)
{
    struct ipm_rows r;
    bind_rows(qp, &r);
    int n = qp->n;
    *solved = false;
    double hscale = cf__qp_diag_max(qp);
    if (!(hscale > 0.0) || !isfinite(hscale))
        return CF_ERROR(err, CF_ENUMERIC,
                        "QP Hessian has no positive diagonal");
    int sides = classify(qp, &r, MIN_WIDTH * s->eps_primal);
    /* scales: rows in b's units (eps_primal ~ 1e-13 of them), the
     * multipliers in the gradient's */
    double bscale = s->eps_primal * 1e13;
    double zscale = cf__qp_max(s->eps_dual * 1e12, hscale * bscale) * 1e-2;
    cf__qp_rows_times(qp, qp->b, r.cb);
    start_point(qp, &r, zscale, 1e-3 * bscale);
    for (int i = 0; i < qp->m; i++)
        if (r.kind[i] == ROW_EQ)
            r.sig[i] = EQ_WEIGHT * hscale / row_norm2(qp, i);
    double *rd = qp->g, *cl = qp->dual_ye, *cu = qp->dual_re;
    double best_pr = HUGE_VAL, best_dr = HUGE_VAL, mu0 = 0.0, move = HUGE_VAL;
    bool blown = false;
    for (int it = 0; it < MAX_ITER; it++) {
        double dr = dual_residual(qp, &r, rd);
        double pr = primal_residual(qp, &r);
        double mu = mean_gap(qp, &r, 0.0, sides);
        info->primal_res = pr;
        info->dual_res = dr;
        info->newton = it;
        best_pr = pr;
        best_dr = dr;
        /* converged: residuals within tolerance, and the complementarity
         * so small that the bounds it leaves unresolved move b by far
         * less than the primal tolerance */
        if (it == 0)
            mu0 = mu;
        /* converged: with equality rows only, the KKT conditions to the
         * tolerances; else the complementarity has dropped and b stopped
         * moving */
        bool kkt = sides == 0 && pr <= s->eps_primal && dr <= s->eps_dual;
        if (kkt ||
            (pr <= s->eps_primal && mu <= MU_DROP * mu0 && move <= MOVE_TOL)) {
            *solved = true;
            break;
        }
        for (int i = 0; i < qp->m; i++) {
            int kd = r.kind[i];
            if (kd == ROW_EQ)
                continue; /* its weight is fixed: 1/delta */
            double sg = 0.0;
            if (kd == ROW_LO || kd == ROW_BOX)
                sg += r.zl[i] / r.sl[i];
            if (kd == ROW_HI || kd == ROW_BOX)
                sg += r.zu[i] / r.su[i];
            r.sig[i] = sg;
        }
        enum cf_status st = factor(qp, &r, hscale, info, err);
        if (st != CF_OK)
            return st;
        /* predictor: sigma = 0 */
        for (int i = 0; i < qp->m; i++) {
            cl[i] = -r.sl[i] * r.zl[i];
            cu[i] = -r.su[i] * r.zu[i];
        }
        st = direction(qp, &r, rd, cl, cu, err);
        if (st != CF_OK)
            return st;
        double a_aff = max_step(qp, &r);
        double mu_aff = mean_gap(qp, &r, a_aff, sides);
        double ratio = mu > 0.0 ? mu_aff / mu : 0.0;
        double sigma = ratio * ratio * ratio;
        /* corrector: sigma mu - s z - ds_aff dz_aff */
        for (int i = 0; i < qp->m; i++) {
            int kd = r.kind[i];
            if (kd == ROW_LO || kd == ROW_BOX)
                cl[i] = sigma * mu - r.sl[i] * r.zl[i] - r.dsl[i] * r.dzl[i];
            if (kd == ROW_HI || kd == ROW_BOX)
                cu[i] = sigma * mu - r.su[i] * r.zu[i] - r.dsu[i] * r.dzu[i];
        }
        st = direction(qp, &r, rd, cl, cu, err);
        if (st != CF_OK)
            return st;
        double a = STEP_TO_EDGE * max_step(qp, &r);
        if (a > 1.0)
            a = 1.0;
        if (!(a > 0.0))
            break;
        /* a safeguard for the last digits: a step that multiplies the
         * equality residual (an inaccurate direction of a nearly
         * singular matrix) is shortened */
        double eq_now = eq_residual(qp, &r, qp->b, 0.0);
        for (int cut = 0; cut < 6 && eq_now <= s->eps_primal; cut++) {
            if (eq_residual(qp, &r, qp->b, a) <=
                cf__qp_max(4.0 * eq_now, 0.5 * s->eps_primal))
                break;
            a *= 0.25;
        }
        bool finite = true; /* a direction of a singular matrix: stop */
        for (int j = 0; j < n && finite; j++)
            finite = isfinite(a * qp->d[j]);
        if (!finite) {
            blown = true;
            break;
        }
        double dbmax = 0.0, bmax = 0.0;
        for (int j = 0; j < n; j++) {
            qp->b[j] += a * qp->d[j];
            dbmax = cf__qp_max(dbmax, fabs(a * qp->d[j]));
            bmax = cf__qp_max(bmax, fabs(qp->b[j]));
        }
        move = dbmax / cf__qp_max(bmax, 1e-300);
        for (int i = 0; i < qp->m; i++) {
            int kd = r.kind[i];
            if (kd == ROW_EQ)
                r.lam[i] += a * r.dlam[i];
            if (kd == ROW_LO || kd == ROW_BOX) {
                r.sl[i] += a * r.dsl[i];
                r.zl[i] += a * r.dzl[i];
            }
            if (kd == ROW_HI || kd == ROW_BOX) {
                r.su[i] += a * r.dsu[i];
                r.zu[i] += a * r.dzu[i];
            }
        }
        cf__qp_rows_times(qp, qp->b, r.cb);
    }
    info->primal_res = best_pr;
    info->dual_res = best_dr;
    for (int j = 0; j < n; j++)
        if (!isfinite(qp->b[j]))
            return CF_ERROR(err, CF_ENUMERIC,
                            "interior-point iterate is not finite");
    if (blown || !isfinite(best_pr) || !isfinite(best_dr)) {
        /* the last finite iterate, unfinished: the caller's checks keep
         * it out of the result, and its multipliers out of the warm
         * start */
        info->primal_res = info->dual_res = HUGE_VAL;
        info->outcome = CF__QP_MAX_ITER;
        qp->act_valid = 0;
        return CF_OK;
    }
    export_solution(qp, &r);
    info->outcome = *solved ? CF__QP_SOLVED : CF__QP_MAX_ITER;
    return CF_OK;
}
