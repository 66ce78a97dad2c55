/*
 * recipe.c - validation of smoothing recipes (recipe.h, method.md 5).
 *
 * Design: every JSON object (recipe, step, thickness) is walked once in
 * document order against a table of known fields (recipe_walk.c). The
 * walk itself reports unknown fields, repeated fields (cJSON keeps
 * duplicate keys as siblings; only the first occurrence is used) and
 * fields that do not apply to the step's kind; each table entry's parser
 * reports type and range errors of its value. Nothing stops at an error,
 * so one pass yields all of them. A step's kind (its surface and, for
 * upper and lower steps, its method) is looked up before its walk so that
 * applicability can be judged in the same pass. No allocation: drafts
 * live on the stack.
 */
#include "recipe_int.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Field applicability bits of a step (struct field_spec.where): the kind
 * of step, surface and method together. */
#define FOR_CFACS 0x1u  /* upper and lower CFACS steps */
#define FOR_SPLINE 0x2u /* upper and lower smoothing-spline steps */
#define FOR_CDISC 0x4u  /* upper and lower CDISC steps */
#define FOR_LE 0x8u     /* LE section steps */
#define FOR_SURF (FOR_CFACS | FOR_SPLINE | FOR_CDISC)
#define FOR_ANY (FOR_SURF | FOR_LE)
/* Bytes of a kind phrase ("an \"upper\" step with method \"cdisc\""). */
#define KIND_SIZE 96

/* A step being validated: every settings field is filled whatever the
 * kind; the ones of its kind are kept. The surface steps' fields that
 * all methods share (epsilon, segment, stations, alpha_bar) live in surf
 * and are copied into the baseline's settings at the end. */
struct step_draft {
    struct cf_surface_settings surf; /* upper/lower fields */
    struct cf_le_settings le;        /* LE fields */
    enum recipe_surface surface;     /* valid when has_surface */
    bool has_surface;                /* "surface" parsed successfully */
    enum recipe_method method;       /* "method", default cfacs */
    bool hold_stations;              /* smoothing spline: thickness "hold" */
    double lambda;                   /* CDISC: "lambda" */
    int sweeps;                      /* CDISC: "sweeps" */
    enum cf_cdisc_param param;       /* CDISC: "param" */
    bool rescale;                    /* CDISC: "rescale_thickness" */
    unsigned allow;                  /* the step's FOR_* bits */
    bool eps_number;                 /* "epsilon" was a valid number */
    bool eps_object;                 /* "epsilon" was a valid object */
    bool has_eps_min, has_eps_max;   /* its "min" / "max" were valid */
    double eps_min, eps_max;         /* their values */
    bool has_target;                 /* "target" was valid */
    struct recipe_target target;     /* its value */
    char kind[KIND_SIZE];            /* the step's kind phrase, for messages */
};

/* ------------------------------------------------------- thickness */

static void
parse_at(const cJSON *v, const char *ptr, const char *name, void *target,
         struct recipe_errors *errs)
{
    struct cf_surface_settings *s = &((struct step_draft *)target)->surf;
    recipe__get_stations(v, ptr, name, errs, s->stations, &s->n_stations);
}

static void
parse_max(const cJSON *v, const char *ptr, const char *name, void *target,
          struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_bool(v, ptr, name, errs, &d->surf.thickness_max);
}

static void
parse_mode(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    static const char *const words[] = {"nearest", "exact", NULL};
    struct step_draft *d = target;
    int w =
        recipe__get_word(v, ptr, name, words, "\"nearest\" or \"exact\"", errs);
    if (w >= 0)
        d->surf.thickness_mode =
            w == 0 ? CF_THICKNESS_NEAREST : CF_THICKNESS_EXACT;
}

static void
parse_hold(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_bool(v, ptr, name, errs, &d->hold_stations);
}

static const struct field_spec thickness_fields[] = {
    {"at", FOR_SURF, parse_at},
    {"max", FOR_SURF, parse_max},
    {"mode", FOR_CFACS, parse_mode},
    {"hold", FOR_SPLINE, parse_hold},
};

/* -------------------------------------------------------- step fields */

static void
parse_surface(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    static const char *const words[] = {"upper", "lower", "le", NULL};
    struct step_draft *d = target;
    int w = recipe__get_word(v, ptr, name, words,
                             "\"upper\", \"lower\" or \"le\"", errs);
    if (w >= 0) {
        d->surface = (enum recipe_surface)w;
        d->has_surface = true;
    }
}

