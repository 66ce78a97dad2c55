/*
 * goal_seek.c - the epsilon search of a goal-seeking surface step
 * (goal_seek.h).
 *
 * Design: a property "the result meets the target" of epsilon that is
 * mostly, but not strictly, monotone (more smoothing removes extrema as
 * a rule, yet one can reappear as the solution moves). A geometric scan
 * from the low end finds the first meeting point cheaply when the answer
 * is small, and its first bracket [fail, meet] is then bisected in log
 * epsilon, keeping the invariant "low fails, high meets", so the answer
 * is a meeting epsilon with a failing one just below it. Each evaluation
 * is one ordinary core step on the same workspace; the result of the
 * evaluation kept is copied out, so nothing is run twice.
 */
#include "goal_seek.h"

#include "core/curvature.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int
goal_monotone_extrema(const double *x, const double *y, int n,
                      enum cf_surface side, const struct recipe_target *t,
                      double *kappa)
{
    if (t->n_monotone == 0 || n < 3)
        return 0;
    cf_curvature_three_point(x, y, n, side, kappa);
    int total = 0;
    for (int k = 0; k < t->n_monotone; k++) {
        int from = -1, to = -1;
        for (int i = 1; i < n - 1; i++) {
            double xr = x[i] - x[0];
            if (xr >= t->monotone[k][0] && xr <= t->monotone[k][1]) {
                if (from < 0)
                    from = i;
                to = i;
            }
        }
        int e = 0;
        if (from >= 0 && to > from)
            cf_curvature_counts(kappa, from, to, &e, NULL);
        total += e;
    }
    return total;
}

/* The search's buffers and the evaluation kept so far. */
struct seek {
    cf_smoother *sm;                /* the workspace, borrowed */
    const struct cf_airfoil *af;    /* the airfoil, borrowed */
    struct cf_surface_settings s;   /* the step, epsilon varied */
    const struct recipe_target *t;  /* the target, borrowed */
    double *y_try;                  /* result of the evaluation run */
    double *kappa;                  /* curvature scratch */
    double *y_keep;                 /* result kept (caller's y_out) */
    struct cf_step_info info_try;   /* diagnostics of y_try */
    struct cf_step_info *info_keep; /* those of y_keep (caller's) */
    int n;                          /* points of the treated surface */
    struct goal_result *res;        /* the report being filled */
    double budget_ms;               /* the step's time limit, shared by
                                     * all evaluations (0: none) */
    double spent_ms;                /* wall time of those run */
};

/* Whether the step's time limit leaves room for another evaluation. */
static bool
has_time(const struct seek *k)
{
    return k->budget_ms <= 0.0 || k->spent_ms < k->budget_ms;
}

/* Excess over the target: extrema above the count plus monotone breaks
 * (0 exactly when the target is met). */
static long
excess(const struct recipe_target *t, const struct goal_eval *e)
{
    long over = t->max_extrema >= 0 && e->extrema > t->max_extrema
                    ? (long)e->extrema - t->max_extrema
                    : 0;
    return over + e->monotone_extrema;
}

/* One evaluation at eps, appended to the report. */
static enum cf_status
evaluate(struct seek *k, double eps, struct cf_error *err)
{
    k->s.epsilon = eps;
    if (k->budget_ms > 0.0)
        k->s.time_limit_ms = k->budget_ms - k->spent_ms;
    enum cf_status st =
        cf_smoother_surface(k->sm, k->af, &k->s, k->y_try, &k->info_try, err);
    if (st != CF_OK)
        return st;
    k->spent_ms += k->info_try.elapsed_ms;
    const double *x = k->s.surface == CF_UPPER ? k->af->xu : k->af->xl;
    struct goal_eval *e = &k->res->eval[k->res->n_evals++];
    e->epsilon = eps;
    e->outcome = k->info_try.outcome;
    e->epsilon_achieved = k->info_try.epsilon_achieved;
    e->extrema = k->info_try.extrema_after;
    e->monotone_extrema =
        goal_monotone_extrema(x, k->y_try, k->n, k->s.surface, k->t, k->kappa);
    e->meets = excess(k->t, e) == 0;
    return CF_OK;
}

