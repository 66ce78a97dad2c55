/*
 * document.c - builds the result document from a run.
 *
 * Only writing happens here: the curvature arrays and summaries come with
 * the run (run.c), so the cost is that of formatting numbers. Curvature
 * arrays have one entry per point in the normalized frame: three-point
 * with the LE value (lower point 2, LE, upper point 2) at index 0 and null
 * at the TE, analytic with null at the LE. Nothing non-finite is ever
 * written: such values become null (jsonw_*_or_null).
 */
#include "document.h"

#include "api/jsonw.h"
#include "api/outcome.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *
document_outcome_name(enum cf_outcome outcome)
{
    switch (outcome) {
    case CF_REACHED:
        return "reached";
    case CF_EPSILON_TOO_LARGE:
        return "epsilon_too_large";
    case CF_EPSILON_TOO_SMALL:
        return "epsilon_too_small";
    case CF_NO_FREE_POINT:
        return "no_free_point";
    case CF_SEARCH_LIMIT:
        return "search_limit";
    case CF_ACCURACY_LIMIT:
        return "accuracy_limit";
    }
    return "unknown";
}

static void
write_pairs(struct jsonw *w, const double *x, const double *y, int n, int from,
            int step)
{
    jsonw_begin_array(w);
    for (int k = 0, i = from; k < n; k++, i += step) {
        jsonw_begin_array(w);
        jsonw_number(w, x[i]);
        jsonw_number(w, y[i]);
        jsonw_end_array(w);
    }
    jsonw_end_array(w);
}

static void
write_geometry(struct jsonw *w, const struct run_result *r, const char *name)
{
    const struct run_surface *u = &r->caller_upper, *l = &r->caller_lower;
    jsonw_key(w, "airfoil");
    jsonw_begin_object(w);
    jsonw_key(w, "name");
    jsonw_string(w, name ? name : "");
    jsonw_key(w, "upper");
    write_pairs(w, u->x, u->y, u->n, 0, 1);
    jsonw_key(w, "lower");
    write_pairs(w, l->x, l->y, l->n, 0, 1);
    /* Selig order: upper TE -> LE, then lower after the shared LE */
    jsonw_key(w, "coordinates");
    jsonw_begin_array(w);
    for (int i = u->n - 1; i >= 0; i--) {
        jsonw_begin_array(w);
        jsonw_number(w, u->x[i]);
        jsonw_number(w, u->y[i]);
        jsonw_end_array(w);
    }
    for (int i = 1; i < l->n; i++) {
        jsonw_begin_array(w);
        jsonw_number(w, l->x[i]);
        jsonw_number(w, l->y[i]);
        jsonw_end_array(w);
    }
    jsonw_end_array(w);
    jsonw_key(w, "transform");
    jsonw_begin_object(w);
    jsonw_key(w, "normalized");
    jsonw_bool(w, r->normalized);
    const struct cf_normalize_transform *t = &r->transform;
    jsonw_key(w, "dx");
    jsonw_number(w, r->normalized ? t->dx : 0.0);
    jsonw_key(w, "dy");
    jsonw_number(w, r->normalized ? t->dy : 0.0);
    jsonw_key(w, "rotation_rad");
    jsonw_number(w, r->normalized ? t->angle : 0.0);
    jsonw_key(w, "scale");
    jsonw_number(w, r->normalized ? t->scale : 1.0);
    jsonw_end_object(w);
    jsonw_key(w, "removed_duplicates");
    jsonw_int(w, r->removed_duplicates);
    jsonw_end_object(w);
}

static const char *
surface_name(enum recipe_surface s)
{
    return s == RECIPE_UPPER ? "upper" : (s == RECIPE_LOWER ? "lower" : "le");
}

static void
write_step_warnings(struct jsonw *w, unsigned bits)
{
    static const struct {
        unsigned bit;    /* CF_WARN_* */
        const char *msg; /* its sentence */
    } table[] = {
        {CF_WARN_ABAR_DEFAULT,
         "alpha_bar undefined from points 2 and 3; 1/2 used."},
        {CF_WARN_N0_NONE,
         "knot reduction found no n0 meeting 0.05 epsilon; none used."},
        {CF_WARN_LE_FEW_POINTS,
         "LE section: k1 >= k2 - 4 on a surface (the paper advises "
         "k1 < k2 - 4)."},
        {CF_WARN_STATION_FIXED,
         "a thickness station fell on a point that was already fixed."},
        {CF_WARN_BEST_FEASIBLE,
         "the solver's last solution broke a jump bound beyond rounding; "
         "the best solution that keeps every bound is returned (the input "
         "itself when none did)."},
        {CF_WARN_INTERPOLATED,
         "epsilon could not be resolved to 1e-6 by theta on this data (its "
         "QPs are solved to about 1e-4 of E): the checked solution just "
         "above epsilon was moved toward the input (or the knot "
         "reduction's least-distance solution) until E = epsilon; every "
         "bound still holds."},
    };
    jsonw_key(w, "warnings");
    jsonw_begin_array(w);
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (bits & table[k].bit)
            jsonw_string(w, table[k].msg);
    jsonw_end_array(w);
}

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