static void
parse_eps_min(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct step_draft *d = target;
    d->has_eps_min = recipe__get_epsilon(v, ptr, name, errs, &d->eps_min);
}

static void
parse_eps_max(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct step_draft *d = target;
    d->has_eps_max = recipe__get_epsilon(v, ptr, name, errs, &d->eps_max);
}

static const struct field_spec epsilon_fields[] = {
    {"min", FOR_ANY, parse_eps_min},
    {"max", FOR_ANY, parse_eps_max},
};

/* "epsilon": a number (exact), or {"max": x} (an upper limit), or with a
 * target the search range {"min", "max"}; check_step judges the form
 * against the rest of the step. */
static void
parse_epsilon(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct step_draft *d = target;
    double x;
    if (cJSON_IsObject(v)) {
        int before = recipe_errors_total(errs);
        recipe__walk_object(v, ptr, epsilon_fields, 2, FOR_ANY, "\"epsilon\"",
                            d, errs);
        d->eps_object = recipe_errors_total(errs) == before;
        if (d->eps_object && !d->has_eps_min && !d->has_eps_max) {
            recipe_errors_add(errs, ptr,
                              "\"%s\" as an object needs \"max\" (an upper "
                              "limit) or, with a \"target\", \"min\" and "
                              "\"max\" (the search range).",
                              name);
            d->eps_object = false;
        }
        return;
    }
    if (!cJSON_IsNumber(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be a number, not %s (or an "
                          "object {\"max\": x}: an upper limit).",
                          name, recipe__type_name(v));
        return;
    }
    if (recipe__get_epsilon(v, ptr, name, errs, &x)) {
        d->surf.epsilon = x;
        d->le.epsilon = x;
        d->eps_number = true;
    }
}

/* --------------------------------------------------------- target */

static void
parse_target(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    d->has_target = recipe__get_target(v, ptr, name, errs, &d->target);
}

static void
parse_segment(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_segment(v, ptr, name, errs, &d->surf.x_start, &d->surf.x_end);
}

static void
parse_thickness(const cJSON *v, const char *ptr, const char *name, void *target,
                struct recipe_errors *errs)
{
    struct step_draft *d = target;
    char kind[KIND_SIZE + 20];
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an object with \"at\" "
                          "and \"max\", not %s.",
                          name, recipe__type_name(v));
        return;
    }
    snprintf(kind, sizeof kind, "\"thickness\" of %s", d->kind);
    int before = recipe_errors_total(errs);
    recipe__walk_object(
        v, ptr, thickness_fields,
        (int)(sizeof thickness_fields / sizeof thickness_fields[0]), d->allow,
        kind, d, errs);
    if (recipe_errors_total(errs) == before && d->surf.n_stations == 0 &&
        !d->surf.thickness_max)
        recipe_errors_add(errs, ptr,
                          "\"%s\" holds no station: give \"at\" "
                          "stations or \"max\": true.",
                          name);
}

static void
parse_knots(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_knots(v, ptr, name, errs, &d->surf.knot_reduction, &d->surf.n0);
}

static void
parse_tau0(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_positive(v, ptr, name, errs, &d->surf.tau0);
}

static void
parse_tau(const cJSON *v, const char *ptr, const char *name, void *target,
          struct recipe_errors *errs)
{
    static const char *const words[] = {"paper", "uniform", NULL};
    struct step_draft *d = target;
    int w =
        recipe__get_word(v, ptr, name, words, "\"paper\" or \"uniform\"", errs);
    if (w >= 0)
        d->surf.tau = w == 0 ? CF_TAU_PAPER : CF_TAU_UNIFORM;
}

static void
parse_alpha_bar(const cJSON *v, const char *ptr, const char *name, void *target,
                struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_positive(v, ptr, name, errs, &d->surf.alpha_bar);
}

static void
parse_beta(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_positive(v, ptr, name, errs, &d->le.beta);
}

static void
parse_delta(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_positive(v, ptr, name, errs, &d->le.delta);
}

static void
parse_fix_le(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_bool(v, ptr, name, errs, &d->le.fix_le_point);
}

