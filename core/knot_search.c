/*
 * knot_search.c - the n0 search of method.md 2.7: the smallest n0 whose
 * least-distance QP (minimum E under the segment, thickness, jump-bound
 * and knot-reduction rows) stays within 0.05 epsilon.
 *
 * E_min(n0) falls as n0 grows (the feasible sets are nested), so any
 * bracketing finds the same n0. Two lower bounds decide most n0 without
 * the exact QP: the relaxation without the jump bounds (one equality
 * solve; exact when its solution keeps them) and, cheaper, the same with
 * the equality rows penalised (one mostly kept factorization and one
 * back-solve). The search takes the relaxation of n - 4, walks down on
 * penalised bounds to the largest bad n0 next to an admitted one, then
 * solves exactly upwards from there. Every solve goes through fit.c's
 * loaded QP; the bases of neighbouring n0 differ only near the TE, which
 * the assembly and the factorization exploit.
 */
#include "smoother_int.h"

#include <math.h>
#include <string.h>

#define LD CF__QP_LDAB

/* The relaxation of the least-distance problem without the jump bounds
 * (only knot reduction and the fixed rows): one equality-constrained
 * solve. Its E is a lower bound on E_min(n0), and when its solution
 * happens to satisfy the bounds it is the least-distance solution. The
 * solver's working set and multipliers are kept aside and restored. */
static enum cf_status
relaxed_bound(cf_smoother *sm, double *e, bool *exact, struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    int nj = sm->nj;
    struct cf__fit_kept kept = cf__fit_drop_jump_bounds(sm);
    bool feasible = true;
    enum cf_status st = cf__fit_least_distance(sm, e, &feasible, err);
    cf__fit_restore_jump_bounds(sm, kept);
    *exact = false;
    if (st == CF_OK && feasible) {
        /* does the relaxed solution keep every jump bound? */
        double scale = cf__fit_max_abs(sm->c, sm->n - 4), tol = 3e-13 * scale;
        bool inside = true;
        for (int r = 0; r < nj && inside; r++) {
            double v = cf__qp_row_value(qp, r, qp->b);
            inside = v <= qp->hi[r] + tol && v >= qp->lo[r] - tol;
        }
        *exact = inside;
    }
    if (st == CF_OK && !feasible)
        *e = 0.0; /* no information */
    return st;
}

/* A cheaper lower bound than relaxed_bound: the least-distance problem
 * with the jump bounds dropped and the equality rows only penalised, one
 * factorization (mostly kept from the last n0) and one solve. Its minimum
 * is at most the relaxation's (the penalty vanishes on the relaxation's
 * feasible set), so its E bounds E_min(n0) from below as well. */
static enum cf_status
penalized_bound(cf_smoother *sm, double *e, struct cf_error *err)
{
    struct cf__qp *qp = &sm->qp;
    int nv = qp->n;
    memcpy(qp->h, sm->p1u, sizeof(double) * LD * (size_t)nv);
    memcpy(qp->q, sm->qfu, sizeof(double) * (size_t)nv);
    qp->reuse_factor = 1;
    enum cf_status st = cf__qp_solve_penalized(qp, err);
    qp->reuse_factor = 0;
    sm->qp_solves++;
    sm->factorizations++;
    if (st != CF_OK)
        return st;
    return cf__fit_values_and_error(sm, e, err);
}

static void
record_try(struct cf_step_info *info, int n0, double e, bool bound)
{
    if (info->n0_tries < CF_N0_HISTORY) {
        info->n0_history[info->n0_tries] = n0;
        info->n0_error[info->n0_tries] = e;
        info->n0_bound[info->n0_tries] = bound;
        info->n0_tries++;
    }
}

/* The relaxed problem at n0: *e is its minimum E (a lower bound on
 * E_min(n0)); when *exact its solution keeps the bounds and is the
 * least-distance solution (then it is also recorded as a feasible point).
 * Without need_exact only the penalised bound is solved (unless it falls
 * within rounding of the target), and the result is never exact. */
