/*
 * active_set.c - the active-set stages of the QP solver.
 *
 * Primal-dual active-set method (Hintermueller, Ito and Kunisch, SIAM J.
 * Optim. 13, 2002): guess which bound of every inequality row holds, solve
 * the equality-constrained QP on that working set, update the guess from
 * the multipliers' signs and the violated rows; an unchanged working set
 * is an exact solution. Many rows change per iteration, so the count
 * barely grows with n, and the working set of the previous solve (the
 * previous rho or n0) is the warm start. A first phase uses loose
 * tolerances, so that weakly active rows (at their bound with a
 * multiplier near zero, plentiful where the solution keeps the original
 * spline) do not flip at every step; a second phase finishes exactly.
 *
 * The equality subproblem is solved by iterative refinement of the
 * regularised KKT system [H C_W'; C_W -1/mu]: K = H + sum_W mu_i C_i'C_i
 * is factored once (banded Cholesky) and both the stationarity and the
 * feasibility residuals are recomputed at every refinement step. This
 * converges for linearly dependent but consistent rows too (the implicit
 * equalities of method.md 2.5), so no rank decision is needed.
 *
 * If the guesses cycle, a primal active-set method takes over from a
 * feasible point supplied by the caller: one row added (ratio test) or
 * released per step, objective non-increasing (qp.c runs it last, after
 * the interior-point stage).
 */
#include "qp_int.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

#define W CF__QP_ROW_WIDTH
#define LD CF__QP_LDAB
#define PENALTY 1e10   /* mu_i (C_i diag(H)^-1 C_i') */
#define MAX_ITER 80    /* working-set updates per solve */
#define FULL_ITER 30   /* updates that may change many rows */
#define POLISH_ITER 12 /* updates when polishing an interior-point answer */
#define YTOL 1e-11     /* multipliers below this (x max |y|) are 0 */
#define PTOL 3.0       /* violations below this (x eps_primal) are 0 */
#define LOOSE 1e6      /* both scaled up in the first phase */
#define LOOSE_REL                                                              \
    1e-6                  /* the first phase's violation threshold at most
                          * this fraction of the row's own bound */
#define MAX_REFINE 60     /* multiplier updates per equality subproblem */
#define PENALTY_RETRIES 3 /* factorizations with weaker penalties ... */
#define PENALTY_CUT 1e-2  /* ... each this factor weaker */

static double
row_dot(const struct cf__qp *qp, int i, const double *x)
{
    return cf__qp_row_value(qp, i, x);
}

static double
row_norm1(const struct cf__qp *qp, int i)
{
    const double *row = qp->row + W * i;
    double s = 0.0;
    for (int a = 0; a < cf__qp_row_width(qp, i); a++)
        s = cf__qp_max(s, fabs(row[a]));
    return s;
}

/* Penalty of row i: PENALTY over C_i diag(H)^-1 C_i'. */
static double
penalty_of(const struct cf__qp *qp, int i, double hscale)
{
    const double *row = qp->row + W * i;
    int c0 = qp->row_start[i];
    double dual = 0.0;
    for (int a = 0; a < cf__qp_row_width(qp, i); a++) {
        double hjj = qp->h[LD * (c0 + a)];
        if (hjj < 1e-300 * hscale || !(hjj > 0.0))
            hjj = hscale;
        dual += row[a] * row[a] / hjj;
    }
    return dual > 0.0 ? PENALTY / dual : PENALTY * hscale;
}

void
cf__qp_set_penalties(struct cf__qp *qp, double hscale)
{
    for (int i = 0; i < qp->m; i++)
        qp->pmu[i] = penalty_of(qp, i, hscale);
}