/* The names of enum recipe_method, in order. */
static const char *const method_words[] = {"cfacs", "smoothing_spline", "cdisc",
                                           NULL};

static void
parse_method(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    int w =
        recipe__get_word(v, ptr, name, method_words,
                         "\"cfacs\", \"smoothing_spline\" or \"cdisc\"", errs);
    if (w >= 0)
        d->method = (enum recipe_method)w;
}

static void
parse_lambda(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    double x;
    if (!recipe__get_number(v, ptr, name, errs, &x))
        return;
    if (!(x > 0.0 && x <= 1.0)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be greater than 0 and at "
                          "most 1 (got %g); it is the weight of the old "
                          "value.",
                          name, x);
        return;
    }
    d->lambda = x;
}

static void
parse_sweeps(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_int(v, ptr, name, 1, CF_CDISC_MAX_SWEEPS, errs, &d->sweeps);
}

static void
parse_param(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    static const char *const words[] = {"x", "t", NULL};
    struct step_draft *d = target;
    int w = recipe__get_word(v, ptr, name, words, "\"x\" or \"t\"", errs);
    if (w >= 0)
        d->param = w == 0 ? CF_CDISC_PARAM_X : CF_CDISC_PARAM_T;
}

static void
parse_rescale(const cJSON *v, const char *ptr, const char *name, void *target,
              struct recipe_errors *errs)
{
    struct step_draft *d = target;
    recipe__get_bool(v, ptr, name, errs, &d->rescale);
}

/* Table indices the step parser refers to. */
enum {
    F_SURFACE = 0,
    F_EPSILON = 1,
    F_METHOD = 2,
    F_RESCALE = 3,
    F_TARGET = 4
};

static const struct field_spec step_fields[] = {
    [F_SURFACE] = {"surface", FOR_ANY, parse_surface},
    [F_EPSILON] = {"epsilon", FOR_ANY, parse_epsilon},
    [F_METHOD] = {"method", FOR_ANY, parse_method},
    [F_RESCALE] = {"rescale_thickness", FOR_CDISC, parse_rescale},
    [F_TARGET] = {"target", FOR_CFACS, parse_target},
    {"segment", FOR_SURF, parse_segment},
    {"thickness", FOR_SURF, parse_thickness},
    {"knot_reduction", FOR_CFACS, parse_knots},
    {"tau0", FOR_CFACS, parse_tau0},
    {"tau", FOR_CFACS, parse_tau},
    {"alpha_bar", FOR_SURF, parse_alpha_bar},
    {"beta", FOR_LE, parse_beta},
    {"delta", FOR_LE, parse_delta},
    {"fix_le_point", FOR_LE, parse_fix_le},
    {"lambda", FOR_CDISC, parse_lambda},
    {"sweeps", FOR_CDISC, parse_sweeps},
    {"param", FOR_CDISC, parse_param},
};

#define N_STEP_FIELDS ((int)(sizeof step_fields / sizeof step_fields[0]))
_Static_assert(N_STEP_FIELDS <= 32, "field bits must fit an unsigned");

/* ------------------------------------------------------------- steps */

/* The string value of member key of obj, looked up quietly (the walk
 * reports a bad one); NULL when absent or not a string. */
static const char *
quiet_word(const cJSON *obj, const char *key)
{
    for (const cJSON *m = obj->child; m; m = m->next)
        if (m->string && strcmp(m->string, key) == 0)
            return cJSON_IsString(m) ? m->valuestring : NULL;
    return NULL;
}

/* The kind of a step object from its "surface" and "method", looked up
 * before the walk so that field applicability is known in it: the FOR_*
 * bits allowed and the phrase naming the kind in messages. An unknown
 * surface allows everything (its fields are not judged), and so does an
 * unknown method among the upper/lower fields. */