static enum cf_status
try_relaxed(cf_smoother *sm, int n0, double target, bool need_exact, double *e,
            bool *exact, struct cf_step_info *info, struct cf_error *err)
{
    sm->n0 = n0;
    *exact = false;
    enum cf_status st = cf__fit_load_rows(sm, err);
    if (st == CF_OK && !need_exact) {
        st = penalized_bound(sm, e, err);
        /* a margin far above its rounding: a bound this close to the
         * target is left to the exact relaxation */
        if (st == CF_OK && fabs(*e / target - 1.0) > 1e-6) {
            record_try(info, n0, *e, true);
            return CF_OK;
        }
    }
    if (st == CF_OK)
        st = relaxed_bound(sm, e, exact, err);
    if (st != CF_OK)
        return st;
    if (*exact) {
        double *dst = *e <= target ? sm->v_hi : sm->v_lo;
        memcpy(dst, sm->v, sizeof(double) * (size_t)sm->n);
        if (*e <= target)
            sm->hi_ok = true;
        else
            sm->lo_ok = true;
    }
    record_try(info, n0, *e, !*exact);
    return CF_OK;
}

/* The relaxation's entry for n0 in the history (-1: none). */
static int
relaxed_entry(const struct cf_step_info *info, int n0)
{
    for (int k = info->n0_tries - 1; k >= 0; k--)
        if (info->n0_history[k] == n0)
            return k;
    return -1;
}

/* The least-distance problem at n0, exactly (the relaxation first when it
 * already decides; a relaxation solved before is not solved again). */
static enum cf_status
try_n0(cf_smoother *sm, int n0, double target, bool *good,
       struct cf_step_info *info, struct cf_error *err)
{
    double e;
    bool exact;
    int k = relaxed_entry(info, n0);
    enum cf_status st;
    if (k >= 0) {
        e = info->n0_error[k];
        exact = !info->n0_bound[k];
        sm->n0 = n0;
        st = exact || e > target ? CF_OK : cf__fit_load_rows(sm, err);
    } else {
        st = try_relaxed(sm, n0, target, true, &e, &exact, info, err);
        k = info->n0_tries - 1;
    }
    if (st != CF_OK)
        return st;
    if (exact || e > target) {
        *good = e <= target;
        return CF_OK;
    }
    cf__fit_request_feasible_start(sm, sm->lo_ok ? sm->v_lo : NULL);
    bool feasible = true;
    st = cf__fit_least_distance(sm, &e, &feasible, err);
    sm->feas_pending = false; /* v_lo changes below */
    if (st != CF_OK)
        return st;
    if (!feasible || (e <= target && !cf__fit_keeps_bounds(sm, sm->v)))
        e = HUGE_VAL; /* infeasible, or unfinished: no evidence for n0 */
    else if (e <= target) {
        memcpy(sm->v_hi, sm->v, sizeof(double) * (size_t)sm->n);
        sm->hi_ok = true;
    } else {
        memcpy(sm->v_lo, sm->v, sizeof(double) * (size_t)sm->n);
        sm->lo_ok = true;
    }
    if (k >= 0 && k < CF_N0_HISTORY) { /* the exact value replaces the bound */
        info->n0_error[k] = e;
        info->n0_bound[k] = false;
    }
    *good = e <= target;
    return CF_OK;
}

/* The relaxation's part of the n0 search: from the top down, the
 * largest n0 whose relaxation bound already exceeds the target (*bad,
 * everything below it is bad too) next to the smallest one it admits.
 * Near the top E_relax(n0)^2 grows about linearly as knots go (each
 * removed knot of noisy data costs about the same error energy), and a
 * little faster further down, so the secant of E^2 over the last two
 * admitted n0 overestimates the knots that may go: the step down is the
 * whole number of knots it predicts (at least 1, at most four times the
 * last step), which usually lands just past the last admitted n0; once
 * a bad n0 is found, bisection. The bounds are the penalised ones, so an
 * admitted n0 is never proven good here. Most searches end within a few
 * knots of n - 4 (top), in a handful of solves. */
