/*
 * compare_request.c - decoding of the comparison request
 * (compare_request.h).
 *
 * Design: the body is walked with request_walk_members (request.h); its
 * "airfoil" goes to airfoil_json_parse, its "step" (and the step's
 * "thickness" and "cdisc" objects) through recipe__walk_object with a
 * field table of its own, and every value through the checks recipe
 * validation uses (recipe_int.h), so a comparison step and a recipe step
 * reject the same values with the same sentences. A request tally counts
 * what this call recorded, which gives the status.
 */
#include "api/compare_request.h"

#include "api/recipe_int.h"
#include "api/request.h"

#include <string.h>

void
compare_request_init(struct compare_request *r)
{
    if (!r)
        return;
    airfoil_json_init(&r->airfoil);
    r->has_airfoil = false;
    compare_spec_default(&r->spec);
}

void
compare_request_clear(struct compare_request *r)
{
    if (!r)
        return;
    airfoil_json_clear(&r->airfoil);
    compare_request_init(r);
}

/* ---------------------------------------------------------- step fields */

static void
parse_surface(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    static const char *const words[] = {"upper", "lower", NULL};
    struct compare_spec *s = target;
    int w =
        recipe__get_word(v, ptr, name, words, "\"upper\" or \"lower\"", errs);
    if (w >= 0)
        s->surface = w == 0 ? RECIPE_UPPER : RECIPE_LOWER;
}

static void
parse_eps_min(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_epsilon(v, ptr, name, errs, &s->target.eps_min);
}

static void
parse_eps_max(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_epsilon(v, ptr, name, errs, &s->target.eps_max);
}

static const struct field_spec range_fields[] = {
    {"min", 1u, parse_eps_min},
    {"max", 1u, parse_eps_max},
};

/* A number shared by every method, or with a "target" the search range
 * {"min", "max"} (its ends kept in spec->target, 0 when absent). */
static void
parse_epsilon(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    if (cJSON_IsObject(v)) {
        recipe__walk_object(v, ptr, range_fields, 2, 1u, "\"epsilon\"", s,
                            errs);
        return;
    }
    recipe__get_epsilon(v, ptr, name, errs, &s->epsilon);
}

static void
parse_target(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    s->has_target = recipe__get_target(v, ptr, name, errs, &s->target);
}

/* With a target, the range's defaults and its order; without one, only
 * a number. */
static void
check_epsilon_form(struct compare_spec *s, unsigned seen_target,
                   const char *ptr, struct recipe_errors *errs)
{
    char p[RECIPE_POINTER_SIZE];
    recipe__ptr_key(p, ptr, "epsilon");
    bool range = s->target.eps_min > 0.0 || s->target.eps_max > 0.0;
    if (!seen_target && range) {
        recipe_errors_add(errs, p,
                          "A comparison's \"epsilon\" is a number shared "
                          "by every method; a range {\"min\", \"max\"} "
                          "needs a \"target\".");
        return;
    }
    if (!s->has_target)
        return;
    if (s->epsilon > 0.0) {
        recipe_errors_add(errs, p,
                          "With a \"target\", \"epsilon\" is the search "
                          "range {\"min\": a, \"max\": b}, not a number.");
        return;
    }
    if (!(s->target.eps_min > 0.0))
        s->target.eps_min = RECIPE_TARGET_EPS_MIN;
    if (!(s->target.eps_max > 0.0))
        s->target.eps_max = RECIPE_TARGET_EPS_MAX;
    if (!(s->target.eps_min < s->target.eps_max))
        recipe_errors_add(errs, p,
                          "The search range needs \"min\" < \"max\" "
                          "(got %g and %g).",
                          s->target.eps_min, s->target.eps_max);
}

static void
parse_segment(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_segment(v, ptr, name, errs, &s->x_start, &s->x_end);
}

static void
parse_at(const cJSON *v, const char *ptr, const char *name, void *target,
         struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_stations(v, ptr, name, errs, s->stations, &s->n_stations);
}

static void
parse_max(const cJSON *v, const char *ptr, const char *name, void *target,
          struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_bool(v, ptr, name, errs, &s->thickness_max);
}

