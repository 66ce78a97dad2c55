/*
 * stress_check.c - one checked run (stress_check.h): run_recipe_observed
 * with an observer that checks each step as it finishes and records which
 * points any step moved; then the error class, the caller-frame result
 * (every point no step moved bit-identical to the input, all finite) and
 * the result read back as input by the api's own validation.
 */
#include "stress_check_int.h"

#include "api/run.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *const promise_names[STRESS_P_COUNT] = {
    "error",    "untouched",    "jump_bound", "knot_rows", "epsilon",
    "le_order", "valid_result", "n0_minimal", "setup"};

const char *
stress_promise_name(enum stress_promise p)
{
    return (int)p >= 0 && p < STRESS_P_COUNT ? promise_names[p] : "unknown";
}

const char *
stress_outcome_name(enum cf_outcome o)
{
    static const char *const names[] = {"reached", "epsilon_too_large",
                                        "epsilon_too_small", "no_free_point",
                                        "search_limit", "accuracy_limit"};
    return (int)o >= 0 && (int)o < STRESS_OUTCOMES ? names[o] : "unknown";
}

void
stress_violate(struct stress_report *rep, enum stress_promise p, int k,
               const char *fmt, ...)
{
    rep->violated |= 1u << p;
    if (rep->n_violations == STRESS_MAX_VIOLATIONS) {
        rep->more++;
        return;
    }
    struct stress_violation *v = &rep->v[rep->n_violations++];
    v->promise = p;
    v->step = k;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(v->msg, sizeof v->msg, fmt, ap);
    va_end(ap);
}

/* Observer state: the report and which normalized points moved. */
struct watch {
    struct stress_report *rep; /* filled as steps finish */
    unsigned char *moved[2];   /* upper, lower; allocated at step 1 */
    int n[2];                  /* their sizes */
};

static void
mark_moved(struct watch *w, const struct cf_airfoil *b,
           const struct cf_airfoil *a)
{
    const double *bx[2] = {b->xu, b->xl}, *by[2] = {b->yu, b->yl};
    const double *ax[2] = {a->xu, a->xl}, *ay[2] = {a->yu, a->yl};
    for (int s = 0; s < 2; s++)
        for (int i = 0; w->moved[s] && i < w->n[s]; i++)
            if (memcmp(&bx[s][i], &ax[s][i], sizeof(double)) ||
                memcmp(&by[s][i], &ay[s][i], sizeof(double)))
                w->moved[s][i] = 1;
}

/* x strictly increasing and every value finite on both surfaces. */
static void
check_order(const struct cf_airfoil *a, int k, struct stress_report *rep)
{
    const double *xs[2] = {a->xu, a->xl}, *ys[2] = {a->yu, a->yl};
    int ns[2] = {a->n_upper, a->n_lower};
    for (int s = 0; s < 2; s++) {
        for (int i = 0; i < ns[s]; i++) {
            if (!isfinite(xs[s][i]) || !isfinite(ys[s][i])) {
                stress_violate(rep, STRESS_P_ERROR, k,
                               "%s point %d is not finite",
                               s ? "lower" : "upper", i + 1);
                break;
            }
            if (i > 0 && !(xs[s][i] > xs[s][i - 1])) {
                stress_violate(rep, STRESS_P_LE_ORDER, k,
                               "%s x not increasing at point %d (%.17g "
                               "after %.17g)",
                               s ? "lower" : "upper", i + 1, xs[s][i],
                               xs[s][i - 1]);
                break;
            }
        }
    }
}