static void
step_kind(const cJSON *step, struct step_draft *d)
{
    static const char *const surfaces[] = {"upper", "lower", "le"};
    static const char *const articles[] = {"an", "a", "an"};
    const char *sf = quiet_word(step, "surface");
    const char *m = quiet_word(step, "method");
    int s = -1, k = -1;
    for (int i = 0; sf && i < 3; i++)
        if (strcmp(sf, surfaces[i]) == 0)
            s = i;
    for (int i = 0; i < RECIPE_N_METHODS; i++)
        if (strcmp(m ? m : "cfacs", method_words[i]) == 0)
            k = i;
    d->allow = FOR_ANY;
    snprintf(d->kind, sizeof d->kind, "a step");
    if (s < 0)
        return;
    snprintf(d->kind, sizeof d->kind, "%s \"%s\" step", articles[s],
             surfaces[s]);
    if (s == RECIPE_LE) {
        d->allow = FOR_LE;
        return;
    }
    d->allow = k < 0 ? FOR_SURF : FOR_CFACS << k;
    if (k >= 0)
        snprintf(d->kind, sizeof d->kind, "%s \"%s\" step with method \"%s\"",
                 articles[s], surfaces[s], method_words[k]);
}

/* The form of "epsilon" against the rest of the step: a number or
 * {"max"} without a target, a range (or nothing) with one. */
static void
check_epsilon_form(const struct step_draft *d, const char *ptr,
                   struct recipe_errors *errs)
{
    char p[RECIPE_POINTER_SIZE];
    recipe__ptr_key(p, ptr, "epsilon");
    if (d->has_target && d->eps_number)
        recipe_errors_add(errs, p,
                          "With a \"target\", \"epsilon\" is the search "
                          "range {\"min\": a, \"max\": b}, not a number.");
    if (!d->has_target && d->eps_object && d->has_eps_min)
        recipe_errors_add(errs, p,
                          "\"min\" of \"epsilon\" applies to a step with a "
                          "\"target\" (the search range); an upper limit "
                          "is {\"max\": x}.");
    if (d->has_target && d->eps_object) {
        double lo = d->has_eps_min ? d->eps_min : RECIPE_TARGET_EPS_MIN;
        double hi = d->has_eps_max ? d->eps_max : RECIPE_TARGET_EPS_MAX;
        if (!(lo < hi))
            recipe_errors_add(errs, p,
                              "The search range needs \"min\" < \"max\" "
                              "(got %g and %g).",
                              lo, hi);
    }
}

/* How the draft's epsilon is meant, and the target with its range, into
 * out (after the settings were copied). */
static void
apply_epsilon_form(const struct step_draft *d, struct recipe_step *out)
{
    out->eps_kind = RECIPE_EPS_EXACT;
    if (d->has_target) {
        out->eps_kind = RECIPE_EPS_SEARCH;
        out->has_target = true;
        out->target = d->target;
        out->target.eps_min =
            d->has_eps_min ? d->eps_min : RECIPE_TARGET_EPS_MIN;
        out->target.eps_max =
            d->has_eps_max ? d->eps_max : RECIPE_TARGET_EPS_MAX;
        out->surf.epsilon = out->target.eps_max;
        return;
    }
    if (!d->eps_object)
        return;
    out->eps_kind = RECIPE_EPS_LIMIT;
    if (out->surface == RECIPE_LE)
        out->le.epsilon = d->eps_max;
    else if (out->method == RECIPE_CFACS)
        out->surf.epsilon = d->eps_max;
    else if (out->method == RECIPE_SMOOTHING_SPLINE)
        out->spline.epsilon = d->eps_max;
    else
        out->cdisc.epsilon = d->eps_max;
}

/* The checks that need the whole step: required fields, a baseline on an
 * LE step, rescaling without a station. */
static void
check_step(const struct step_draft *d, unsigned seen, const char *ptr,
           struct recipe_errors *errs)
{
    char p[RECIPE_POINTER_SIZE];
    bool cdisc = d->allow == FOR_CDISC;
    if (!(seen & (1u << F_SURFACE))) {
        recipe__ptr_key(p, ptr, "surface");
        recipe_errors_add(errs, p,
                          "Field \"surface\" is required: \"upper\", "
                          "\"lower\" or \"le\".");
    }
    bool target = (seen & (1u << F_TARGET)) && (d->allow & FOR_CFACS);
    if (!(seen & (1u << F_EPSILON)) && !cdisc && !target) {
        recipe__ptr_key(p, ptr, "epsilon");
        recipe_errors_add(errs, p,
                          "Field \"epsilon\" is required: the target "
                          "change in percent of chord (or a \"target\" "
                          "for the step to find it).");
    }
    check_epsilon_form(d, ptr, errs);
    if (d->allow == FOR_LE && (seen & (1u << F_METHOD)) &&
        d->method != RECIPE_CFACS) {
        recipe__ptr_key(p, ptr, "method");
        recipe_errors_add(errs, p,
                          "Method \"%s\" smooths upper and lower "
                          "surfaces only; an \"le\" step uses \"cfacs\".",
                          method_words[d->method]);
    }
    if (cdisc && d->rescale && d->surf.n_stations == 0 &&
        !d->surf.thickness_max) {
        recipe__ptr_key(p, ptr, "rescale_thickness");
        recipe_errors_add(errs, p,
                          "\"rescale_thickness\" needs thickness "
                          "stations: give \"thickness\" with \"at\" or "
                          "\"max\": true.");
    }
}