static const struct field_spec thickness_fields[] = {
    {"at", 1u, parse_at},
    {"max", 1u, parse_max},
};

static void
parse_thickness(const cJSON *v, const char *ptr, const char *name, void *target,
                struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an object with \"at\" "
                          "and \"max\", not %s.",
                          name, recipe__type_name(v));
        return;
    }
    int before = recipe_errors_total(errs);
    recipe__walk_object(v, ptr, thickness_fields, 2, 1u,
                        "\"thickness\" of a comparison step", s, errs);
    if (recipe_errors_total(errs) == before && s->n_stations == 0 &&
        !s->thickness_max)
        recipe_errors_add(errs, ptr,
                          "\"%s\" holds no station: give \"at\" "
                          "stations or \"max\": true.",
                          name);
}

static void
parse_knots(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_knots(v, ptr, name, errs, &s->knot_reduction, &s->n0);
}

static void
parse_lambda(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    double x;
    if (!recipe__get_number(v, ptr, name, errs, &x))
        return;
    if (!(x > 0.0 && x <= 1.0))
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be greater than 0 and at "
                          "most 1 (got %g); it is the weight of the old "
                          "value.",
                          name, x);
    else
        s->lambda = x;
}

static void
parse_sweeps(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct compare_spec *s = target;
    recipe__get_int(v, ptr, name, 1, CF_CDISC_MAX_SWEEPS, errs, &s->sweeps);
}

static void
parse_param(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    static const char *const words[] = {"x", "t", NULL};
    struct compare_spec *s = target;
    int w = recipe__get_word(v, ptr, name, words, "\"x\" or \"t\"", errs);
    if (w >= 0)
        s->param = w == 0 ? CF_CDISC_PARAM_X : CF_CDISC_PARAM_T;
}

static const struct field_spec cdisc_fields[] = {
    {"lambda", 1u, parse_lambda},
    {"sweeps", 1u, parse_sweeps},
    {"param", 1u, parse_param},
};

static void
parse_cdisc(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an object with "
                          "\"lambda\", \"sweeps\" and \"param\", not %s.",
                          name, recipe__type_name(v));
        return;
    }
    recipe__walk_object(v, ptr, cdisc_fields, 3, 1u,
                        "\"cdisc\" of a comparison step", target, errs);
}

/* Table indices the step parser refers to. */
enum { F_SURFACE = 0, F_EPSILON = 1, F_TARGET = 2 };

static const struct field_spec step_fields[] = {
    [F_SURFACE] = {"surface", 1u, parse_surface},
    [F_EPSILON] = {"epsilon", 1u, parse_epsilon},
    [F_TARGET] = {"target", 1u, parse_target},
    {"segment", 1u, parse_segment},
    {"thickness", 1u, parse_thickness},
    {"knot_reduction", 1u, parse_knots},
    {"cdisc", 1u, parse_cdisc},
};

/* Validates the "step" object at ptr into spec. */
static void
parse_step(const cJSON *v, const char *ptr, struct compare_spec *spec,
           struct recipe_errors *errs)
{
    char p[RECIPE_POINTER_SIZE];
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr, "\"step\" must be an object, not %s.",
                          recipe__type_name(v));
        return;
    }
    unsigned seen = recipe__walk_object(
        v, ptr, step_fields, (int)(sizeof step_fields / sizeof step_fields[0]),
        1u, "a comparison step", spec, errs);
    if (!(seen & (1u << F_SURFACE))) {
        recipe__ptr_key(p, ptr, "surface");
        recipe_errors_add(errs, p,
                          "Field \"surface\" is required: \"upper\" "
                          "or \"lower\".");
    }
    check_epsilon_form(spec, seen & (1u << F_TARGET), ptr, errs);
    if (!(seen & (1u << F_EPSILON)) && !(seen & (1u << F_TARGET))) {
        recipe__ptr_key(p, ptr, "epsilon");
        recipe_errors_add(errs, p,
                          "Field \"epsilon\" is required: the target "
                          "change in percent of chord, shared by every "
                          "method.");
    }
}

