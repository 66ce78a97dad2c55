/*
 * compare_doc.c - the comparison document (compare.h; schema
 * CompareDocument in openapi.yaml).
 *
 * Only formatting happens here: the runs and the measures come from
 * compare_run. Arrays are of the treated surface in the normalized frame
 * (x from 0 at the LE to 1), one entry per point, non-finite values as
 * null. Each method's "step" is the Step object of the result document,
 * written by document_write_step, so the two documents cannot disagree.
 */
#include "api/compare.h"

#include "api/document.h"
#include "api/jsonw.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The regions of the curvature bias, by index. */
static const struct {
    const char *name; /* as written */
    double from, to;  /* normalized x, [from, to) (the last includes 1) */
} regions[COMPARE_N_REGIONS] = {
    {"le", 0.0, COMPARE_LE_END},
    {"midchord", COMPARE_LE_END, COMPARE_TE_START},
    {"te", COMPARE_TE_START, 1.0},
};

static void
num(struct jsonw *w, const char *key, double v)
{
    jsonw_key(w, key);
    jsonw_number_or_null(w, v);
}

static void
integer(struct jsonw *w, const char *key, long long v)
{
    jsonw_key(w, key);
    jsonw_int(w, v);
}

static void
doubles(struct jsonw *w, const char *key, const double *v, int n)
{
    jsonw_key(w, key);
    jsonw_doubles_or_null(w, v, (size_t)n);
}

/* The step description, as a request's "step" reads it back. */
static void
write_spec(struct jsonw *w, const struct compare_spec *s)
{
    jsonw_key(w, "step");
    jsonw_begin_object(w);
    jsonw_key(w, "surface");
    jsonw_string(w, recipe_surface_name(s->surface));
    if (s->has_target) {
        /* the request's search, which reads back to the same one; the
         * epsilon it chose is in "search" */
        jsonw_key(w, "epsilon");
        jsonw_begin_object(w);
        num(w, "min", s->target.eps_min);
        num(w, "max", s->target.eps_max);
        jsonw_end_object(w);
        jsonw_key(w, "target");
        jsonw_begin_object(w);
        if (s->target.max_extrema >= 0) {
            jsonw_key(w, "max_extrema");
            jsonw_int(w, s->target.max_extrema);
        }
        if (s->target.n_monotone > 0) {
            jsonw_key(w, "monotone");
            jsonw_begin_array(w);
            for (int k = 0; k < s->target.n_monotone; k++)
                jsonw_doubles(w, s->target.monotone[k], 2);
            jsonw_end_array(w);
        }
        jsonw_key(w, "accept_bounds");
        jsonw_bool(w, s->target.accept_bounds);
        jsonw_end_object(w);
    } else {
        num(w, "epsilon", s->epsilon);
    }
    jsonw_key(w, "segment");
    jsonw_begin_array(w);
    jsonw_number_or_null(w, s->x_start);
    jsonw_number_or_null(w, s->x_end);
    jsonw_end_array(w);
    if (s->n_stations > 0 || s->thickness_max) {
        jsonw_key(w, "thickness");
        jsonw_begin_object(w);
        doubles(w, "at", s->stations, s->n_stations);
        jsonw_key(w, "max");
        jsonw_bool(w, s->thickness_max);
        jsonw_end_object(w);
    }
    jsonw_key(w, "knot_reduction");
    if (s->knot_reduction == CF_KNOTS_FIXED)
        jsonw_int(w, s->n0);
    else
        jsonw_string(w, s->knot_reduction == CF_KNOTS_OFF ? "off" : "auto");
    jsonw_key(w, "cdisc");
    jsonw_begin_object(w);
    num(w, "lambda", s->lambda);
    integer(w, "sweeps", s->sweeps);
    jsonw_key(w, "param");
    jsonw_string(w, s->param == CF_CDISC_PARAM_T ? "t" : "x");
    jsonw_end_object(w);
    jsonw_end_object(w);
}