/* Makes the last evaluation the one returned. */
static void
keep_last(struct seek *k)
{
    memcpy(k->y_keep, k->y_try, sizeof(double) * (size_t)k->n);
    *k->info_keep = k->info_try;
    k->res->chosen = k->res->n_evals - 1;
    k->res->epsilon = k->res->eval[k->res->chosen].epsilon;
    k->res->met = k->res->eval[k->res->chosen].meets;
}

/* The scan: returns the index of the first meeting point (-1: none) and
 * leaves the best evaluation kept. */
static enum cf_status
scan(struct seek *k, int *first_meet, struct cf_error *err)
{
    double lo = k->t->eps_min, hi = k->t->eps_max;
    double span = log(hi / lo);
    int m = (int)ceil(span / log(GOAL_SCAN_RATIO)) + 1;
    m = m < 2 ? 2 : m > GOAL_SCAN_MAX ? GOAL_SCAN_MAX : m;
    *first_meet = -1;
    for (int j = 0; j < m && has_time(k); j++) {
        double eps = j == m - 1 ? hi : lo * exp(span * j / (m - 1));
        enum cf_status st = evaluate(k, eps, err);
        if (st != CF_OK)
            return st;
        const struct goal_eval *e = &k->res->eval[k->res->n_evals - 1];
        if (k->res->n_evals == 1 ||
            excess(k->t, e) < excess(k->t, &k->res->eval[k->res->chosen]))
            keep_last(k);
        if (e->meets) {
            *first_meet = k->res->n_evals - 1;
            return CF_OK;
        }
        /* the bounds already stop the step short of eps: a larger
         * epsilon runs to the same result */
        if (e->outcome == CF_EPSILON_TOO_LARGE) {
            k->res->at_bounds = true;
            return CF_OK;
        }
    }
    return CF_OK;
}

enum cf_status
goal_seek_surface(cf_smoother *sm, const struct cf_airfoil *af,
                  const struct cf_surface_settings *s,
                  const struct recipe_target *t, double *y_out,
                  struct cf_step_info *info, struct goal_result *res,
                  struct cf_error *err)
{
    if (!sm || !af || !s || !t || !y_out || !info || !res)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    memset(res, 0, sizeof *res);
    if (!(t->eps_min > 0.0 && t->eps_min < t->eps_max && isfinite(t->eps_max)))
        return CF_ERROR(err, CF_EINVAL,
                        "search range [%g, %g] needs 0 < min < max", t->eps_min,
                        t->eps_max);
    int n = s->surface == CF_UPPER ? af->n_upper : af->n_lower;
    struct seek k = {sm,    af,  *s,   t, NULL, NULL,
                     y_out, {0}, info, n, res,  s->time_limit_ms,
                     0.0};
    size_t cells = (size_t)(n > 0 ? n : 1);
    k.y_try = malloc(sizeof(double) * cells);
    k.kappa = malloc(sizeof(double) * cells);
    enum cf_status st = CF_OK;
    int meet = -1;
    if (!k.y_try || !k.kappa)
        st = CF_ERROR(err, CF_ENOMEM, "cannot allocate the search (%d points)",
                      n);
    if (st == CF_OK)
        st = scan(&k, &meet, err);
    if (st == CF_OK && meet > 0) {
        /* bisection of [eval[meet - 1], eval[meet]] in log epsilon */
        double lo = res->eval[meet - 1].epsilon, hi = res->eval[meet].epsilon;
        for (int b = 0; b < GOAL_BISECT_STEPS && st == CF_OK && has_time(&k);
             b++) {
            double mid = sqrt(lo * hi);
            st = evaluate(&k, mid, err);
            if (st != CF_OK)
                break;
            if (res->eval[res->n_evals - 1].meets) {
                hi = mid;
                keep_last(&k);
            } else {
                lo = mid;
            }
        }
        res->bracket_low = lo;
    }
    free(k.y_try);
    free(k.kappa);
    return st;
}