/* Validates "methods": a non-empty array of distinct method names. */
static void
parse_methods(const cJSON *v, const char *ptr, struct compare_spec *spec,
              struct recipe_errors *errs)
{
    static const char *const words[] = {"cfacs", "smoothing_spline", "cdisc",
                                        NULL};
    char p[RECIPE_POINTER_SIZE];
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) < 1) {
        recipe_errors_add(errs, ptr,
                          "\"methods\" must be a non-empty array "
                          "of method names, not %s.",
                          cJSON_IsArray(v) ? "an empty array"
                                           : recipe__type_name(v));
        return;
    }
    int n = 0, i = 0;
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        recipe__ptr_index(p, ptr, i);
        int w = recipe__get_word(it, p, "method", words,
                                 "\"cfacs\", \"smoothing_spline\" or "
                                 "\"cdisc\"",
                                 errs);
        if (w < 0)
            continue;
        bool twice = false;
        for (int k = 0; k < n; k++)
            twice |= spec->methods[k] == (enum recipe_method)w;
        if (twice)
            recipe_errors_add(errs, p,
                              "Method \"%s\" is listed more than "
                              "once.",
                              words[w]);
        else
            spec->methods[n++] = (enum recipe_method)w;
    }
    if (n > 0)
        spec->n_methods = n;
}

/* -------------------------------------------------------------- body */

/* What a body may hold. */
enum { M_AIRFOIL, M_STEP, M_METHODS, M_COUNT };
static const char *const member_names[M_COUNT] = {"airfoil", "step", "methods"};

enum cf_status
compare_request_parse(const cJSON *doc, bool airfoil_elsewhere,
                      struct compare_request *out, struct recipe_errors *errs)
{
    struct request_tally t;
    struct recipe_errors local; /* counts the errors when errs is NULL */
    const cJSON *m[M_COUNT];
    if (!errs) {
        recipe_errors_init(&local);
        errs = &local;
    }
    request_tally_init(&t, errs);
    compare_request_init(out);
    if (!out) {
        request_tally_add(&t, false, "",
                          "compare_request_parse: out is "
                          "NULL.");
        return CF_EINVAL;
    }
    if (!cJSON_IsObject(doc)) {
        request_tally_add(&t, false, "",
                          "The request body must be a JSON "
                          "object with \"airfoil\" and \"step\", not %s.",
                          request_type_name(doc));
        return CF_EINVAL;
    }
    request_walk_members(doc, "", member_names, M_COUNT, m,
                         "a comparison request", &t);
    int mark = request_tally_mark(&t);
    if (m[M_AIRFOIL] && airfoil_elsewhere) {
        request_tally_add(&t, false, "/airfoil",
                          "\"airfoil\" is given "
                          "elsewhere (the INPUT file); leave it out here.");
    } else if (m[M_AIRFOIL]) {
        request_tally_took(
            &t, mark,
            airfoil_json_parse(m[M_AIRFOIL], "/airfoil", &out->airfoil, errs));
        out->has_airfoil = true;
    } else if (!airfoil_elsewhere) {
        request_tally_add(&t, false, "/airfoil", "\"airfoil\" is required.");
    }
    /* the step parsers record into the list: the tally counts them (as
     * limits when every one is a count limit) */
    mark = request_tally_mark(&t);
    int limits = errs->n_limit;
    if (m[M_STEP])
        parse_step(m[M_STEP], "/step", &out->spec, errs);
    if (m[M_METHODS])
        parse_methods(m[M_METHODS], "/methods", &out->spec, errs);
    int added = request_tally_mark(&t) - mark;
    request_tally_took(&t, mark,
                       added == 0                        ? CF_OK
                       : errs->n_limit - limits == added ? CF_ELIMIT
                                                         : CF_EINVAL);
    if (!m[M_STEP])
        request_tally_add(&t, false, "/step",
                          "\"step\" is required: the "
                          "step description every method runs.");
    if (request_tally_status(&t) != CF_OK)
        compare_request_clear(out);
    return request_tally_status(&t);
}
