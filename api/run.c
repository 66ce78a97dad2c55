/*
 * run.c - recipe execution over one core workspace.
 *
 * The airfoil is normalized once (or checked to be in the method's frame
 * already), every step reads the geometry the previous one produced, and
 * the change flags record which points a step moved (bitwise compare).
 * The caller-frame result copies the input coordinates of every point
 * that never moved, through the normalization's source indexes, and maps
 * only moved points back with the inverse transform.
 */
#include "run.h"

#include "api/outcome.h"
#include "core/baseline.h"
#include "core/curvature.h"

#include <math.h>

#include <stdlib.h>
#include <string.h>

void
run_result_init(struct run_result *r)
{
    if (r)
        memset(r, 0, sizeof *r);
}

static void
surface_free(struct run_surface *s)
{
    free(s->x);
    free(s->y);
    s->x = s->y = NULL;
    s->n = 0;
}

void
run_result_clear(struct run_result *r)
{
    if (!r)
        return;
    surface_free(&r->in_upper);
    surface_free(&r->in_lower);
    surface_free(&r->out_upper);
    surface_free(&r->out_lower);
    surface_free(&r->caller_upper);
    surface_free(&r->caller_lower);
    free(r->changed_upper);
    free(r->changed_lower);
    free(r->goal);
    free(r->curv_upper.three_before); /* one block holds all curvature */
    run_result_init(r);
}

static enum cf_status
surface_alloc(struct run_surface *s, int n, struct cf_error *err)
{
    s->x = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    s->y = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    s->n = n;
    if (!s->x || !s->y)
        return CF_ERROR(err, CF_ENOMEM, "cannot allocate %d points", n);
    return CF_OK;
}

static enum cf_status
surface_copy(struct run_surface *dst, const double *x, const double *y, int n,
             struct cf_error *err)
{
    enum cf_status st = surface_alloc(dst, n, err);
    if (st != CF_OK)
        return st;
    memcpy(dst->x, x, sizeof(double) * (size_t)n);
    memcpy(dst->y, y, sizeof(double) * (size_t)n);
    return CF_OK;
}

/* Normalized input into r->in_*, with source indexes for the way back. */
struct frame {
    int *src_upper, *src_lower; /* input point of each normalized point */
};

static enum cf_status
normalize_input(const struct airfoil_io_data *af, struct run_result *r,
                struct frame *fr, struct cf_error *err)
{
    int nu = (int)af->upper.n, nl = (int)af->lower.n, cap = nu + nl;
    struct cf_normalize_result res;
    memset(&res, 0, sizeof res);
    res.capacity = cap;
    enum cf_status st = surface_alloc(&r->in_upper, cap, err);
    if (st == CF_OK)
        st = surface_alloc(&r->in_lower, cap, err);
    fr->src_upper = malloc(sizeof(int) * (size_t)cap);
    fr->src_lower = malloc(sizeof(int) * (size_t)cap);
    if (st == CF_OK && (!fr->src_upper || !fr->src_lower))
        st = CF_ERROR(err, CF_ENOMEM, "cannot allocate %d indexes", cap);
    if (st != CF_OK)
        return st;
    res.upper = (struct cf_normalize_surface){r->in_upper.x, r->in_upper.y,
                                              fr->src_upper, 0};
    res.lower = (struct cf_normalize_surface){r->in_lower.x, r->in_lower.y,
                                              fr->src_lower, 0};
    struct cf_normalize_input in = {nu, af->upper.x, af->upper.y,
                                    nl, af->lower.x, af->lower.y};
    st = cf_normalize_run(&in, &res, err);
    if (st != CF_OK)
        return st;
    r->in_upper.n = res.upper.n;
    r->in_lower.n = res.lower.n;
    r->transform = res.transform;
    r->normalized = true;
    r->removed_duplicates = res.removed_upper + res.removed_lower;
    if (r->removed_duplicates > 0)
        r->warnings |= RUN_WARN_DUPLICATES;
    if (res.transform.rotated)
        r->warnings |= RUN_WARN_ROTATED;
    return CF_OK;
}

