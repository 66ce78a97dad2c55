/*
 * compare.c - runs one step description with every chosen method and
 * measures the results (compare.h); the document is written by
 * compare_doc.c.
 *
 * Each method runs as a one-step recipe through run_recipe, so it sees
 * exactly what a recipe step sees (normalization, the caller frame, the
 * curvature analysis) and the comparison cannot drift from what `cfacs
 * smooth` would do with the same step. The measures read only the run's
 * normalized input and output surfaces and their analytic curvature, the
 * same arrays for every method.
 */
#include "api/compare.h"

#include "core/curvature.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
compare_spec_default(struct compare_spec *s)
{
    struct cf_surface_settings cf;
    cf_surface_settings_default(&cf);
    memset(s, 0, sizeof *s);
    s->surface = RECIPE_UPPER;
    s->epsilon = 0.0;
    s->x_start = 0.0;
    s->x_end = 1.0;
    s->knot_reduction = cf.knot_reduction;
    s->lambda = 0.5;
    s->sweeps = COMPARE_CDISC_SWEEPS;
    s->param = CF_CDISC_PARAM_X;
    s->n_methods = RECIPE_N_METHODS;
    for (int k = 0; k < RECIPE_N_METHODS; k++)
        s->methods[k] = (enum recipe_method)k;
    s->time_limit_ms = 0.0;
    s->has_target = false;
    s->target.max_extrema = -1;
}

void
compare_step(const struct compare_spec *spec, enum recipe_method m,
             struct recipe_step *out)
{
    enum cf_surface sf = spec->surface == RECIPE_LOWER ? CF_LOWER : CF_UPPER;
    size_t st_bytes = sizeof spec->stations;
    memset(out, 0, sizeof *out);
    out->surface = spec->surface;
    out->method = m;
    if (m == RECIPE_SMOOTHING_SPLINE) {
        struct cf_smoothing_spline_settings *s = &out->spline;
        cf_smoothing_spline_settings_default(s);
        s->surface = sf;
        s->epsilon = spec->epsilon;
        s->x_start = spec->x_start;
        s->x_end = spec->x_end;
        s->n_stations = spec->n_stations;
        memcpy(s->stations, spec->stations, st_bytes);
        s->thickness_max = spec->thickness_max;
        s->hold_stations = true;
        s->time_limit_ms = spec->time_limit_ms;
    } else if (m == RECIPE_CDISC) {
        struct cf_cdisc_settings *s = &out->cdisc;
        cf_cdisc_settings_default(s);
        s->surface = sf;
        s->epsilon = spec->epsilon;
        s->x_start = spec->x_start;
        s->x_end = spec->x_end;
        s->lambda = spec->lambda;
        s->sweeps = spec->sweeps;
        s->param = spec->param;
        s->n_stations = spec->n_stations;
        memcpy(s->stations, spec->stations, st_bytes);
        s->thickness_max = spec->thickness_max;
        s->rescale_thickness = spec->n_stations > 0 || spec->thickness_max;
        s->time_limit_ms = spec->time_limit_ms;
    } else {
        struct cf_surface_settings *s = &out->surf;
        cf_surface_settings_default(s);
        s->surface = sf;
        s->epsilon = spec->epsilon;
        s->x_start = spec->x_start;
        s->x_end = spec->x_end;
        s->n_stations = spec->n_stations;
        memcpy(s->stations, spec->stations, st_bytes);
        s->thickness_max = spec->thickness_max;
        s->knot_reduction = spec->knot_reduction;
        s->n0 = spec->n0;
        s->time_limit_ms = spec->time_limit_ms;
    }
}

void
compare_result_init(struct compare_result *r)
{
    if (r)
        memset(r, 0, sizeof *r);
}

void
compare_result_clear(struct compare_result *r)
{
    if (!r)
        return;
    for (int k = 0; k < r->n_methods && r->m; k++)
        run_result_clear(&r->m[k].run);
    free(r->m);
    compare_result_init(r);
}

bool
compare_is_all_reached(const struct compare_result *r)
{
    for (int k = 0; k < r->n_methods; k++)
        if (!r->m[k].run.all_reached)
            return false;
    return true;
}