/* Starting working set: rows that hold with equality at the current b. */
static void
init_working_set(struct cf__qp *qp, double tol)
{
    for (int i = 0; i < qp->m; i++) {
        if (qp->lo[i] == qp->hi[i]) {
            qp->act[i] = 2;
            continue;
        }
        if (qp->act_valid && i < qp->act_m && qp->act[i] != 2)
            continue;
        /* a cold start guesses every inequality free: the corner b = 0,
         * where all bounds hold with equality, is maximally degenerate */
        (void)tol;
        qp->act[i] = 0;
    }
    for (int i = 0; i < qp->m; i++)
        if (qp->act[i] == 0)
            qp->y[i] = 0.0;
}

static double
target(const struct cf__qp *qp, int i)
{
    return qp->act[i] == -1 ? qp->lo[i] : qp->hi[i];
}

/* Equality subproblem on the working set. *consistent is false when the
 * rows could not be met (contradictory guesses or infeasible rows). */
static enum cf_status
solve_working_set(struct cf__qp *qp, const struct cf__qp_settings *s,
                  struct cf__qp_info *info, bool *consistent,
                  struct cf_error *err)
{
    int n = qp->n;
    qp->k_valid = 0; /* k is overwritten here */
    for (int attempt = 0;; attempt++) {
        memcpy(qp->k, qp->h, sizeof(double) * LD * (size_t)n);
        for (int i = 0; i < qp->m; i++)
            if (qp->act[i] != 0)
                cf__qp_add_row_outer(qp, qp->k, i, qp->pmu[i]);
        info->factorizations++;
        struct cf_error local;
        cf_error_init(&local);
        if (cf__qp_factor(qp, &local) == CF_OK)
            break;
        /* many nearly dependent working rows under the full penalty are
         * not positive definite in floating point: weaker penalties (the
         * refinement below then takes a few more passes) */
        if (attempt >= PENALTY_RETRIES) {
            *consistent = false;
            return CF_OK;
        }
        for (int i = 0; i < qp->m; i++)
            qp->pmu[i] *= PENALTY_CUT;
    }
    /* Iterative refinement of the regularised KKT system
     *   [H  C_W'; C_W  -1/mu] (db, dy) = -(H b + q + C_W'y, C_W b - r):
     * both residuals are recomputed each time, so rounding in the solves
     * with the strongly penalised K is corrected as well. */
    double prev = HUGE_VAL;
    int slow = 0;
    for (int it = 0; it < MAX_REFINE; it++) {
        double *g = qp->g, *rhs = qp->rhs;
        cf__qp_band_times(qp->h, n, qp->b, g);
        double gscale = 0.0;
        for (int j = 0; j < n; j++) {
            gscale = cf__qp_max(gscale, fabs(g[j]) + fabs(qp->q[j]));
            g[j] += qp->q[j];
        }
        double res = 0.0;
        for (int i = 0; i < qp->m; i++) {
            if (qp->act[i] == 0)
                continue;
            cf__qp_row_axpy(qp, i, qp->y[i], g);
            gscale = cf__qp_max(gscale, fabs(qp->y[i]) * row_norm1(qp, i));
            double r = row_dot(qp, i, qp->b) - target(qp, i);
            qp->cb[i] = r;
            res = cf__qp_max(res, fabs(r));
        }
        double gres = 0.0;
        for (int j = 0; j < n; j++) {
            gres = cf__qp_max(gres, fabs(g[j]));
            rhs[j] = -g[j];
        }
        /* at least one solve: the stationarity test is relative to terms
         * (large fixed-point multipliers) that may hide a change of H */
        if (it > 0 && res <= s->eps_primal && gres <= 1e-11 * gscale) {
            *consistent = true;
            return CF_OK;
        }
        for (int i = 0; i < qp->m; i++)
            if (qp->act[i] != 0)
                cf__qp_row_axpy(qp, i, -qp->pmu[i] * qp->cb[i], rhs);
        enum cf_status st =
            cf__linalg_band_cholesky_solve(n, CF__QP_KD, qp->k, LD, rhs, err);
        if (st != CF_OK)
            return st;
        for (int j = 0; j < n; j++)
            qp->b[j] += rhs[j];
        for (int i = 0; i < qp->m; i++)
            if (qp->act[i] != 0)
                qp->y[i] += qp->pmu[i] * (row_dot(qp, i, rhs) + qp->cb[i]);
        double score = cf__qp_max(res / cf__qp_max(s->eps_primal, 1e-300),
                                  gres / cf__qp_max(1e-11 * gscale, 1e-300));
        slow = score > 0.5 * prev ? slow + 1 : 0;
        if (slow >= 6)
            break;
        prev = fmin(prev, score);
    }
    *consistent = false;
    return CF_OK;
}