/* The settings of a baseline step from the draft's shared fields. */
static void
baseline_settings(const struct step_draft *d, enum cf_surface sf,
                  struct recipe_step *out)
{
    const struct cf_surface_settings *c = &d->surf;
    if (d->method == RECIPE_SMOOTHING_SPLINE) {
        struct cf_smoothing_spline_settings *s = &out->spline;
        cf_smoothing_spline_settings_default(s);
        s->surface = sf;
        s->epsilon = c->epsilon;
        s->x_start = c->x_start;
        s->x_end = c->x_end;
        s->n_stations = c->n_stations;
        memcpy(s->stations, c->stations, sizeof s->stations);
        s->thickness_max = c->thickness_max;
        s->hold_stations = d->hold_stations;
        s->alpha_bar = c->alpha_bar;
        return;
    }
    struct cf_cdisc_settings *s = &out->cdisc;
    cf_cdisc_settings_default(s);
    s->surface = sf;
    s->epsilon = c->epsilon;
    s->x_start = c->x_start;
    s->x_end = c->x_end;
    s->lambda = d->lambda;
    s->sweeps = d->sweeps;
    s->param = d->param;
    s->alpha_bar = c->alpha_bar;
    s->n_stations = c->n_stations;
    memcpy(s->stations, c->stations, sizeof s->stations);
    s->thickness_max = c->thickness_max;
    s->rescale_thickness = d->rescale;
}

/* Validates one step object at ptr into *out (defined even on error). */
static void
parse_step(const cJSON *step, const char *ptr, struct recipe_step *out,
           struct recipe_errors *errs)
{
    struct step_draft d = {.method = RECIPE_CFACS, .hold_stations = true};
    struct cf_cdisc_settings cd;
    cf_surface_settings_default(&d.surf);
    cf_le_settings_default(&d.le);
    cf_cdisc_settings_default(&cd);
    d.lambda = cd.lambda;
    d.sweeps = cd.sweeps;
    d.param = cd.param;
    d.target.max_extrema = -1;
    memset(out, 0, sizeof *out);
    if (!cJSON_IsObject(step)) {
        recipe_errors_add(errs, ptr, "A step must be an object, not %s.",
                          recipe__type_name(step));
        return;
    }
    step_kind(step, &d);
    unsigned seen = recipe__walk_object(step, ptr, step_fields, N_STEP_FIELDS,
                                        d.allow, d.kind, &d, errs);
    check_step(&d, seen, ptr, errs);
    out->surface = d.surface;
    out->method = d.surface == RECIPE_LE ? RECIPE_CFACS : d.method;
    enum cf_surface sf = d.surface == RECIPE_LOWER ? CF_LOWER : CF_UPPER;
    if (d.surface == RECIPE_LE) {
        out->le = d.le;
    } else if (out->method == RECIPE_CFACS) {
        out->surf = d.surf;
        out->surf.surface = sf;
    } else {
        baseline_settings(&d, sf, out);
    }
    apply_epsilon_form(&d, out);
}

/* --------------------------------------------------------- top level */

static void
parse_steps(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct recipe *r = target;
    char p[RECIPE_POINTER_SIZE];
    struct recipe_step scratch; /* validates steps past the limit */
    if (!cJSON_IsArray(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an array of step "
                          "objects, not %s.",
                          name, recipe__type_name(v));
        return;
    }
    int n = cJSON_GetArraySize(v), i = 0;
    if (n == 0)
        recipe_errors_add(errs, ptr, "\"%s\" must hold at least one step.",
                          name);
    if (n > RECIPE_MAX_STEPS)
        recipe__add_limit(errs, ptr,
                          "\"%s\" holds %d steps; at most %d are "
                          "allowed.",
                          name, n, RECIPE_MAX_STEPS);
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        recipe__ptr_index(p, ptr, i);
        parse_step(it, p, i < RECIPE_MAX_STEPS ? &r->steps[i] : &scratch, errs);
    }
    r->n_steps = n < RECIPE_MAX_STEPS ? n : RECIPE_MAX_STEPS;
}