static enum cf_status
check_spec(const struct compare_spec *s, struct cf_error *err)
{
    if (s->surface != RECIPE_UPPER && s->surface != RECIPE_LOWER)
        return CF_ERROR(err, CF_EINVAL,
                        "a comparison treats the upper or the lower surface");
    if (s->n_methods < 1 || s->n_methods > RECIPE_N_METHODS)
        return CF_ERROR(err, CF_EINVAL, "%d methods (1 to %d)", s->n_methods,
                        RECIPE_N_METHODS);
    for (int k = 0; k < s->n_methods; k++) {
        if ((int)s->methods[k] < 0 || (int)s->methods[k] >= RECIPE_N_METHODS)
            return CF_ERROR(err, CF_EINVAL, "unknown method %d",
                            (int)s->methods[k]);
        for (int j = 0; j < k; j++)
            if (s->methods[j] == s->methods[k])
                return CF_ERROR(err, CF_EINVAL, "method %s listed twice",
                                recipe_method_name(s->methods[k]));
    }
    return CF_OK;
}

/* The treated surface of a run: input and output (normalized frame) and
 * their analytic curvature. */
struct treated {
    const struct run_surface *in, *out;
    const double *kb, *ka; /* curvature before and after */
};

static struct treated
treated_of(const struct run_result *r, enum recipe_surface s)
{
    bool up = s == RECIPE_UPPER;
    const struct run_curvature *c = up ? &r->curv_upper : &r->curv_lower;
    struct treated t = {up ? &r->in_upper : &r->in_lower,
                        up ? &r->out_upper : &r->out_lower, c->analytic_before,
                        c->analytic_after};
    return t;
}

/* Region of x: 0 LE, 1 midchord, 2 TE. */
static int
region_of(double x)
{
    return x < COMPARE_LE_END ? 0 : x < COMPARE_TE_START ? 1 : 2;
}

static void
measure_bias(const struct treated *t, struct compare_bias *bias)
{
    double sum[COMPARE_N_REGIONS] = {0}, sq[COMPARE_N_REGIONS] = {0};
    int cnt[COMPARE_N_REGIONS] = {0};
    for (int i = 1; i < t->in->n; i++) {
        double d = t->ka[i] - t->kb[i];
        if (!isfinite(d))
            continue;
        int g = region_of(t->in->x[i]);
        sum[g] += d;
        sq[g] += d * d;
        cnt[g]++;
    }
    for (int g = 0; g < COMPARE_N_REGIONS; g++) {
        bias[g].points = cnt[g];
        bias[g].mean_change = cnt[g] ? sum[g] / cnt[g] : NAN;
        bias[g].rms_change = cnt[g] ? sqrt(sq[g] / cnt[g]) : NAN;
    }
}

/* Total variation of kappa over the 1-based points from..to; NaN when a
 * value there is not finite. */
static double
variation(const double *kappa, int from, int to)
{
    double tv = 0.0;
    for (int i = from; i < to; i++)
        tv += fabs(kappa[i] - kappa[i - 1]);
    return tv;
}

/* The blending window of one end (see struct compare_blend). */
static void
measure_blend(const struct treated *t, int index, bool start,
              struct compare_blend *b)
{
    int n = t->in->n;
    memset(b, 0, sizeof *b);
    b->index = index;
    b->from = start ? index - 1 : index - 2;
    b->to = b->from + 3;
    b->x = index >= 1 && index <= n ? t->in->x[index - 1] : NAN;
    b->before = b->after = NAN;
    bool interior = start ? index > 1 : index < n;
    if (!interior || b->from < 2 || b->to > n)
        return;
    b->before = variation(t->kb, b->from, b->to);
    b->after = variation(t->ka, b->from, b->to);
    b->defined = isfinite(b->before) && isfinite(b->after);
}