static void
write_regions(struct jsonw *w)
{
    jsonw_key(w, "regions");
    jsonw_begin_array(w);
    for (int g = 0; g < COMPARE_N_REGIONS; g++) {
        jsonw_begin_object(w);
        jsonw_key(w, "name");
        jsonw_string(w, regions[g].name);
        num(w, "x_from", regions[g].from);
        num(w, "x_to", regions[g].to);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
}

/* Three-point curvature of the surface s (LE value not computed: null). */
static const double *
three_point(const struct run_result *r, enum recipe_surface s, bool after)
{
    const struct run_curvature *c =
        s == RECIPE_UPPER ? &r->curv_upper : &r->curv_lower;
    return after ? c->three_after : c->three_before;
}

static void
write_input(struct jsonw *w, const struct compare_result *r, const char *name)
{
    const struct run_result *run = &r->m[0].run;
    bool up = r->spec.surface == RECIPE_UPPER;
    const struct run_surface *in = up ? &run->in_upper : &run->in_lower;
    const struct run_curvature *c = up ? &run->curv_upper : &run->curv_lower;
    jsonw_key(w, "airfoil");
    jsonw_begin_object(w);
    jsonw_key(w, "name");
    jsonw_string(w, name ? name : "");
    jsonw_key(w, "surface");
    jsonw_string(w, recipe_surface_name(r->spec.surface));
    integer(w, "n", in->n);
    jsonw_key(w, "normalized");
    jsonw_bool(w, run->normalized);
    doubles(w, "x", in->x, in->n);
    doubles(w, "y", in->y, in->n);
    doubles(w, "curvature", c->analytic_before, in->n);
    doubles(w, "curvature_three_point",
            three_point(run, r->spec.surface, false), in->n);
    jsonw_end_object(w);
}

static void
write_bias(struct jsonw *w, const struct compare_method *m)
{
    jsonw_key(w, "curvature_bias");
    jsonw_begin_array(w);
    for (int g = 0; g < COMPARE_N_REGIONS; g++) {
        jsonw_begin_object(w);
        jsonw_key(w, "region");
        jsonw_string(w, regions[g].name);
        integer(w, "points", m->bias[g].points);
        num(w, "mean_change", m->bias[g].mean_change);
        num(w, "rms_change", m->bias[g].rms_change);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
}

static void
write_blending(struct jsonw *w, const struct compare_method *m)
{
    jsonw_key(w, "blending");
    jsonw_begin_array(w);
    for (int e = 0; e < 2; e++) {
        const struct compare_blend *b = &m->blend[e];
        if (!b->defined)
            continue;
        jsonw_begin_object(w);
        jsonw_key(w, "end");
        jsonw_string(w, e ? "end" : "start");
        integer(w, "index", b->index);
        num(w, "x", b->x);
        integer(w, "from", b->from);
        integer(w, "to", b->to);
        num(w, "before", b->before);
        num(w, "after", b->after);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
}

static void
write_extrema(struct jsonw *w, const struct compare_method *m)
{
    jsonw_key(w, "curvature_extrema");
    jsonw_begin_object(w);
    integer(w, "surface_before", m->extrema_before);
    integer(w, "surface_after", m->extrema_after);
    integer(w, "segment_before", m->segment_extrema_before);
    integer(w, "segment_after", m->segment_extrema_after);
    jsonw_end_object(w);
}

static void
write_thickness(struct jsonw *w, const struct compare_method *m)
{
    const struct cf_step_info *in = &m->run.step[0];
    jsonw_key(w, "thickness");
    jsonw_begin_array(w);
    for (int k = 0; k < in->n_stations && k <= CF_MAX_STATIONS; k++) {
        jsonw_begin_object(w);
        num(w, "station", in->station[k]);
        num(w, "before", in->thickness_before[k]);
        num(w, "after", in->thickness_after[k]);
        num(w, "change", in->thickness_after[k] - in->thickness_before[k]);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
    double b = m->run.summary_before.max_thickness;
    double a = m->run.summary_after.max_thickness;
    jsonw_key(w, "max_thickness");
    jsonw_begin_object(w);
    num(w, "before", b);
    num(w, "after", a);
    num(w, "change", a - b);
    jsonw_end_object(w);
}

static void
write_method(struct jsonw *w, const struct compare_result *r, int k)
{
    const struct compare_method *m = &r->m[k];
    const struct cf_step_info *in = &m->run.step[0];
    bool up = r->spec.surface == RECIPE_UPPER;
    const struct run_surface *out = up ? &m->run.out_upper : &m->run.out_lower;
    const struct run_curvature *c =
        up ? &m->run.curv_upper : &m->run.curv_lower;
    jsonw_begin_object(w);
    jsonw_key(w, "method");
    jsonw_string(w, recipe_method_name(m->method));
    jsonw_key(w, "step");
    document_write_step(w, &m->run, 0, &m->step);
    jsonw_key(w, "geometry");
    jsonw_begin_object(w);
    num(w, "max_abs_change", in->max_abs_change);
    num(w, "rms_change", in->rms_change);
    num(w, "max_displacement", m->run.max_change);
    jsonw_end_object(w);
    write_bias(w, m);
    write_extrema(w, m);
    write_blending(w, m);
    write_thickness(w, m);
    num(w, "elapsed_ms", in->elapsed_ms);
    doubles(w, "y", out->y, out->n);
    doubles(w, "curvature", c->analytic_after, out->n);
    doubles(w, "curvature_three_point",
            three_point(&m->run, r->spec.surface, true), out->n);
    jsonw_end_object(w);
}

static void
write_warnings(struct jsonw *w, const struct compare_result *r)
{
    const struct run_result *run = &r->m[0].run;
    jsonw_key(w, "warnings");
    jsonw_begin_array(w);
    if (run->warnings & RUN_WARN_DUPLICATES)
        jsonw_string(w, "exact duplicate points were removed.");
    if (run->warnings & RUN_WARN_ROTATED)
        jsonw_string(w, "the section was rotated to put the chord on the x "
                        "axis (twisted or drooped input).");
    if (!compare_is_target_met(r))
        jsonw_string(w, "the target was not met: the methods ran at the "
                        "best epsilon found (see \"search\").");
    if (!compare_is_all_reached(r))
        jsonw_string(w, "at least one method did not reach epsilon (see "
                        "its step's outcome).");
    jsonw_end_array(w);
}

enum cf_status
compare_document_write(const struct compare_result *r, const char *name,
                       char **out, size_t *len, struct cf_error *err)
{
    *out = NULL;
    *len = 0;
    if (!r || r->n_methods < 1 || !r->m)
        return CF_ERROR(err, CF_EINVAL, "no comparison to write");
    struct jsonw w;
    jsonw_init(&w, COMPARE_MAX_BYTES);
    jsonw_begin_object(&w);
    write_input(&w, r, name);
    write_spec(&w, &r->spec);
    if (r->has_goal)
        document_write_goal(&w, "search", &r->spec.target, &r->goal);
    jsonw_key(&w, "curvature");
    jsonw_string(&w, "analytic");
    write_regions(&w);
    jsonw_key(&w, "methods");
    jsonw_begin_array(&w);
    for (int k = 0; k < r->n_methods; k++)
        write_method(&w, r, k);
    jsonw_end_array(&w);
    write_warnings(&w, r);
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}