static void
release(struct cf__qp *qp, int i)
{
    qp->act[i] = 0;
    qp->y[i] = 0.0;
}

/* Updates the working set from the multipliers and the violated rows;
 * returns the number of rows changed. Of wrong-signed rows whose columns
 * overlap, only the one with the largest multiplier is released: coupled
 * neighbours (the small jumps next to the LE, the rows of a segment end)
 * otherwise leave together and come back one by one, an iteration each.
 * In the late phase only the single worst row changes (violations before
 * wrong-signed multipliers). */
static int
update_working_set(struct cf__qp *qp, const struct cf__qp_settings *s,
                   bool single, double loose)
{
    /* the scale of the inequality multipliers only: equality rows (fixed
     * points) can carry far larger ones */
    double ymax = 0.0;
    for (int i = 0; i < qp->m; i++)
        if (qp->act[i] != 2)
            ymax = cf__qp_max(ymax, fabs(qp->y[i]));
    double ytol = YTOL * loose * ymax, ptol = PTOL * s->eps_primal * loose;
    int changes = 0, worst = -1, worst_kind = 0;
    double worst_score = 0.0;
    int held = -1, held_end = -1; /* the release waiting for its overlaps */
    double held_score = 0.0;
    for (int i = 0; i < qp->m; i++) {
        signed char a = qp->act[i], na = a;
        double score = 0.0;
        int kind = 0;
        if (a == 1 && qp->y[i] < -ytol) {
            na = 0, score = -qp->y[i], kind = 1;
        } else if (a == -1 && qp->y[i] > ytol) {
            na = 0, score = qp->y[i], kind = 1;
        } else if (a == 0) {
            double v = row_dot(qp, i, qp->b);
            /* a row with a small bound (near the LE) must not hide a
             * violation that is large for it behind the loose threshold:
             * left free, it flips in and out in the exact phase */
            double pt = ptol;
            if (loose > 1.0)
                pt = cf__qp_max(
                    PTOL * s->eps_primal,
                    cf__qp_min(ptol, LOOSE_REL * cf__qp_max(fabs(qp->hi[i]),
                                                            fabs(qp->lo[i]))));
            if (v > qp->hi[i] + pt)
                na = 1, score = v - qp->hi[i], kind = 2;
            else if (v < qp->lo[i] - pt)
                na = -1, score = qp->lo[i] - v, kind = 2;
        }
        if (na == a)
            continue;
        if (!single && kind == 1) {
            int c0 = qp->row_start[i], end = c0 + cf__qp_row_width(qp, i) - 1;
            if (held >= 0 && c0 <= held_end) { /* overlaps: the larger */
                if (score > held_score)
                    held = i, held_end = end, held_score = score;
                continue;
            }
            if (held >= 0)
                release(qp, held);
            held = i, held_end = end, held_score = score;
            changes++;
            continue;
        }
        changes++;
        if (!single) {
            qp->act[i] = na;
        } else if (kind > worst_kind ||
                   (kind == worst_kind && score > worst_score)) {
            worst = i, worst_kind = kind, worst_score = score;
        }
    }
    if (held >= 0)
        release(qp, held);
    if (single && worst >= 0) {
        int i = worst;
        if (qp->act[i] != 0) {
            release(qp, i);
        } else {
            qp->act[i] = row_dot(qp, i, qp->b) > qp->hi[i] ? 1 : -1;
        }
    }
    return changes;
}