/* normalize: false: the surfaces as given, which must share (0, 0). */
static enum cf_status
take_input_as_is(const struct airfoil_io_data *af, struct run_result *r,
                 struct cf_error *err)
{
    const struct airfoil_io_surface *u = &af->upper, *l = &af->lower;
    if (u->n < 1 || l->n < 1 || u->x[0] != 0.0 || u->y[0] != 0.0 ||
        l->x[0] != 0.0 || l->y[0] != 0.0)
        return CF_ERROR(err, CF_EINVAL,
                        "without normalization both surfaces must start at "
                        "the LE point (0, 0)");
    enum cf_status st =
        cf_airfoil_check_surface(u->x, u->y, (int)u->n, "upper", err);
    if (st == CF_OK)
        st = cf_airfoil_check_surface(l->x, l->y, (int)l->n, "lower", err);
    if (st == CF_OK)
        st = surface_copy(&r->in_upper, u->x, u->y, (int)u->n, err);
    if (st == CF_OK)
        st = surface_copy(&r->in_lower, l->x, l->y, (int)l->n, err);
    return st;
}

/* y of a surface at x by linear interpolation (x within its range). */
static double
surface_at(const struct run_surface *s, double x)
{
    int lo = 0, hi = s->n - 1;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (s->x[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    double w = (x - s->x[lo]) / (s->x[hi] - s->x[lo]);
    return s->y[lo] + w * (s->y[hi] - s->y[lo]);
}

/* Whether the TE is closed: the two surfaces end at points at most
 * RUN_TE_NOISE_DEPTH apart (chord units). */
static bool
te_is_closed(const struct run_surface *u, const struct run_surface *l)
{
    return hypot(u->x[u->n - 1] - l->x[l->n - 1],
                 u->y[u->n - 1] - l->y[l->n - 1]) <= RUN_TE_NOISE_DEPTH;
}

/* Rejects surfaces that cross: the upper one below the lower one at an
 * interior point of either (linear interpolation of the other). Next to
 * a closed TE, a crossing within the last RUN_TE_NOISE_POINTS points of
 * a surface by at most RUN_TE_NOISE_DEPTH is the rounding of real data
 * meeting at the TE: it is recorded (the deepest one) with a warning
 * instead. */
static enum cf_status
check_not_crossed(struct run_result *r, struct cf_error *err)
{
    const struct run_surface *u = &r->in_upper, *l = &r->in_lower;
    double x_end =
        u->x[u->n - 1] < l->x[l->n - 1] ? u->x[u->n - 1] : l->x[l->n - 1];
    double tol = 1e-12 * (x_end > 0.0 ? x_end : 1.0);
    bool closed = te_is_closed(u, l);
    for (int k = 0; k < 2; k++) {
        const struct run_surface *s = k ? l : u, *o = k ? u : l;
        for (int i = 1; i < s->n && s->x[i] < x_end; i++) {
            double other = surface_at(o, s->x[i]);
            double t = k ? other - s->y[i] : s->y[i] - other;
            if (!(t < -tol))
                continue;
            if (closed && i >= s->n - RUN_TE_NOISE_POINTS &&
                -t <= RUN_TE_NOISE_DEPTH) {
                if (-t > r->te_cross_depth) {
                    r->te_cross_depth = -t;
                    r->te_cross_x = s->x[i];
                    r->te_cross_point = i + 1;
                    r->te_cross_lower = k == 1;
                }
                r->warnings |= RUN_WARN_TE_CROSSING;
                continue;
            }
            return CF_ERROR(err, CF_EINVAL,
                            "the surfaces cross: the upper surface lies "
                            "below the lower one at x = %.6g (%s point "
                            "%d)",
                            s->x[i], k ? "lower" : "upper", i + 1);
        }
    }
    return CF_OK;
}

/* Refuses input whose points all share one x: it has no chord to
 * normalize by (named as such, before normalization would report the
 * consequence, x not increasing). */
static enum cf_status
check_chord(const struct airfoil_io_data *af, struct cf_error *err)
{
    const struct airfoil_io_surface *s[2] = {&af->upper, &af->lower};
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int k = 0; k < 2; k++)
        for (size_t i = 0; i < s[k]->n; i++) {
            lo = fmin(lo, s[k]->x[i]);
            hi = fmax(hi, s[k]->x[i]);
        }
    if (isfinite(lo) && hi == lo)
        return CF_ERROR(err, CF_EINVAL,
                        "zero chord: every point has x = %.6g, so the "
                        "coordinates span no chord",
                        lo);
    return CF_OK;
}

/* Marks points whose coordinates differ bitwise from before. */
static void
mark_changed(const double *before, const double *after, int n,
             unsigned char *changed)
{
    for (int i = 0; i < n; i++)
        if (memcmp(&before[i], &after[i], sizeof(double)) != 0)
            changed[i] = 1;
}

/* Index of the point of s nearest chord position xs (x - x_0), the
 * first of equals: the rule the core maps segment ends with. */
static int
nearest_index(const struct run_surface *s, double xs)
{
    int best = 0;
    double bd = fabs(xs); /* point 0 is at chord position 0 */
    for (int i = 1; i < s->n; i++) {
        double d = fabs(s->x[i] - s->x[0] - xs);
        if (d < bd) {
            bd = d;
            best = i;
        }
    }
    return best;
}

/* A segment that maps to no free point of s (its ends the same or
 * neighbouring points): an outcome, no_free_point, with the surface
 * kept, filled into info. False when the step can run. */
static bool
no_free_point(const struct run_surface *s, const struct recipe_step *step,
              struct cf_step_info *info)
{
    double a = step->surf.x_start, b = step->surf.x_end,
           eps = step->surf.epsilon;
    if (step->method == RECIPE_SMOOTHING_SPLINE) {
        a = step->spline.x_start, b = step->spline.x_end;
        eps = step->spline.epsilon;
    } else if (step->method == RECIPE_CDISC) {
        a = step->cdisc.x_start, b = step->cdisc.x_end;
        eps = step->cdisc.epsilon;
    }
    int n1 = a <= 0.0 ? 1 : nearest_index(s, a) + 1;
    int n2 = b >= 1.0 ? s->n : nearest_index(s, b) + 1;
    if (n1 < n2 - 1)
        return false;
    memset(info, 0, sizeof *info);
    info->outcome = CF_NO_FREE_POINT;
    info->n = s->n;
    info->n1 = n1;
    info->n2 = n2;
    info->epsilon_target = eps;
    return true;
}

/* One upper or lower step by its method into y_out; a CFACS step with a
 * target searches its epsilon (goal). */
static enum cf_status
surface_step(cf_smoother *sm, const struct cf_airfoil *af,
             const struct recipe_step *step, double caller_slope, double *y_out,
             struct cf_step_info *info, struct cf_cdisc_info *cinfo,
             struct goal_result *goal, struct cf_error *err)
{
    memset(cinfo, 0, sizeof *cinfo);
    switch (step->method) {
    case RECIPE_CFACS: {
        struct cf_surface_settings surf = step->surf;
        surf.caller_slope = caller_slope;
        if (step->has_target && goal)
            return goal_seek_surface(sm, af, &surf, &step->target, y_out, info,
                                     goal, err);
        return cf_smoother_surface(sm, af, &surf, y_out, info, err);
    }
    case RECIPE_SMOOTHING_SPLINE:
        return cf_smoother_smoothing_spline(sm, af, &step->spline, y_out, info,
                                            err);
    case RECIPE_CDISC:
        return cf_smoother_cdisc(sm, af, &step->cdisc, y_out, info, cinfo, err);
    }
    return CF_ERROR(err, CF_EINVAL, "unknown method %d", (int)step->method);
}

/* What one step runs on and writes to. */
struct exec {
    cf_smoother *sm;             /* the run's workspace */
    const struct cf_airfoil *af; /* the geometry the step receives */
    double slope;                /* the caller frame's slope */
    double *tmp_u, *tmp_l;       /* LE: new x of both surfaces; upper
                                    * or lower: new y in its own one */
    struct cf_step_info *info;   /* the step's diagnostics */
    struct cf_cdisc_info *cinfo; /* CDISC's (cleared otherwise) */
    struct goal_result *goal;    /* a target's search, NULL: none */
};

/* The epsilon a step was given (for a limit, the limit). */
static double
step_epsilon(const struct recipe_step *step)
{
    if (step->surface == RECIPE_LE)
        return step->le.epsilon;
    if (step->method == RECIPE_SMOOTHING_SPLINE)
        return step->spline.epsilon;
    if (step->method == RECIPE_CDISC)
        return step->cdisc.epsilon;
    return step->surf.epsilon;
}

static void
set_step_epsilon(struct recipe_step *step, double eps)
{
    if (step->surface == RECIPE_LE)
        step->le.epsilon = eps;
    else if (step->method == RECIPE_SMOOTHING_SPLINE)
        step->spline.epsilon = eps;
    else if (step->method == RECIPE_CDISC)
        step->cdisc.epsilon = eps;
    else
        step->surf.epsilon = eps;
}

/* Runs one step (LE section or surface, by its method; a segment
 * without a free point is the outcome no_free_point) into x's buffers. */
static enum cf_status
exec_step(struct exec *x, const struct recipe_step *step,
          const struct run_surface *u, const struct run_surface *l,
          struct cf_error *err)
{
    if (step->surface == RECIPE_LE) {
        /* the caller's frame, where the result is read back, must keep
         * the LE foremost too */
        struct cf_le_settings le = step->le;
        le.caller_slope = x->slope;
        memset(x->cinfo, 0, sizeof *x->cinfo);
        return cf_smoother_le(x->sm, x->af, &le, x->tmp_u, x->tmp_l, x->info,
                              err);
    }
    bool upper = step->surface == RECIPE_UPPER;
    const struct run_surface *s = upper ? u : l;
    double *tmp = upper ? x->tmp_u : x->tmp_l;
    if (no_free_point(s, step, x->info)) {
        memset(x->cinfo, 0, sizeof *x->cinfo);
        memcpy(tmp, s->y, sizeof(double) * (size_t)s->n);
        return CF_OK;
    }
    return surface_step(x->sm, x->af, step, x->slope, tmp, x->info, x->cinfo,
                        x->goal, err);
}

/* A step's wall-time budget (ms; 0: none; CDISC has none). */
static double
step_time_limit(const struct recipe_step *step)
{
    if (step->surface == RECIPE_LE)
        return step->le.time_limit_ms;
    if (step->method == RECIPE_SMOOTHING_SPLINE)
        return step->spline.time_limit_ms;
    if (step->method == RECIPE_CDISC)
        return 0.0;
    return step->surf.time_limit_ms;
}

static void
set_step_time_limit(struct recipe_step *step, double ms)
{
    if (step->surface == RECIPE_LE)
        step->le.time_limit_ms = ms;
    else if (step->method == RECIPE_SMOOTHING_SPLINE)
        step->spline.time_limit_ms = ms;
    else if (step->method == RECIPE_CFACS)
        step->surf.time_limit_ms = ms;
}

/* The first run of a limit step, kept while it runs again. */
struct first_run {
    double *u, *l;              /* its output buffers (copies) */
    struct cf_step_info info;   /* its diagnostics */
    struct cf_cdisc_info cinfo; /* CDISC's */
};

/* An upper-limit step whose E ended above the limit runs again at the
 * RUN_LIMIT_BACKOFF fractions of it (sharing the step's time limit, if
 * any) and keeps the first result within the limit; when none is, the
 * first run's result and figures are given back. Allocates copies of
 * the step's output for the call. */
static enum cf_status
keep_within_limit(struct exec *x, const struct recipe_step *step,
                  const struct run_surface *u, const struct run_surface *l,
                  int *retries, struct cf_error *err)
{
    static const double backoff[RUN_LIMIT_RETRIES] = RUN_LIMIT_BACKOFF;
    double limit = step_epsilon(step);
    double budget = step_time_limit(step), spent = x->info->elapsed_ms;
    *retries = 0;
    if (outcome_is_met(RECIPE_EPS_LIMIT, x->info, NULL, limit, false) ||
        (budget > 0.0 && spent >= budget))
        return CF_OK;
    struct first_run f = {malloc(sizeof(double) * (size_t)u->n),
                          malloc(sizeof(double) * (size_t)l->n), *x->info,
                          *x->cinfo};
    enum cf_status st = CF_OK;
    if (!f.u || !f.l)
        st = CF_ERROR(err, CF_ENOMEM, "cannot allocate the limit's retries");
    if (st == CF_OK) {
        memcpy(f.u, x->tmp_u, sizeof(double) * (size_t)u->n);
        memcpy(f.l, x->tmp_l, sizeof(double) * (size_t)l->n);
    }
    struct recipe_step again = *step;
    bool kept = false;
    for (int j = 0; st == CF_OK && !kept && j < RUN_LIMIT_RETRIES; j++) {
        if (budget > 0.0 && spent >= budget)
            break;
        set_step_epsilon(&again, backoff[j] * limit);
        set_step_time_limit(&again, budget > 0.0 ? budget - spent : 0.0);
        (*retries)++;
        st = exec_step(x, &again, u, l, err);
        spent += st == CF_OK ? x->info->elapsed_ms : 0.0;
        kept = st == CF_OK &&
               outcome_is_met(RECIPE_EPS_LIMIT, x->info, NULL, limit, false);
    }
    if (st == CF_OK && !kept) {
        memcpy(x->tmp_u, f.u, sizeof(double) * (size_t)u->n);
        memcpy(x->tmp_l, f.l, sizeof(double) * (size_t)l->n);
        *x->info = f.info;
        *x->cinfo = f.cinfo;
    }
    free(f.u);
    free(f.l);
    return st;
}

static enum cf_status
run_steps(const struct recipe *recipe, const struct run_observer *obs,
          struct run_result *r, struct cf_error *err)
{
    struct run_surface *u = &r->out_upper, *l = &r->out_lower;
    int size = u->n + l->n;
    cf_smoother *sm = cf_smoother_create(size > 5 ? size : 5, err);
    double *tmp_u = malloc(sizeof(double) * (size_t)u->n);
    double *tmp_l = malloc(sizeof(double) * (size_t)l->n);
    enum cf_status st = CF_OK;
    if (!sm || !tmp_u || !tmp_l)
        st = sm ? CF_ERROR(err, CF_ENOMEM, "cannot allocate the run")
                : (err ? err->code : CF_ENOMEM);
    r->all_reached = true;
    r->all_met = true;
    bool goals = false;
    for (int k = 0; k < recipe->n_steps; k++)
        goals = goals || recipe->steps[k].has_target;
    if (st == CF_OK && goals) {
        r->goal = calloc((size_t)recipe->n_steps, sizeof *r->goal);
        if (!r->goal)
            st = CF_ERROR(err, CF_ENOMEM, "cannot allocate the searches");
    }
    /* the caller's frame, where the result is read back, is the normalized
     * one rotated: its slope goes to every CFACS step (core/smoother.h) */
    double slope = r->transform.rotated && r->transform.axis_x > 0.0
                       ? r->transform.axis_y / r->transform.axis_x
                       : 0.0;
    for (int k = 0; st == CF_OK && k < recipe->n_steps; k++) {
        const struct recipe_step *step = &recipe->steps[k];
        struct recipe_step bounded;
        if (obs && obs->budget) {
            double ms = obs->budget(obs->ctx, k);
            if (!(ms > 0.0)) {
                st = CF_ERROR(err, CF_ELIMIT,
                              "the run's time budget ended before step %d",
                              k + 1);
                break;
            }
            bounded = *step;
            recipe_step_set_time_limit(&bounded, ms);
            step = &bounded;
        }
        struct cf_airfoil af = {u->n, u->x, u->y, l->n, l->x, l->y};
        struct cf_step_info *info = &r->step[k];
        struct exec x = {
            sm,    &af,  slope,        tmp_u,
            tmp_l, info, &r->cdisc[k], r->goal ? &r->goal[k] : NULL};
        r->step_surface[k] = step->surface;
        r->step_method[k] = step->method;
        r->step_eps_kind[k] = step->eps_kind;
        r->step_given[k] = step_epsilon(step);
        st = exec_step(&x, step, u, l, err);
        if (st == CF_OK && step->eps_kind == RECIPE_EPS_LIMIT)
            st = keep_within_limit(&x, step, u, l, &r->step_retries[k], err);
        if (st != CF_OK)
            break;
        if (obs && obs->step_done) {
            struct cf_airfoil out = af;
            if (step->surface == RECIPE_LE) {
                out.xu = tmp_u;
                out.xl = tmp_l;
            } else if (step->surface == RECIPE_UPPER) {
                out.yu = tmp_u;
            } else {
                out.yl = tmp_l;
            }
            obs->step_done(obs->ctx, k, step, &af, &out, info);
        }
        if (step->surface == RECIPE_LE) {
            mark_changed(u->x, tmp_u, u->n, r->changed_upper);
            mark_changed(l->x, tmp_l, l->n, r->changed_lower);
            memcpy(u->x, tmp_u, sizeof(double) * (size_t)u->n);
            memcpy(l->x, tmp_l, sizeof(double) * (size_t)l->n);
        } else {
            bool upper = step->surface == RECIPE_UPPER;
            struct run_surface *s = upper ? u : l;
            double *tmp = upper ? tmp_u : tmp_l;
            mark_changed(s->y, tmp, s->n,
                         upper ? r->changed_upper : r->changed_lower);
            memcpy(s->y, tmp, sizeof(double) * (size_t)s->n);
        }
        r->n_steps = k + 1;
        r->step_met[k] =
            outcome_is_met(step->eps_kind, info, x.goal, r->step_given[k],
                           step->has_target && step->target.accept_bounds);
        if (!info->reached)
            r->all_reached = false;
        if (!r->step_met[k])
            r->all_met = false;
    }
    if (st != CF_OK && err && r->n_steps < recipe->n_steps) {
        char msg[CF_ERROR_MSG_SIZE];
        memcpy(msg, err->msg, sizeof msg);
        CF_ERROR(err, st, "step %d: %.200s", r->n_steps + 1, msg);
    }
    free(tmp_u);
    free(tmp_l);
    cf_smoother_destroy(sm);
    return st;
}

/* The result in the caller's frame: untouched points copied from the
 * input, moved points mapped back. */
static enum cf_status
to_caller_frame(const struct airfoil_io_data *af, struct run_result *r,
                const struct frame *fr, struct cf_error *err)
{
    const struct run_surface *outs[2] = {&r->out_upper, &r->out_lower};
    struct run_surface *dst[2] = {&r->caller_upper, &r->caller_lower};
    const unsigned char *chg[2] = {r->changed_upper, r->changed_lower};
    const int *src[2] = {fr->src_upper, fr->src_lower};
    int nu_in = (int)af->upper.n;
    for (int k = 0; k < 2; k++) {
        enum cf_status st = surface_alloc(dst[k], outs[k]->n, err);
        if (st != CF_OK)
            return st;
        for (int i = 0; i < outs[k]->n; i++) {
            if (!r->normalized) {
                dst[k]->x[i] = outs[k]->x[i];
                dst[k]->y[i] = outs[k]->y[i];
            } else if (!chg[k][i]) {
                int s = src[k][i];
                const struct airfoil_io_surface *in =
                    s < nu_in ? &af->upper : &af->lower;
                int j = s < nu_in ? s : s - nu_in;
                dst[k]->x[i] = in->x[j];
                dst[k]->y[i] = in->y[j];
            } else {
                cf_normalize_inverse(&r->transform, outs[k]->x[i],
                                     outs[k]->y[i], &dst[k]->x[i],
                                     &dst[k]->y[i]);
            }
        }
    }
    return CF_OK;
}

/* Three-point and analytic curvature of one surface into out (n). */
static enum cf_status
surface_curvature(cf_smoother *sm, const struct run_surface *s,
                  enum cf_surface side, double le_kappa, double *three,
                  double *analytic, struct cf_error *err)
{
    cf_curvature_three_point(s->x, s->y, s->n, side, three);
    three[0] = le_kappa;
    three[s->n - 1] = NAN;
    for (int i = 0; i < s->n; i++)
        analytic[i] = NAN;
    /* an LE step can leave x non-increasing next to the LE on clustered
     * grids; there is then no y = f(t) representation to differentiate */
    if (cf_airfoil_check_surface(s->x, s->y, s->n, "surface", NULL) != CF_OK)
        return CF_OK;
    enum cf_status st = cf_smoother_analytic_curvature(
        sm, s->x, s->y, s->n, side, 0.0, analytic, NULL, err);
    analytic[0] = NAN;
    return st;
}

/* Curvature arrays, summaries and the largest change of a finished run. */
static enum cf_status
analyze(struct run_result *r, struct cf_error *err)
{
    int nu = r->in_upper.n, nl = r->in_lower.n;
    int nmax = nu > nl ? nu : nl;
    double *blk = malloc(sizeof(double) * 4 * (size_t)(nu + nl));
    cf_smoother *sm = cf_smoother_create(nmax > 5 ? nmax : 5, err);
    if (!blk || !sm) {
        free(blk);
        cf_smoother_destroy(sm);
        return err && err->code != CF_OK
                   ? err->code
                   : CF_ERROR(err, CF_ENOMEM, "no memory for the analysis");
    }
    struct run_curvature *cu = &r->curv_upper, *cl = &r->curv_lower;
    cu->three_before = blk; /* owns the block */
    cu->three_after = blk + nu;
    cu->analytic_before = blk + 2 * nu;
    cu->analytic_after = blk + 3 * nu;
    cl->three_before = blk + 4 * nu;
    cl->three_after = cl->three_before + nl;
    cl->analytic_before = cl->three_before + 2 * nl;
    cl->analytic_after = cl->three_before + 3 * nl;
    struct cf_airfoil before = {nu, r->in_upper.x, r->in_upper.y,
                                nl, r->in_lower.x, r->in_lower.y};
    struct cf_airfoil after = {r->out_upper.n, r->out_upper.x, r->out_upper.y,
                               r->out_lower.n, r->out_lower.x, r->out_lower.y};
    double le0 = cf_curvature_le(&before), le1 = cf_curvature_le(&after);
    enum cf_status st =
        surface_curvature(sm, &r->in_upper, CF_UPPER, le0, cu->three_before,
                          cu->analytic_before, err);
    if (st == CF_OK)
        st = surface_curvature(sm, &r->out_upper, CF_UPPER, le1,
                               cu->three_after, cu->analytic_after, err);
    if (st == CF_OK)
        st = surface_curvature(sm, &r->in_lower, CF_LOWER, le0,
                               cl->three_before, cl->analytic_before, err);
    if (st == CF_OK)
        st = surface_curvature(sm, &r->out_lower, CF_LOWER, le1,
                               cl->three_after, cl->analytic_after, err);
    cf_smoother_destroy(sm);
    if (st == CF_OK)
        st = summary_compute(&before, &r->summary_before, err);
    if (st == CF_OK &&
        (cf_airfoil_check_surface(after.xu, after.yu, after.n_upper, "upper",
                                  NULL) != CF_OK ||
         cf_airfoil_check_surface(after.xl, after.yl, after.n_lower, "lower",
                                  NULL) != CF_OK)) {
        r->warnings |= RUN_WARN_NONMONOTONE;
        struct summary none = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
        r->summary_after = none;
    } else if (st == CF_OK) {
        st = summary_compute(&after, &r->summary_after, err);
    }
    r->max_change = 0.0;
    for (int i = 0; i < nu; i++)
        r->max_change =
            fmax(r->max_change, hypot(r->out_upper.x[i] - r->in_upper.x[i],
                                      r->out_upper.y[i] - r->in_upper.y[i]));
    for (int i = 0; i < nl; i++)
        r->max_change =
            fmax(r->max_change, hypot(r->out_lower.x[i] - r->in_lower.x[i],
                                      r->out_lower.y[i] - r->in_lower.y[i]));
    return st;
}

enum cf_status
run_recipe(const struct airfoil_io_data *af, bool normalize,
           const struct recipe *recipe, struct run_result *r,
           struct cf_error *err)
{
    return run_recipe_observed(af, normalize, recipe, NULL, r, err);
}

enum cf_status
run_recipe_observed(const struct airfoil_io_data *af, bool normalize,
                    const struct recipe *recipe, const struct run_observer *obs,
                    struct run_result *r, struct cf_error *err)
{
    if (!af || !recipe || !r)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    struct frame fr = {NULL, NULL};
    enum cf_status st = check_chord(af, err);
    if (st == CF_OK)
        st = normalize ? normalize_input(af, r, &fr, err)
                       : take_input_as_is(af, r, err);
    if (st == CF_OK)
        st = check_not_crossed(r, err);
    if (st == CF_OK)
        st = surface_copy(&r->out_upper, r->in_upper.x, r->in_upper.y,
                          r->in_upper.n, err);
    if (st == CF_OK)
        st = surface_copy(&r->out_lower, r->in_lower.x, r->in_lower.y,
                          r->in_lower.n, err);
    if (st == CF_OK) {
        r->changed_upper = calloc((size_t)r->out_upper.n + 1, 1);
        r->changed_lower = calloc((size_t)r->out_lower.n + 1, 1);
        if (!r->changed_upper || !r->changed_lower)
            st = CF_ERROR(err, CF_ENOMEM, "cannot allocate change flags");
    }
    if (st == CF_OK)
        st = run_steps(recipe, obs, r, err);
    if (st == CF_OK)
        st = to_caller_frame(af, r, &fr, err);
    if (st == CF_OK)
        st = analyze(r, err);
    free(fr.src_upper);
    free(fr.src_lower);
    if (st != CF_OK)
        run_result_clear(r);
    return st;
}