static enum cf_status
relaxed_descent(cf_smoother *sm, double target, int *bad, int top,
                struct cf_step_info *info, struct cf_error *err)
{
    int adm = top, prev = -1, step = 1;
    double t2 = target * target, g_adm = 0.0, g_prev = 0.0;
    if (info->n0_tries > 0)
        g_adm = info->n0_error[info->n0_tries - 1] *
                info->n0_error[info->n0_tries - 1]; /* the n0 = n - 4 try */
    bool descending = true;
    while (adm - *bad > 1) {
        int c = descending ? adm - step : *bad + (adm - *bad) / 2;
        if (c <= *bad)
            c = *bad + (adm - *bad) / 2;
        double e;
        bool exact;
        enum cf_status st =
            try_relaxed(sm, c, target, false, &e, &exact, info, err);
        if (st != CF_OK)
            return st;
        if (e > target) {
            *bad = c;
            descending = false;
            continue;
        }
        prev = adm;
        g_prev = g_adm;
        adm = c;
        g_adm = e * e;
        double kappa = (g_adm - g_prev) / (double)(prev - adm);
        double knots = kappa > 0.0 ? (t2 - g_adm) / kappa : 2.0 * step;
        int next =
            knots < 1.0 ? 1 : (knots > 4.0 * step ? 4 * step : (int)knots);
        step = next;
    }
    return CF_OK;
}

enum cf_status
cf__fit_search_n0(cf_smoother *sm, int lo, double target,
                  struct cf_step_info *info, struct cf_error *err)
{
    int hi = sm->n - 4;
    bool good = false;
    if (lo < 1)
        lo = 1;
    if (lo > hi)
        lo = hi;
    /* E_min(n0) falls as n0 grows (nested feasible sets), and the
     * relaxation without jump bounds bounds it from below. So: the
     * relaxation of n0 = n - 4, then relaxations down from the top to the
     * largest n0 whose bound exceeds 0.05 epsilon (every n0 below is bad
     * as well); exact solves then step up from there to the first good
     * one (usually at once). The smallest n0 is solved only when the
     * search gets down to it. */
    if (lo == hi) {
        enum cf_status st = try_n0(sm, lo, target, &good, info, err);
        sm->n0 = good ? lo : 0;
        return st;
    }
    /* n - 4 by its relaxation only: bad already there means no n0 is
     * good; its exact solve waits until nothing smaller proves good */
    double e;
    bool exact;
    enum cf_status st =
        try_relaxed(sm, hi, target, true, &e, &exact, info, err);
    if (st != CF_OK)
        return st;
    if (e > target) {
        sm->n0 = 0;
        return CF_OK;
    }
    /* bad: proven bad (lo - 1: below the range); top: good when top_ok */
    int bad = lo - 1, top = hi;
    st = relaxed_descent(sm, target, &bad, top, info, err);
    if (st != CF_OK)
        return st;
    bool top_ok = exact; /* n - 4's relaxation kept the bounds */
    /* every n0 <= bad is bad; exact solves between bad and top */
    int k = bad + 1;
    for (int stride = 1; k < top; stride *= 2) {
        st = try_n0(sm, k, target, &good, info, err);
        if (st != CF_OK)
            return st;
        if (good) {
            top = k;
            top_ok = true;
            break;
        }
        bad = k; /* up by 1, 1, 2, 4, ...: the answer is usually near */
        k = bad + stride < top ? bad + stride : top;
    }
    while (top - bad > 1) {
        int mid = bad + (top - bad) / 2;
        st = try_n0(sm, mid, target, &good, info, err);
        if (st != CF_OK)
            return st;
        if (good) {
            top = mid;
            top_ok = true;
        } else {
            bad = mid;
        }
    }
    if (!top_ok) {
        st = try_n0(sm, top, target, &good, info, err);
        if (st != CF_OK)
            return st;
        if (!good) {
            sm->n0 = 0;
            return CF_OK;
        }
    }
    sm->n0 = top;
    return CF_OK;
}