void
cf__qp_final_residuals(struct cf__qp *qp, struct cf__qp_info *info)
{
    int n = qp->n;
    double pr = 0.0;
    for (int i = 0; i < qp->m; i++) {
        double v = row_dot(qp, i, qp->b);
        pr = cf__qp_max(pr, cf__qp_max(v - qp->hi[i], qp->lo[i] - v));
    }
    cf__qp_band_times(qp->h, n, qp->b, qp->g);
    for (int j = 0; j < n; j++)
        qp->g[j] += qp->q[j];
    for (int i = 0; i < qp->m; i++)
        if (qp->y[i] != 0.0)
            cf__qp_row_axpy(qp, i, qp->y[i], qp->g);
    double dr = 0.0;
    for (int j = 0; j < n; j++)
        dr = cf__qp_max(dr, fabs(qp->g[j]));
    info->primal_res = pr > 0.0 ? pr : 0.0;
    info->dual_res = dr;
}

enum cf_status
cf__qp_solve_active_set(struct cf__qp *qp, const struct cf__qp_settings *s,
                        struct cf__qp_info *info, bool *solved,
                        struct cf_error *err)
{
    double hscale = cf__qp_diag_max(qp);
    *solved = false;
    cf__qp_set_penalties(qp, hscale);
    init_working_set(qp, s->eps_primal);
    /* first with loose tolerances, so that weakly active rows (at their
     * bound with a multiplier near zero, plentiful where the solution
     * keeps the original) do not flip at every step; then exactly */
    double loose = LOOSE;
    int since = 0;
    int max_iter = qp->polish ? POLISH_ITER : MAX_ITER;
    for (int it = 0; it < max_iter; it++, since++) {
        bool consistent;
        enum cf_status st = solve_working_set(qp, s, info, &consistent, err);
        if (st != CF_OK)
            return st;
        info->newton++;
        info->outer = it + 1;
        if (!consistent) {
            break;
        }
        int changes = update_working_set(qp, s, since >= FULL_ITER, loose);
        if (changes == 0 && loose > 1.0) {
            loose = 1.0;
            since = 0;
            changes = update_working_set(qp, s, false, loose);
        }
        if (changes == 0) {
            cf__qp_final_residuals(qp, info);
            info->outcome = CF__QP_SOLVED;
            qp->act_valid = 1;
            if (qp->m > qp->act_m)
                qp->act_m = qp->m;
            *solved = true;
            return CF_OK;
        }
    }
    qp->act_valid = 0;
    return CF_OK;
}

enum cf_status
cf__qp_solve_equality(struct cf__qp *qp, const struct cf__qp_settings *s,
                      struct cf__qp_info *info, bool *solved,
                      struct cf_error *err)
{
    double hscale = cf__qp_diag_max(qp);
    *solved = false;
    for (int i = 0; i < qp->m; i++) {
        if (qp->lo[i] == qp->hi[i]) {
            qp->act[i] = 2;
            qp->pmu[i] = penalty_of(qp, i, hscale);
        } else {
            qp->act[i] = 0;
            qp->y[i] = 0.0;
        }
    }
    bool consistent;
    enum cf_status st = solve_working_set(qp, s, info, &consistent, err);
    info->newton++;
    info->outer = 1;
    if (st != CF_OK || !consistent)
        return st;
    double pr = 0.0, dr = 0.0;
    cf__qp_band_times(qp->h, qp->n, qp->b, qp->g);
    for (int j = 0; j < qp->n; j++)
        qp->g[j] += qp->q[j];
    for (int i = 0; i < qp->m; i++)
        if (qp->act[i] == 2) {
            pr = cf__qp_max(pr, fabs(row_dot(qp, i, qp->b) - qp->lo[i]));
            cf__qp_row_axpy(qp, i, qp->y[i], qp->g);
        }
    for (int j = 0; j < qp->n; j++)
        dr = cf__qp_max(dr, fabs(qp->g[j]));
    info->primal_res = pr;
    info->dual_res = dr;
    info->outcome = CF__QP_SOLVED;
    qp->act_valid = 1;
    if (qp->m > qp->act_m)
        qp->act_m = qp->m;
    *solved = true;
    return CF_OK;
}