static void
measure(struct compare_method *m, enum recipe_surface s)
{
    struct treated t = treated_of(&m->run, s);
    const struct cf_step_info *in = &m->run.step[0];
    int n = t.in->n;
    measure_bias(&t, m->bias);
    measure_blend(&t, in->n1, true, &m->blend[0]);
    measure_blend(&t, in->n2, false, &m->blend[1]);
    /* analytic curvature exists at the 0-based points 1 .. n-1 */
    cf_curvature_counts(t.kb, 1, n - 1, &m->extrema_before, NULL);
    cf_curvature_counts(t.ka, 1, n - 1, &m->extrema_after, NULL);
    int from = in->n1 - 1 > 1 ? in->n1 - 1 : 1;
    int to = in->n2 - 1 < n - 1 ? in->n2 - 1 : n - 1;
    cf_curvature_counts(t.kb, from, to, &m->segment_extrema_before, NULL);
    cf_curvature_counts(t.ka, from, to, &m->segment_extrema_after, NULL);
}

/* Runs method k of the comparison. */
static enum cf_status
run_method(const struct airfoil_io_data *af, bool normalize,
           struct compare_result *r, int k, struct recipe *scratch,
           struct cf_error *err)
{
    struct compare_method *m = &r->m[k];
    m->method = r->spec.methods[k];
    compare_step(&r->spec, m->method, &m->step);
    memset(scratch, 0, sizeof *scratch);
    scratch->n_steps = 1;
    scratch->steps[0] = m->step;
    enum cf_status st = run_recipe_observed(af, normalize, scratch,
                                            r->spec.bound, &m->run, err);
    if (st != CF_OK) {
        if (err) {
            char msg[CF_ERROR_MSG_SIZE];
            memcpy(msg, err->msg, sizeof msg);
            CF_ERROR(err, st, "%s: %.200s", recipe_method_name(m->method), msg);
        }
        return st;
    }
    measure(m, r->spec.surface);
    return CF_OK;
}

/* The target's search with CFACS (the recipe path, so the epsilon is
 * the one a recipe step with this target would choose); its chosen
 * epsilon becomes the comparison's. */
static enum cf_status
search_epsilon(const struct airfoil_io_data *af, bool normalize,
               struct compare_result *r, struct recipe *scratch,
               struct cf_error *err)
{
    struct run_result run;
    memset(scratch, 0, sizeof *scratch);
    scratch->n_steps = 1;
    compare_step(&r->spec, RECIPE_CFACS, &scratch->steps[0]);
    scratch->steps[0].has_target = true;
    scratch->steps[0].eps_kind = RECIPE_EPS_SEARCH;
    scratch->steps[0].target = r->spec.target;
    run_result_init(&run);
    enum cf_status st = run_recipe(af, normalize, scratch, &run, err);
    if (st == CF_OK && run.goal && run.goal[0].n_evals > 0) {
        r->has_goal = true;
        r->goal = run.goal[0];
        r->spec.epsilon = r->goal.epsilon;
    } else if (st == CF_OK) {
        /* the segment has no free point: nothing to search */
        r->spec.epsilon = r->spec.target.eps_max;
    }
    run_result_clear(&run);
    return st;
}

bool
compare_is_target_met(const struct compare_result *r)
{
    return !r->spec.has_target || (r->has_goal && r->goal.met);
}

enum cf_status
compare_run(const struct airfoil_io_data *af, bool normalize,
            const struct compare_spec *spec, struct compare_result *r,
            struct cf_error *err)
{
    if (!af || !spec || !r)
        return CF_ERROR(err, CF_EINVAL, "NULL argument");
    compare_result_init(r);
    enum cf_status st = check_spec(spec, err);
    if (st != CF_OK)
        return st;
    r->spec = *spec;
    r->m = calloc((size_t)spec->n_methods, sizeof *r->m);
    struct recipe *scratch = malloc(sizeof *scratch);
    if (!r->m || !scratch) {
        free(scratch);
        free(r->m);
        r->m = NULL;
        return CF_ERROR(err, CF_ENOMEM, "no memory for the comparison");
    }
    r->n_methods = spec->n_methods;
    if (spec->has_target)
        st = search_epsilon(af, normalize, r, scratch, err);
    for (int k = 0; k < r->n_methods && st == CF_OK; k++) {
        run_result_init(&r->m[k].run);
        st = run_method(af, normalize, r, k, scratch, err);
    }
    free(scratch);
    if (st != CF_OK)
        compare_result_clear(r);
    return st;
}