static void
on_step(void *ctx, int k, const struct recipe_step *step,
        const struct cf_airfoil *before, const struct cf_airfoil *after,
        const struct cf_step_info *info)
{
    struct watch *w = ctx;
    struct stress_report *rep = w->rep;
    if (!w->moved[0] && !w->moved[1]) {
        w->n[0] = before->n_upper;
        w->n[1] = before->n_lower;
        w->moved[0] = calloc((size_t)w->n[0] + 1, 1);
        w->moved[1] = calloc((size_t)w->n[1] + 1, 1);
    }
    mark_moved(w, before, after);
    struct stress_step_stat *st = &rep->step[k];
    memset(st, 0, sizeof *st);
    st->surface = step->surface;
    st->n = info->n;
    st->outcome = info->outcome;
    st->n0 = info->n0;
    st->epsilon_achieved = info->epsilon_achieved;
    st->max_abs_change = info->max_abs_change;
    st->rho = info->rho;
    st->elapsed_ms = info->elapsed_ms;
    st->factorizations = info->factorizations;
    st->qp_solves = info->qp_solves;
    rep->n_steps = k + 1;
    if (!isfinite(info->epsilon_achieved) || !isfinite(info->max_abs_change))
        stress_violate(rep, STRESS_P_ERROR, k,
                       "non-finite diagnostics (epsilon_achieved %g)",
                       info->epsilon_achieved);
    if (step->surface == RECIPE_LE)
        stress_check_le(step, k, before, after, info, st, rep);
    else
        stress_check_surface(step, k, before, after, info, st, rep);
    check_order(after, k, rep);
}

/* The input contour (reverse(upper) + lower, lower[0] left out when it
 * equals upper[0]) as point pointers, as normalization builds it. */
static int
contour(const double *ux, const double *uy, int nu, const double *lx,
        const double *ly, int nl, const double **cx, const double **cy)
{
    int m = 0;
    for (int i = nu - 1; i >= 0; i--, m++) {
        cx[m] = &ux[i];
        cy[m] = &uy[i];
    }
    int from = nl > 0 && lx[0] == ux[0] && ly[0] == uy[0] ? 1 : 0;
    for (int i = from; i < nl; i++, m++) {
        cx[m] = &lx[i];
        cy[m] = &ly[i];
    }
    return m;
}

/* Every point no step moved is bit-identical to the input point it came
 * from (same position on the contour when no duplicate was removed). */
static void
check_caller_frame(const struct airfoil_io_data *af, const struct run_result *r,
                   const struct watch *w, struct stress_report *rep)
{
    int cap = (int)(af->upper.n + af->lower.n) + r->caller_upper.n +
              r->caller_lower.n;
    const double **p = malloc(sizeof(double *) * 4 * (size_t)cap);
    if (!p)
        return;
    const double **ix = p, **iy = p + cap, **ox = p + 2 * cap,
                 **oy = p + 3 * cap;
    int ni = contour(af->upper.x, af->upper.y, (int)af->upper.n, af->lower.x,
                     af->lower.y, (int)af->lower.n, ix, iy);
    int nu = r->caller_upper.n;
    int no =
        contour(r->caller_upper.x, r->caller_upper.y, nu, r->caller_lower.x,
                r->caller_lower.y, r->caller_lower.n, ox, oy);
    int bad = 0, first = -1;
    for (int m = 0; m < no; m++)
        if (!isfinite(*ox[m]) || !isfinite(*oy[m])) {
            stress_violate(rep, STRESS_P_ERROR, -1,
                           "result point %d is not finite", m + 1);
            break;
        }
    if (ni == no && r->removed_duplicates == 0) {
        for (int m = 0; m < no; m++) {
            int i = nu - 1 - m; /* upper index, or lower index -i */
            bool moved = i >= 0 ? (w->moved[0] && w->moved[0][i]) ||
                                      (i == 0 && w->moved[1] && w->moved[1][0])
                                : w->moved[1] && w->moved[1][-i];
            if (!moved && (memcmp(ix[m], ox[m], sizeof(double)) ||
                           memcmp(iy[m], oy[m], sizeof(double)))) {
                bad++;
                first = first < 0 ? m : first;
            }
        }
    } else if (r->removed_duplicates == 0) {
        stress_violate(rep, STRESS_P_UNTOUCHED, -1,
                       "result contour has %d points, input %d", no, ni);
    }
    if (bad)
        stress_violate(rep, STRESS_P_UNTOUCHED, -1,
                       "%d unmoved point(s) not bit-identical to the input "
                       "in the caller's frame, first contour point %d",
                       bad, first + 1);
    free(p);
}