void
cf__qp_penalize_equalities(struct cf__qp *qp, double *qt)
{
    int n = qp->n;
    double hscale = cf__qp_diag_max(qp);
    memcpy(qp->k, qp->h, sizeof(double) * LD * (size_t)n);
    memcpy(qt, qp->q, sizeof(double) * (size_t)n);
    for (int i = 0; i < qp->m; i++) {
        if (qp->lo[i] != qp->hi[i])
            continue;
        double mu = penalty_of(qp, i, hscale);
        qp->pmu[i] = mu;
        cf__qp_add_row_outer(qp, qp->k, i, mu);
        cf__qp_row_axpy(qp, i, -mu * qp->lo[i], qt);
    }
    qp->k_valid = 0;
}

enum cf_status
cf__qp_solve_penalized(struct cf__qp *qp, struct cf_error *err)
{
    int n = qp->n, prev = qp->pen_n; /* cf__qp_factor clears pen_n */
    double *b = qp->b, *z = qp->pen_z;
    cf__qp_penalize_equalities(qp, b);
    for (int j = 0; j < n; j++)
        b[j] = -b[j];
    enum cf_status st = cf__qp_factor(qp, err);
    if (st != CF_OK)
        return st;
    /* L z = b: the leading part where the factor and b equal the last
     * penalised solve's is that solve's z (neighbouring n0 differ near
     * the TE only); the rest gets the kept part's updates in dtbsv's
     * column order, then the usual substitution, so z is bit for bit the
     * full one's (reference BLAS's dtbsv works column by column) */
    int f = qp->kept_cols < prev ? qp->kept_cols : prev, g = 0;
    while (g < f && memcmp(&b[g], &qp->pen_r[g], sizeof(double)) == 0)
        g++;
    memcpy(qp->pen_r, b, sizeof(double) * (size_t)n);
    memcpy(z + g, b + g, sizeof(double) * (size_t)(n - g));
    const double *k = qp->k;
    for (int j = g > CF__QP_KD ? g - CF__QP_KD : 0; j < g; j++)
        for (int i = g; i <= j + CF__QP_KD && i < n; i++)
            z[i] -= z[j] * k[(i - j) + LD * j];
    cf__linalg_band_triangular_solve(n - g, CF__QP_KD, k + LD * g, LD, 0,
                                     z + g);
    qp->pen_n = n;
    memcpy(b, z, sizeof(double) * (size_t)n);
    cf__linalg_band_triangular_solve(n, CF__QP_KD, k, LD, 1, b);
    return CF_OK;
}

/* Largest violation of the rows at x (0 when feasible). */
static double
violation_at(const struct cf__qp *qp, const double *x)
{
    double v = 0.0;
    for (int i = 0; i < qp->m; i++) {
        double c = row_dot(qp, i, x);
        v = cf__qp_max(v, cf__qp_max(c - qp->hi[i], qp->lo[i] - c));
    }
    return v;
}

/* Longest step alpha <= 1 from x along p keeping the free rows within
 * their bounds; *block is the row that stops it (-1 if none) and *side
 * the bound it meets. */