/* How a step treated its thickness stations (Step.thickness_constraint). */
static const char *
thickness_constraint(const struct cf_step_info *in,
                     const struct recipe_step *step)
{
    if (in->n_stations == 0 || !step)
        return "none";
    if (step->method == RECIPE_SMOOTHING_SPLINE)
        return step->spline.hold_stations ? "held" : "reported";
    if (step->method == RECIPE_CDISC)
        return step->cdisc.rescale_thickness ? "rescaled" : "reported";
    return step->surf.thickness_mode == CF_THICKNESS_EXACT ? "exact" : "held";
}

/* What only a CDISC step reports (schema CdiscStep). */
static void
write_cdisc(struct jsonw *w, const struct cf_cdisc_settings *s,
            const struct cf_cdisc_info *ci)
{
    jsonw_key(w, "cdisc");
    jsonw_begin_object(w);
    num(w, "lambda", s->lambda);
    integer(w, "sweeps_limit", s->sweeps);
    integer(w, "sweeps", ci->sweeps);
    jsonw_key(w, "param");
    jsonw_string(w, s->param == CF_CDISC_PARAM_T ? "t" : "x");
    jsonw_key(w, "stop_epsilon");
    if (s->epsilon > 0.0)
        jsonw_number(w, s->epsilon);
    else
        jsonw_null(w);
    num(w, "epsilon_smoothed", ci->epsilon_smoothed);
    jsonw_key(w, "rescaled");
    jsonw_bool(w, s->rescale_thickness);
    jsonw_key(w, "scale");
    jsonw_begin_array(w);
    for (int k = 0; k < ci->n_scaled && k <= CF_MAX_STATIONS; k++) {
        jsonw_begin_object(w);
        integer(w, "index", ci->scale_index[k]);
        num(w, "factor", ci->scale[k]);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
    jsonw_end_object(w);
}

/* The thickness stations and the n0 search history of a step. */
static void
write_step_lists(struct jsonw *w, const struct cf_step_info *in)
{
    jsonw_key(w, "thickness");
    jsonw_begin_array(w);
    for (int k = 0; k < in->n_stations; k++) {
        jsonw_begin_object(w);
        num(w, "station", in->station[k]);
        num(w, "before", in->thickness_before[k]);
        num(w, "after", in->thickness_after[k]);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
    jsonw_key(w, "n0_history");
    jsonw_begin_array(w);
    for (int k = 0; k < in->n0_tries; k++) {
        jsonw_begin_object(w);
        integer(w, "n0", in->n0_history[k]);
        num(w, "min_error", in->n0_error[k]);
        jsonw_key(w, "lower_bound");
        jsonw_bool(w, in->n0_bound[k]);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
}

/* From "n" to "epsilon_target": the parameters of the step. CDISC has no
 * smoothing parameter (theta, rho null) and maybe no target epsilon. */
static void
write_step_params(struct jsonw *w, const struct cf_step_info *in, bool cdisc)
{
    integer(w, "n", in->n);
    integer(w, "n1", in->n1);
    integer(w, "n2", in->n2);
    num(w, "alpha_bar", in->alpha_bar);
    num(w, "theta", cdisc ? NAN : in->theta);
    num(w, "one_minus_theta", cdisc ? NAN : in->one_minus_theta);
    num(w, "rho", cdisc ? NAN : in->rho);
    jsonw_key(w, "n0");
    if (in->n0 > 0)
        jsonw_int(w, in->n0);
    else
        jsonw_null(w);
    num(w, "epsilon_target",
        in->epsilon_target > 0.0 ? in->epsilon_target : NAN);
}

static const char *
epsilon_kind_name(enum recipe_epsilon_kind kind)
{
    switch (kind) {
    case RECIPE_EPS_EXACT:
        return "exact";
    case RECIPE_EPS_LIMIT:
        return "limit";
    case RECIPE_EPS_SEARCH:
        return "search";
    }
    return "unknown";
}

/* The "target" object of a goal step: the target, the search range, the
 * outcome and every evaluation in the order run. */
void
document_write_goal(struct jsonw *w, const char *key,
                    const struct recipe_target *t, const struct goal_result *g)
{
    jsonw_key(w, key);
    jsonw_begin_object(w);
    jsonw_key(w, "max_extrema");
    if (t->max_extrema >= 0)
        jsonw_int(w, t->max_extrema);
    else
        jsonw_null(w);
    jsonw_key(w, "monotone");
    jsonw_begin_array(w);
    for (int i = 0; i < t->n_monotone; i++)
        jsonw_doubles(w, t->monotone[i], 2);
    jsonw_end_array(w);
    num(w, "epsilon_min", t->eps_min);
    num(w, "epsilon_max", t->eps_max);
    jsonw_key(w, "accept_bounds");
    jsonw_bool(w, t->accept_bounds);
    jsonw_key(w, "outcome");
    jsonw_string(w, g->met ? "target_met" : "target_unreachable");
    jsonw_key(w, "at_bounds");
    jsonw_bool(w, g->at_bounds);
    jsonw_key(w, "epsilon");
    if (g->n_evals > 0)
        jsonw_number(w, g->epsilon);
    else
        jsonw_null(w);
    jsonw_key(w, "bracket_low");
    if (g->bracket_low > 0.0)
        jsonw_number(w, g->bracket_low);
    else
        jsonw_null(w);
    jsonw_key(w, "evaluations");
    jsonw_begin_array(w);
    for (int i = 0; i < g->n_evals; i++) {
        const struct goal_eval *e = &g->eval[i];
        jsonw_begin_object(w);
        num(w, "epsilon", e->epsilon);
        jsonw_key(w, "outcome");
        jsonw_string(w, document_outcome_name(e->outcome));
        num(w, "epsilon_achieved", e->epsilon_achieved);
        integer(w, "curvature_extrema", e->extrema);
        integer(w, "monotone_extrema", e->monotone_extrema);
        jsonw_key(w, "meets");
        jsonw_bool(w, e->meets);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
    jsonw_end_object(w);
}

/* "epsilon_kind", "met", "remedy" (when not met) and, for a goal step,
 * "target". */
static void
write_step_verdict(struct jsonw *w, const struct run_result *r, int k,
                   const struct recipe_step *step)
{
    const struct goal_result *g =
        r->goal && step && step->has_target ? &r->goal[k] : NULL;
    char remedy[OUTCOME_REMEDY_SIZE];
    jsonw_key(w, "epsilon_kind");
    jsonw_string(w, epsilon_kind_name(r->step_eps_kind[k]));
    if (r->step_eps_kind[k] == RECIPE_EPS_LIMIT) {
        num(w, "epsilon_limit", r->step_given[k]);
        integer(w, "limit_retries", r->step_retries[k]);
    }
    jsonw_key(w, "met");
    jsonw_bool(w, r->step_met[k]);
    if (!r->step_met[k]) {
        jsonw_key(w, "remedy");
        jsonw_string(w, outcome_remedy(r->step_eps_kind[k], r->step_surface[k],
                                       &r->step[k], g, g ? &step->target : NULL,
                                       r->step_given[k], remedy));
    }
    if (g)
        document_write_goal(w, "target", &step->target, g);
}

void
document_write_step(struct jsonw *w, const struct run_result *r, int k,
                    const struct recipe_step *step)
{
    const struct cf_step_info *in = &r->step[k];
    enum recipe_method method = r->step_method[k];
    jsonw_begin_object(w);
    jsonw_key(w, "surface");
    jsonw_string(w, surface_name(r->step_surface[k]));
    jsonw_key(w, "method");
    jsonw_string(w, recipe_method_name(method));
    jsonw_key(w, "outcome");
    jsonw_string(w, document_outcome_name(in->outcome));
    jsonw_key(w, "reached");
    jsonw_bool(w, in->reached);
    write_step_verdict(w, r, k, step);
    write_step_params(w, in, method == RECIPE_CDISC);
    num(w, "epsilon_achieved", in->epsilon_achieved);
    num(w, "max_abs_change", in->max_abs_change);
    num(w, "rms_change", in->rms_change);
    num(w, "roughness_before", in->roughness_before);
    num(w, "roughness_after", in->roughness_after);
    integer(w, "curvature_extrema_before", in->extrema_before);
    integer(w, "curvature_extrema_after", in->extrema_after);
    integer(w, "curvature_sign_changes_before", in->sign_changes_before);
    integer(w, "curvature_sign_changes_after", in->sign_changes_after);
    integer(w, "active_bounds", in->active_bounds);
    jsonw_key(w, "thickness_constraint");
    jsonw_string(w, thickness_constraint(in, step));
    write_step_lists(w, in);
    if (r->step_surface[k] == RECIPE_LE) {
        integer(w, "k1_lower", in->k1_lower);
        integer(w, "k2_lower", in->k2_lower);
        integer(w, "k1_upper", in->k1_upper);
        integer(w, "k2_upper", in->k2_upper);
    }
    if (method == RECIPE_CDISC && step)
        write_cdisc(w, &step->cdisc, &r->cdisc[k]);
    integer(w, "qp_solves", in->qp_solves);
    integer(w, "factorizations", in->factorizations);
    num(w, "elapsed_ms", in->elapsed_ms);
    write_step_warnings(w, in->warnings);
    jsonw_end_object(w);
}

static void
write_curvature(struct jsonw *w, const struct run_result *r)
{
    jsonw_key(w, "curvature");
    jsonw_begin_object(w);
    for (int k = 0; k < 2; k++) {
        const struct run_surface *s = k ? &r->out_lower : &r->out_upper;
        const struct run_curvature *c = k ? &r->curv_lower : &r->curv_upper;
        size_t n = (size_t)s->n;
        jsonw_key(w, k ? "lower" : "upper");
        jsonw_begin_object(w);
        jsonw_key(w, "x");
        jsonw_doubles(w, s->x, n);
        jsonw_key(w, "before");
        jsonw_doubles_or_null(w, c->three_before, n);
        jsonw_key(w, "after");
        jsonw_doubles_or_null(w, c->three_after, n);
        jsonw_key(w, "analytic_before");
        jsonw_doubles_or_null(w, c->analytic_before, n);
        jsonw_key(w, "analytic_after");
        jsonw_doubles_or_null(w, c->analytic_after, n);
        jsonw_end_object(w);
    }
    jsonw_end_object(w);
}

static void
write_one_summary(struct jsonw *w, const char *key, const struct summary *s)
{
    jsonw_key(w, key);
    jsonw_begin_object(w);
    num(w, "max_thickness", s->max_thickness);
    num(w, "max_thickness_x", s->max_thickness_x);
    num(w, "max_camber", s->max_camber);
    num(w, "max_camber_x", s->max_camber_x);
    num(w, "le_radius", s->le_radius);
    num(w, "te_thickness", s->te_thickness);
    num(w, "te_angle_deg", s->te_angle_deg);
    num(w, "area", s->area);
    jsonw_end_object(w);
}

static void
write_summary(struct jsonw *w, const struct run_result *r)
{
    jsonw_key(w, "summary");
    jsonw_begin_object(w);
    write_one_summary(w, "before", &r->summary_before);
    write_one_summary(w, "after", &r->summary_after);
    num(w, "max_abs_change", r->max_change);
    jsonw_end_object(w);
}

static void
write_run_warnings(struct jsonw *w, const struct run_result *r)
{
    jsonw_key(w, "warnings");
    jsonw_begin_array(w);
    if (r->warnings & RUN_WARN_DUPLICATES)
        jsonw_string(w, "exact duplicate points were removed.");
    if (r->warnings & RUN_WARN_ROTATED)
        jsonw_string(w, "the section was rotated to put the chord on the x "
                        "axis (twisted or drooped input).");
    if (r->warnings & RUN_WARN_NONMONOTONE)
        jsonw_string(w, "the LE section step left x non-increasing next to "
                        "the LE (points closer than the change); the "
                        "result's analytic curvature and summary are null.");
    if (r->warnings & RUN_WARN_TE_CROSSING) {
        char msg[256];
        snprintf(msg, sizeof msg,
                 "the surfaces cross by noise next to the closed TE (by "
                 "%.3g chord at x = %.6g, %s point %d); smoothed as given.",
                 r->te_cross_depth, r->te_cross_x,
                 r->te_cross_lower ? "lower" : "upper", r->te_cross_point);
        jsonw_string(w, msg);
    }
    if (r->n_steps > 0 && !r->all_met)
        jsonw_string(w, "at least one step did not do what its recipe "
                        "asked: see the step's \"remedy\".");
    jsonw_end_array(w);
}

enum cf_status
document_write(const struct run_result *r, const struct recipe *recipe,
               const char *name, char **out, size_t *len, struct cf_error *err)
{
    *out = NULL;
    *len = 0;
    struct jsonw w;
    jsonw_init(&w, DOCUMENT_MAX_BYTES);
    jsonw_begin_object(&w);
    write_geometry(&w, r, name);
    if (recipe) {
        jsonw_key(&w, "steps");
        jsonw_begin_array(&w);
        for (int k = 0; k < r->n_steps; k++)
            document_write_step(&w, r, k,
                                k < recipe->n_steps ? &recipe->steps[k] : NULL);
        jsonw_end_array(&w);
    }
    write_curvature(&w, r);
    write_summary(&w, r);
    write_run_warnings(&w, r);
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}