static void
parse_preset(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    static const char *const words[] = {"cleanup", "auto", NULL};
    struct recipe *r = target;
    int w = recipe__get_word(v, ptr, name, words,
                             "a known preset (\"cleanup\" or \"auto\")", errs);
    if (w >= 0)
        snprintf(r->preset, sizeof r->preset, "%s", words[w]);
}

static const struct field_spec recipe_fields[] = {
    {"steps", FOR_ANY, parse_steps},
    {"preset", FOR_ANY, parse_preset},
};

enum cf_status
recipe_parse(const cJSON *json, const char *prefix, struct recipe *out,
             struct recipe_errors *errs)
{
    struct recipe_errors local; /* used when the caller passes none */
    if (!errs) {
        recipe_errors_init(&local);
        errs = &local;
    }
    if (!prefix)
        prefix = "";
    int before = recipe_errors_total(errs), limits = errs->n_limit;
    memset(out, 0, sizeof *out);
    if (!cJSON_IsObject(json)) {
        recipe_errors_add(errs, prefix,
                          "A recipe must be an object with "
                          "\"steps\" or \"preset\", not %s.",
                          json ? recipe__type_name(json) : "nothing");
        return CF_EINVAL;
    }
    unsigned seen = recipe__walk_object(json, prefix, recipe_fields, 2, FOR_ANY,
                                        "a recipe", out, errs);
    if (seen == 3u)
        recipe_errors_add(errs, prefix,
                          "A recipe gives either \"steps\" or "
                          "\"preset\", not both.");
    else if (seen == 0u)
        recipe_errors_add(errs, prefix,
                          "A recipe needs \"steps\" (a list of "
                          "steps) or \"preset\" (\"cleanup\" or \"auto\").");
    if (recipe_errors_total(errs) == before && out->preset[0]) {
        char name[RECIPE_PRESET_SIZE]; /* out is reset by the expansion */
        struct cf_error e;             /* cannot fail: name was checked */
        memcpy(name, out->preset, sizeof name);
        if (recipe_preset(name, out, &e) != CF_OK)
            recipe_errors_add(errs, prefix, "%s", e.msg);
    }
    if (recipe_errors_total(errs) != before) {
        int added = recipe_errors_total(errs) - before;
        memset(out, 0, sizeof *out);
        return errs->n_limit - limits == added ? CF_ELIMIT : CF_EINVAL;
    }
    return CF_OK;
}

/* ----------------------------------------------------------- presets */

/* The auto preset's curvature targets (see preset_table): at most this
 * many three-point curvature extrema on the upper and lower surface,
 * searched over epsilon in [AUTO_EPS_MIN, AUTO_EPS_MAX]. */
#define AUTO_UPPER_EXTREMA 6
#define AUTO_LOWER_EXTREMA 8
#define AUTO_EPS_MIN 0.001
#define AUTO_EPS_MAX 0.25
/* Its LE section step: an upper limit. */
#define AUTO_LE_EPS 0.001

/* The presets recipe_preset expands, for listing (GET /v1/presets). */
static const struct {
    const char *name;        /* as recipe_preset takes it */
    const char *description; /* one sentence */
} preset_table[] = {
    {"cleanup", "The paper's final clean-up: an upper full-chord step with "
                "epsilon at most 0.001, a lower full-chord step with at most "
                "0.01 and an LE section step with at most 0.001 (upper "
                "limits: a step its bounds stop short of did all it may), "
                "all else default."},
    {"auto", "The paper's Step 3 automated: on each surface (full chord) "
             "the smallest epsilon in [0.001, 0.25] whose result has at "
             "most 6 curvature extrema on the upper surface and 8 on the "
             "lower one (a search the jump bounds stop first did all they "
             "allow, and is accepted), then an LE section step with "
             "epsilon at most 0.001."},
};

int
recipe_preset_count(void)
{
    return (int)(sizeof preset_table / sizeof preset_table[0]);
}

const char *
recipe_preset_name(int i)
{
    return i >= 0 && i < recipe_preset_count() ? preset_table[i].name : NULL;
}