/* The result, read back as an input, is accepted and split the same. */
static void
check_valid(const struct run_result *r, struct stress_report *rep)
{
    struct airfoil_io_data back;
    airfoil_io_init(&back);
    back.upper = (struct airfoil_io_surface){
        r->caller_upper.x, r->caller_upper.y, NULL, (size_t)r->caller_upper.n};
    back.lower = (struct airfoil_io_surface){
        r->caller_lower.x, r->caller_lower.y, NULL, (size_t)r->caller_lower.n};
    struct recipe none;
    memset(&none, 0, sizeof none);
    struct run_result again;
    run_result_init(&again);
    struct cf_error err;
    cf_error_init(&err);
    if (run_recipe(&back, true, &none, &again, &err) != CF_OK)
        stress_violate(rep, STRESS_P_VALID, -1, "result rejected as input: %s",
                       err.msg);
    else if (again.in_upper.n != r->out_upper.n ||
             again.in_lower.n != r->out_lower.n)
        stress_violate(rep, STRESS_P_VALID, -1,
                       "result read back splits %d/%d instead of %d/%d "
                       "(the LE is no longer the LE)",
                       again.in_upper.n, again.in_lower.n, r->out_upper.n,
                       r->out_lower.n);
    run_result_clear(&again);
}

static double
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Classifies a failed run: a fixed n0 that conflicts with the fixed
 * points, or a segment that leaves no free point, makes the recipe
 * invalid for this geometry (method.md 2.4, 2.7); anything else breaks
 * promise 1. */
static void
classify_error(const struct recipe *recipe, struct stress_report *rep)
{
    int k = rep->n_steps; /* the step that failed */
    const struct recipe_step *st =
        k < recipe->n_steps ? &recipe->steps[k] : NULL;
    bool surf = st && st->surface != RECIPE_LE && st->method == RECIPE_CFACS;
    if (surf && ((st->surf.knot_reduction == CF_KNOTS_FIXED &&
                  strstr(rep->error, "conflicts with the fixed points")) ||
                 strstr(rep->error, ": no free point"))) {
        rep->recipe_invalid = true;
        return;
    }
    bool bad_input = rep->status == CF_EINVAL || rep->status == CF_EPARSE ||
                     rep->status == CF_ELIMIT;
    stress_violate(rep, STRESS_P_ERROR, k, "%s (exit %d, %s): %s",
                   bad_input ? "bad input on a valid case" : "internal error",
                   bad_input ? 2 : 3, cf_status_str(rep->status), rep->error);
}

bool
stress_check_run(const struct airfoil_io_data *af, bool normalize,
                 const struct recipe *recipe, struct stress_report *rep)
{
    memset(rep, 0, sizeof *rep);
    struct watch w = {rep, {NULL, NULL}, {0, 0}};
    struct run_observer obs = {on_step, NULL, &w};
    struct run_result r;
    run_result_init(&r);
    struct cf_error err;
    cf_error_init(&err);
    double t0 = now_ms();
    rep->status = run_recipe_observed(af, normalize, recipe, &obs, &r, &err);
    rep->wall_ms = now_ms() - t0;
    if (rep->status != CF_OK) {
        snprintf(rep->error, sizeof rep->error, "%s", err.msg);
        classify_error(recipe, rep);
    } else {
        check_caller_frame(af, &r, &w, rep);
        check_valid(&r, rep);
    }
    run_result_clear(&r);
    free(w.moved[0]);
    free(w.moved[1]);
    return rep->violated == 0;
}