static double
ratio_test(const struct cf__qp *qp, const double *x, const double *p,
           int *block, signed char *side)
{
    double alpha = 1.0;
    *block = -1;
    for (int i = 0; i < qp->m; i++) {
        if (qp->act[i] != 0)
            continue;
        double a = row_dot(qp, i, p);
        if (a == 0.0)
            continue;
        double c = row_dot(qp, i, x);
        double room = a > 0.0 ? qp->hi[i] - c : qp->lo[i] - c;
        if (!isfinite(room))
            continue;
        double t = room / a;
        if (t < 0.0)
            t = 0.0;
        if (t < alpha) {
            alpha = t;
            *block = i;
            *side = a > 0.0 ? 1 : -1;
        }
    }
    return alpha;
}

/* Releases the working row with the most wrong-signed multiplier;
 * returns false when every multiplier has the right sign. */
static bool
release_worst(struct cf__qp *qp)
{
    double ymax = 0.0, worst = 0.0;
    int wi = -1;
    for (int i = 0; i < qp->m; i++)
        ymax = cf__qp_max(ymax, fabs(qp->y[i]));
    for (int i = 0; i < qp->m; i++) {
        double wrong = qp->act[i] == 1    ? -qp->y[i]
                       : qp->act[i] == -1 ? qp->y[i]
                                          : 0.0;
        if (wrong > 1e-12 * ymax && wrong > worst) {
            worst = wrong;
            wi = i;
        }
    }
    if (wi < 0)
        return false;
    qp->act[wi] = 0;
    qp->y[wi] = 0.0;
    return true;
}

enum cf_status
cf__qp_solve_primal(struct cf__qp *qp, const struct cf__qp_settings *s,
                    struct cf__qp_info *info, bool *solved,
                    struct cf_error *err)
{
    int n = qp->n;
    double hscale = cf__qp_diag_max(qp);
    memset(info, 0, sizeof *info);
    *solved = false;
    double *x = qp->x, *p = qp->d;
    memcpy(x, qp->bfeas, sizeof(double) * (size_t)n);
    if (violation_at(qp, x) > 10.0 * s->eps_primal)
        return CF_OK;
    cf__qp_set_penalties(qp, hscale);
    for (int i = 0; i < qp->m; i++) {
        qp->act[i] = qp->lo[i] == qp->hi[i] ? 2 : 0;
        qp->y[i] = 0.0;
    }
    int max_iter = 2 * qp->m + 50;
    for (int it = 0; it < max_iter; it++) {
        memcpy(qp->b, x, sizeof(double) * (size_t)n);
        bool consistent;
        enum cf_status st = solve_working_set(qp, s, info, &consistent, err);
        if (st != CF_OK)
            return st;
        info->newton++;
        info->outer = it + 1;
        if (!consistent)
            break;
        double pmax = 0.0, xmax = 0.0;
        for (int j = 0; j < n; j++) {
            p[j] = qp->b[j] - x[j];
            pmax = cf__qp_max(pmax, fabs(p[j]));
            xmax = cf__qp_max(xmax, fabs(x[j]));
        }
        /* a step at rounding level is no step: blocking it row by row
         * would only grow the working set with degenerate rows */
        int block = -1;
        signed char side = 0;
        double alpha = 1.0;
        if (pmax > 1e-12 * xmax)
            alpha = ratio_test(qp, x, p, &block, &side);
        for (int j = 0; j < n; j++)
            x[j] += alpha * p[j];
        if (block >= 0) {
            qp->act[block] = side;
            continue;
        }
        /* at the working-set minimiser: optimal unless a multiplier has
         * the wrong sign */
        if (!release_worst(qp)) {
            memcpy(qp->b, x, sizeof(double) * (size_t)n);
            cf__qp_final_residuals(qp, info);
            info->outcome = CF__QP_SOLVED;
            qp->act_valid = 1;
            if (qp->m > qp->act_m)
                qp->act_m = qp->m;
            *solved = true;
            return CF_OK;
        }
    }
    memcpy(qp->b, x, sizeof(double) * (size_t)n);
    qp->act_valid = 0;
    return CF_OK;
}