const char *
recipe_preset_description(int i)
{
    return i >= 0 && i < recipe_preset_count() ? preset_table[i].description
                                               : NULL;
}

/* Appends a full-chord step with default settings whose epsilon is an
 * upper limit. */
static struct recipe_step *
add_step(struct recipe *r, enum recipe_surface surface, double epsilon)
{
    struct recipe_step *s = &r->steps[r->n_steps++];
    memset(s, 0, sizeof *s);
    s->surface = surface;
    s->method = RECIPE_CFACS;
    s->eps_kind = RECIPE_EPS_LIMIT;
    if (surface == RECIPE_LE) {
        cf_le_settings_default(&s->le);
        s->le.epsilon = epsilon;
    } else {
        cf_surface_settings_default(&s->surf);
        s->surf.surface = surface == RECIPE_LOWER ? CF_LOWER : CF_UPPER;
        s->surf.epsilon = epsilon;
    }
    return s;
}

/* Appends a full-chord surface step searching for at most k extrema. */
static void
add_goal_step(struct recipe *r, enum recipe_surface surface, int k)
{
    struct recipe_step *s = add_step(r, surface, AUTO_EPS_MAX);
    s->eps_kind = RECIPE_EPS_SEARCH;
    s->has_target = true;
    s->target.max_extrema = k;
    s->target.n_monotone = 0;
    s->target.eps_min = AUTO_EPS_MIN;
    s->target.eps_max = AUTO_EPS_MAX;
    /* a preset that did all the jump bounds allow is a success */
    s->target.accept_bounds = true;
}

enum cf_status
recipe_preset(const char *name, struct recipe *out, struct cf_error *err)
{
    bool cleanup = name && strcmp(name, "cleanup") == 0;
    bool automatic = name && strcmp(name, "auto") == 0;
    memset(out, 0, sizeof *out);
    if (!cleanup && !automatic) {
        char q[QUOTE_MAX + 4];
        return CF_ERROR(err, CF_EINVAL, "unknown preset \"%s\"",
                        recipe__quote(q, sizeof q, name ? name : "(null)"));
    }
    if (cleanup) {
        /* The paper's final clean-up (method.md 5), its epsilons taken as
         * upper limits: at 0.001 the jump bounds often leave the nose
         * less room than that, which is then all the step may do. */
        add_step(out, RECIPE_UPPER, 0.001);
        add_step(out, RECIPE_LOWER, 0.01);
        add_step(out, RECIPE_LE, 0.001);
    } else {
        /* Step 3 of the paper (raise epsilon until the curvature is
         * clean) as a search per surface, then the LE section. The
         * counts suit transonic sections: a clean upper surface turns
         * its curvature a few times (nose, crest, roof, aft), the
         * aft-loaded lower one a couple more (the cusp). */
        add_goal_step(out, RECIPE_UPPER, AUTO_UPPER_EXTREMA);
        add_goal_step(out, RECIPE_LOWER, AUTO_LOWER_EXTREMA);
        add_step(out, RECIPE_LE, AUTO_LE_EPS);
    }
    snprintf(out->preset, sizeof out->preset, "%s", name);
    return CF_OK;
}

const char *
recipe_surface_name(enum recipe_surface surface)
{
    switch (surface) {
    case RECIPE_UPPER:
        return "upper";
    case RECIPE_LOWER:
        return "lower";
    case RECIPE_LE:
        return "le";
    }
    return "unknown";
}

const char *
recipe_method_name(enum recipe_method method)
{
    return (int)method >= 0 && (int)method < RECIPE_N_METHODS
               ? method_words[method]
               : "unknown";
}

void
recipe_step_set_time_limit(struct recipe_step *s, double ms)
{
    if (s->surface == RECIPE_LE)
        s->le.time_limit_ms = ms;
    else if (s->method == RECIPE_CFACS)
        s->surf.time_limit_ms = ms;
    else if (s->method == RECIPE_SMOOTHING_SPLINE)
        s->spline.time_limit_ms = ms;
    else
        s->cdisc.time_limit_ms = ms;
}

void
recipe_set_time_limit(struct recipe *r, double ms)
{
    for (int k = 0; r && k < r->n_steps; k++)
        recipe_step_set_time_limit(&r->steps[k], ms);
}
