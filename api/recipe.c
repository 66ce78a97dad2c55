/*
 * recipe.c - validation of smoothing recipes (recipe.h, method.md 5).
 *
 * Design: every JSON object (recipe, step, thickness) is walked once in
 * document order against a table of known fields. The walk itself reports
 * unknown fields, repeated fields (cJSON keeps duplicate keys as siblings;
 * only the first occurrence is used) and fields that do not apply to the
 * step's surface; each table entry's parser reports type and range errors
 * of its value. Nothing stops at an error, so one pass yields all of them.
 * A step's surface is looked up before its walk so that applicability can
 * be judged in the same pass. No allocation: drafts live on the stack.
 */
#include "recipe.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Bytes of a user-supplied name or value quoted in a message. */
#define QUOTE_MAX 40
/* Field applicability bits of a step (struct field_spec.where). */
#define FOR_SURF 0x1u /* upper and lower steps */
#define FOR_LE 0x2u   /* LE section steps */
#define FOR_ANY (FOR_SURF | FOR_LE)
/* Largest fixed n0 accepted here; the real bound (n - 4) needs the data. */
#define N0_MAX (CF_MAX_POINTS - 4)

/* Parses one field value found at pointer ptr into target. */
typedef void field_fn(const cJSON *v, const char *ptr, const char *name,
                      void *target, struct recipe_errors *errs);

/* A known field of an object. */
struct field_spec {
    const char *name; /* key, compared case-sensitively */
    unsigned where;   /* FOR_* bits: kinds of object it applies to */
    field_fn *parse;  /* validates and stores the value */
};

/* A step being validated: both settings are filled, one is kept. */
struct step_draft {
    struct cf_surface_settings surf; /* filled for any surface */
    struct cf_le_settings le;        /* filled for any surface */
    enum recipe_surface surface;     /* valid when has_surface */
    bool has_surface;                /* "surface" parsed successfully */
    enum recipe_method method;       /* "method", default cfacs */
};

/* ---------------------------------------------------------------- text */

/* Cuts s (of length len) back so it does not end in a partial UTF-8
 * sequence; used after any truncation so messages stay valid UTF-8. */
static void
utf8_trim(char *s, size_t len)
{
    size_t i = len, back = 0;
    while (i > 0 && back < 4 && ((unsigned char)s[i - 1] & 0xC0u) == 0x80u) {
        i--;
        back++;
    }
    if (i == 0)
        return;
    unsigned char lead = (unsigned char)s[i - 1];
    size_t need = lead < 0x80u ? 1 : lead >= 0xF0u ? 4 : lead >= 0xE0u ? 3
                                                   : lead >= 0xC0u ? 2 : 1;
    if (len - (i - 1) < need)
        s[i - 1] = '\0';
}

/* Copies src into dst (capacity cap), shortening it to QUOTE_MAX bytes at
 * a character boundary with "..." appended, for quoting in a message. */
static const char *
quote(char *dst, size_t cap, const char *src)
{
    size_t n = strlen(src);
    if (n <= QUOTE_MAX && n < cap) {
        memcpy(dst, src, n + 1);
        return dst;
    }
    n = QUOTE_MAX < cap - 4 ? QUOTE_MAX : cap - 4;
    memcpy(dst, src, n);
    dst[n] = '\0';
    utf8_trim(dst, n);
    n = strlen(dst);
    memcpy(dst + n, "...", 4);
    return dst;
}

/* Writes base + "/" + key into out with key escaped per RFC 6901 ('~' as
 * "~0", '/' as "~1"), truncating at a character boundary if too long. */
static void
ptr_key(char *out, const char *base, const char *key)
{
    size_t cap = RECIPE_POINTER_SIZE, n = strlen(base);
    if (n > cap - 2)
        n = cap - 2;
    memcpy(out, base, n);
    out[n++] = '/';
    for (const char *k = key; *k && n < cap - 1; k++) {
        const char *esc = *k == '~' ? "~0" : *k == '/' ? "~1" : NULL;
        if (esc && n + 2 > cap - 1)
            break;
        if (esc) {
            out[n++] = esc[0];
            out[n++] = esc[1];
        } else {
            out[n++] = *k;
        }
    }
    out[n] = '\0';
    utf8_trim(out, n);
}

/* Writes base + "/" + index into out. */
static void
ptr_index(char *out, const char *base, int index)
{
    int n = snprintf(out, RECIPE_POINTER_SIZE, "%s/%d", base, index);
    if (n >= RECIPE_POINTER_SIZE)
        utf8_trim(out, RECIPE_POINTER_SIZE - 1);
}

/* "a string", "an array", ... for messages about a wrong type. */
static const char *
type_name(const cJSON *v)
{
    if (cJSON_IsString(v))
        return "a string";
    if (cJSON_IsNumber(v))
        return "a number";
    if (cJSON_IsBool(v))
        return "a boolean";
    if (cJSON_IsNull(v))
        return "null";
    if (cJSON_IsArray(v))
        return "an array";
    if (cJSON_IsObject(v))
        return "an object";
    return "an invalid value";
}

/* ------------------------------------------------------------ error list */

void
recipe_errors_init(struct recipe_errors *errs)
{
    if (errs)
        memset(errs, 0, sizeof *errs);
}

void
recipe_errors_add(struct recipe_errors *errs, const char *pointer,
                  const char *fmt, ...)
{
    if (!errs)
        return;
    if (errs->count >= RECIPE_MAX_ERRORS) {
        errs->more++;
        return;
    }
    struct recipe_error *e = &errs->e[errs->count++];
    int n = snprintf(e->pointer, sizeof e->pointer, "%s",
                     pointer ? pointer : "");
    if (n >= (int)sizeof e->pointer)
        utf8_trim(e->pointer, sizeof e->pointer - 1);
    va_list ap;
    va_start(ap, fmt);
    n = vsnprintf(e->message, sizeof e->message, fmt, ap);
    va_end(ap);
    if (n < 0)
        e->message[0] = '\0';
    else if (n >= (int)sizeof e->message)
        utf8_trim(e->message, sizeof e->message - 1);
}

int
recipe_errors_total(const struct recipe_errors *errs)
{
    return errs ? errs->count + errs->more : 0;
}

/* --------------------------------------------------------- value checks */

/* A finite number, or an error; false on error. */
static bool
get_number(const cJSON *v, const char *ptr, const char *name,
           struct recipe_errors *errs, double *out)
{
    if (!cJSON_IsNumber(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be a number, not %s.", name,
                          type_name(v));
        return false;
    }
    if (!isfinite(v->valuedouble)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be a finite number.", name);
        return false;
    }
    *out = v->valuedouble;
    return true;
}

/* A finite number > 0 into *out, or an error. */
static void
get_positive(const cJSON *v, const char *ptr, const char *name,
             struct recipe_errors *errs, double *out)
{
    double x;
    if (!get_number(v, ptr, name, errs, &x))
        return;
    if (x <= 0.0) {
        recipe_errors_add(errs, ptr, "\"%s\" must be greater than 0 (got %g).",
                          name, x);
        return;
    }
    *out = x;
}

/* A boolean into *out, or an error. */
static void
get_bool(const cJSON *v, const char *ptr, const char *name,
         struct recipe_errors *errs, bool *out)
{
    if (!cJSON_IsBool(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be true or false, not %s.",
                          name, type_name(v));
        return;
    }
    *out = cJSON_IsTrue(v);
}

/* Index of v's string among the NULL-terminated words, or -1 with an
 * error listing them as `choices`. */
static int
get_word(const cJSON *v, const char *ptr, const char *name,
         const char *const *words, const char *choices,
         struct recipe_errors *errs)
{
    char q[QUOTE_MAX + 4];
    if (!cJSON_IsString(v) || !v->valuestring) {
        recipe_errors_add(errs, ptr, "\"%s\" must be %s, not %s.", name,
                          choices, type_name(v));
        return -1;
    }
    for (int i = 0; words[i]; i++)
        if (strcmp(v->valuestring, words[i]) == 0)
            return i;
    recipe_errors_add(errs, ptr, "\"%s\" must be %s, not \"%s\".", name,
                      choices, quote(q, sizeof q, v->valuestring));
    return -1;
}

/* ---------------------------------------------------------- object walk */

static int
find_spec(const struct field_spec *spec, int n_spec, const char *key)
{
    for (int k = 0; k < n_spec; k++)
        if (strcmp(spec[k].name, key) == 0)
            return k;
    return -1;
}

/* Walks obj's members in order (ptr is obj's pointer), parsing known
 * fields allowed by `allow` and reporting the rest. kind names the object
 * in messages ("a step", "an \"le\" step"). Returns the bit set of fields
 * present (1u << table index), repeated ones counted once. */
static unsigned
walk_object(const cJSON *obj, const char *ptr, const struct field_spec *spec,
            int n_spec, unsigned allow, const char *kind, void *target,
            struct recipe_errors *errs)
{
    unsigned seen = 0;
    char p[RECIPE_POINTER_SIZE], q[QUOTE_MAX + 4];
    for (const cJSON *m = obj->child; m; m = m->next) {
        const char *key = m->string ? m->string : "";
        ptr_key(p, ptr, key);
        int k = find_spec(spec, n_spec, key);
        if (k < 0) {
            recipe_errors_add(errs, p, "Unknown field \"%s\" in %s.",
                              quote(q, sizeof q, key), kind);
        } else if (seen & (1u << k)) {
            recipe_errors_add(errs, p,
                              "Field \"%s\" appears more than once in %s.",
                              spec[k].name, kind);
        } else {
            seen |= 1u << k;
            if (spec[k].where & allow)
                spec[k].parse(m, p, spec[k].name, target, errs);
            else
                recipe_errors_add(errs, p, "Field \"%s\" does not apply to %s.",
                                  spec[k].name, kind);
        }
    }
    return seen;
}

/* ------------------------------------------------------- thickness */

static void
parse_at(const cJSON *v, const char *ptr, const char *name, void *target,
         struct recipe_errors *errs)
{
    struct cf_surface_settings *s = target;
    char p[RECIPE_POINTER_SIZE];
    if (!cJSON_IsArray(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be an array of stations, "
                          "not %s.", name, type_name(v));
        return;
    }
    int n = cJSON_GetArraySize(v), i = 0;
    if (n > CF_MAX_STATIONS)
        recipe_errors_add(errs, ptr, "\"%s\" lists %d stations; at most %d "
                          "are allowed.", name, n, CF_MAX_STATIONS);
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        double x;
        ptr_index(p, ptr, i);
        if (!get_number(it, p, "station", errs, &x))
            continue;
        if (!(x > 0.0 && x < 1.0)) {
            recipe_errors_add(errs, p, "A thickness station must lie strictly "
                              "between 0 and 1 (got %g).", x);
            continue;
        }
        bool repeated = false;
        for (int j = 0; j < s->n_stations && !repeated; j++)
            repeated = s->stations[j] == x;
        if (repeated)
            recipe_errors_add(errs, p, "Thickness station %g is listed more "
                              "than once.", x);
        else if (s->n_stations < CF_MAX_STATIONS)
            s->stations[s->n_stations++] = x;
    }
}

static void
parse_max(const cJSON *v, const char *ptr, const char *name, void *target,
          struct recipe_errors *errs)
{
    struct cf_surface_settings *s = target;
    get_bool(v, ptr, name, errs, &s->thickness_max);
}

static void
parse_mode(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    static const char *const words[] = {"nearest", "exact", NULL};
    struct cf_surface_settings *s = target;
    int w = get_word(v, ptr, name, words, "\"nearest\" or \"exact\"", errs);
    if (w >= 0)
        s->thickness_mode = w == 0 ? CF_THICKNESS_NEAREST : CF_THICKNESS_EXACT;
}

static const struct field_spec thickness_fields[] = {
    {"at", FOR_ANY, parse_at},
    {"max", FOR_ANY, parse_max},
    {"mode", FOR_ANY, parse_mode},
};

/* -------------------------------------------------------- step fields */

static void
parse_surface(const cJSON *v, const char *ptr, const char *name,
              void *target, struct recipe_errors *errs)
{
    static const char *const words[] = {"upper", "lower", "le", NULL};
    struct step_draft *d = target;
    int w = get_word(v, ptr, name, words, "\"upper\", \"lower\" or \"le\"",
                     errs);
    if (w >= 0) {
        d->surface = (enum recipe_surface)w;
        d->has_surface = true;
    }
}

static void
parse_epsilon(const cJSON *v, const char *ptr, const char *name,
              void *target, struct recipe_errors *errs)
{
    struct step_draft *d = target;
    double x;
    if (!get_number(v, ptr, name, errs, &x))
        return;
    if (!(x > 0.0 && x <= 100.0)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be greater than 0 and at "
                          "most 100 percent of chord (got %g).", name, x);
        return;
    }
    d->surf.epsilon = x;
    d->le.epsilon = x;
}

static void
parse_segment(const cJSON *v, const char *ptr, const char *name,
              void *target, struct recipe_errors *errs)
{
    struct step_draft *d = target;
    char p[RECIPE_POINTER_SIZE];
    double x[2];
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != 2) {
        recipe_errors_add(errs, ptr, "\"%s\" must be an array of two numbers "
                          "[x_start, x_end].", name);
        return;
    }
    bool ok = true;
    for (int i = 0; i < 2; i++) {
        ptr_index(p, ptr, i);
        if (!get_number(cJSON_GetArrayItem(v, i), p, i ? "x_end" : "x_start",
                        errs, &x[i])) {
            ok = false;
        } else if (x[i] < 0.0 || x[i] > 1.0) {
            recipe_errors_add(errs, p, "Segment end %g lies outside the chord "
                              "[0, 1].", x[i]);
            ok = false;
        }
    }
    if (ok && !(x[0] < x[1]))
        recipe_errors_add(errs, ptr, "Segment start %g must be less than its "
                          "end %g.", x[0], x[1]);
    else if (ok) {
        d->surf.x_start = x[0];
        d->surf.x_end = x[1];
    }
}

static void
parse_thickness(const cJSON *v, const char *ptr, const char *name,
                void *target, struct recipe_errors *errs)
{
    struct step_draft *d = target;
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be an object with \"at\", "
                          "\"max\" and \"mode\", not %s.", name, type_name(v));
        return;
    }
    int before = recipe_errors_total(errs);
    walk_object(v, ptr, thickness_fields,
                (int)(sizeof thickness_fields / sizeof thickness_fields[0]),
                FOR_ANY, "\"thickness\"", &d->surf, errs);
    if (recipe_errors_total(errs) == before && d->surf.n_stations == 0 &&
        !d->surf.thickness_max)
        recipe_errors_add(errs, ptr, "\"%s\" holds no station: give \"at\" "
                          "stations or \"max\": true.", name);
}

static void
parse_knots(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct step_draft *d = target;
    if (cJSON_IsString(v) && v->valuestring &&
        strcmp(v->valuestring, "auto") == 0) {
        d->surf.knot_reduction = CF_KNOTS_AUTO;
    } else if (cJSON_IsString(v) && v->valuestring &&
               strcmp(v->valuestring, "off") == 0) {
        d->surf.knot_reduction = CF_KNOTS_OFF;
    } else if (cJSON_IsNumber(v) && isfinite(v->valuedouble) &&
               v->valuedouble >= 1.0 && v->valuedouble <= N0_MAX &&
               trunc(v->valuedouble) == v->valuedouble) {
        d->surf.knot_reduction = CF_KNOTS_FIXED;
        d->surf.n0 = (int)v->valuedouble;
    } else {
        recipe_errors_add(errs, ptr, "\"%s\" must be \"auto\", \"off\" or an "
                          "integer n0 from 1 to %d.", name, N0_MAX);
    }
}

static void
parse_tau0(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    struct step_draft *d = target;
    get_positive(v, ptr, name, errs, &d->surf.tau0);
}

static void
parse_tau(const cJSON *v, const char *ptr, const char *name, void *target,
          struct recipe_errors *errs)
{
    static const char *const words[] = {"paper", "uniform", NULL};
    struct step_draft *d = target;
    int w = get_word(v, ptr, name, words, "\"paper\" or \"uniform\"", errs);
    if (w >= 0)
        d->surf.tau = w == 0 ? CF_TAU_PAPER : CF_TAU_UNIFORM;
}

static void
parse_alpha_bar(const cJSON *v, const char *ptr, const char *name,
                void *target, struct recipe_errors *errs)
{
    struct step_draft *d = target;
    get_positive(v, ptr, name, errs, &d->surf.alpha_bar);
}

static void
parse_beta(const cJSON *v, const char *ptr, const char *name, void *target,
           struct recipe_errors *errs)
{
    struct step_draft *d = target;
    get_positive(v, ptr, name, errs, &d->le.beta);
}

static void
parse_delta(const cJSON *v, const char *ptr, const char *name, void *target,
            struct recipe_errors *errs)
{
    struct step_draft *d = target;
    get_positive(v, ptr, name, errs, &d->le.delta);
}

static void
parse_fix_le(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    struct step_draft *d = target;
    get_bool(v, ptr, name, errs, &d->le.fix_le_point);
}

/* "cfacs" is implemented; the method.md 6 baselines are known but not yet
 * available, which gets its own message. */
static void
parse_method(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    static const char *const words[] = {"cfacs", "smoothing_spline", "cdisc",
                                        NULL};
    struct step_draft *d = target;
    int w = get_word(v, ptr, name, words,
                     "\"cfacs\", \"smoothing_spline\" or \"cdisc\"", errs);
    if (w == 0)
        d->method = RECIPE_CFACS;
    else if (w > 0)
        recipe_errors_add(errs, ptr, "Method \"%s\" is not available yet; "
                          "only \"cfacs\" is implemented.", words[w]);
}

/* Table indices the step parser refers to. */
enum { F_SURFACE = 0, F_EPSILON = 1 };

static const struct field_spec step_fields[] = {
    [F_SURFACE] = {"surface", FOR_ANY, parse_surface},
    [F_EPSILON] = {"epsilon", FOR_ANY, parse_epsilon},
    {"segment", FOR_SURF, parse_segment},
    {"thickness", FOR_SURF, parse_thickness},
    {"knot_reduction", FOR_SURF, parse_knots},
    {"tau0", FOR_SURF, parse_tau0},
    {"tau", FOR_SURF, parse_tau},
    {"alpha_bar", FOR_SURF, parse_alpha_bar},
    {"beta", FOR_LE, parse_beta},
    {"delta", FOR_LE, parse_delta},
    {"fix_le_point", FOR_LE, parse_fix_le},
    {"method", FOR_ANY, parse_method},
};

#define N_STEP_FIELDS ((int)(sizeof step_fields / sizeof step_fields[0]))
_Static_assert(N_STEP_FIELDS <= 32, "field bits must fit an unsigned");

/* ------------------------------------------------------------- steps */

/* The surface of a step object, looked up quietly (the walk reports a bad
 * one) so that field applicability is known before the walk. */
static bool
step_surface(const cJSON *step, enum recipe_surface *out)
{
    for (const cJSON *m = step->child; m; m = m->next) {
        if (!m->string || strcmp(m->string, "surface") != 0)
            continue;
        if (!cJSON_IsString(m) || !m->valuestring)
            return false;
        if (strcmp(m->valuestring, "upper") == 0)
            *out = RECIPE_UPPER;
        else if (strcmp(m->valuestring, "lower") == 0)
            *out = RECIPE_LOWER;
        else if (strcmp(m->valuestring, "le") == 0)
            *out = RECIPE_LE;
        else
            return false;
        return true;
    }
    return false;
}

/* Validates one step object at ptr into *out (defined even on error). */
static void
parse_step(const cJSON *step, const char *ptr, struct recipe_step *out,
           struct recipe_errors *errs)
{
    static const char *const kinds[] = {"an \"upper\" step", "a \"lower\" step",
                                        "an \"le\" step"};
    char p[RECIPE_POINTER_SIZE];
    struct step_draft d = {.method = RECIPE_CFACS};
    cf_surface_settings_default(&d.surf);
    cf_le_settings_default(&d.le);
    memset(out, 0, sizeof *out);
    if (!cJSON_IsObject(step)) {
        recipe_errors_add(errs, ptr, "A step must be an object, not %s.",
                          type_name(step));
        return;
    }
    enum recipe_surface sf = RECIPE_UPPER;
    bool known = step_surface(step, &sf);
    unsigned allow = !known ? FOR_ANY : sf == RECIPE_LE ? FOR_LE : FOR_SURF;
    unsigned seen = walk_object(step, ptr, step_fields, N_STEP_FIELDS, allow,
                                known ? kinds[sf] : "a step", &d, errs);
    if (!(seen & (1u << F_SURFACE))) {
        ptr_key(p, ptr, "surface");
        recipe_errors_add(errs, p, "Field \"surface\" is required: \"upper\", "
                          "\"lower\" or \"le\".");
    }
    if (!(seen & (1u << F_EPSILON))) {
        ptr_key(p, ptr, "epsilon");
        recipe_errors_add(errs, p, "Field \"epsilon\" is required: the target "
                          "change in percent of chord.");
    }
    out->surface = d.surface;
    out->method = d.method;
    if (d.surface == RECIPE_LE) {
        out->le = d.le;
    } else {
        out->surf = d.surf;
        out->surf.surface = d.surface == RECIPE_LOWER ? CF_LOWER : CF_UPPER;
    }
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
        recipe_errors_add(errs, ptr, "\"%s\" must be an array of step "
                          "objects, not %s.", name, type_name(v));
        return;
    }
    int n = cJSON_GetArraySize(v), i = 0;
    if (n == 0)
        recipe_errors_add(errs, ptr, "\"%s\" must hold at least one step.",
                          name);
    if (n > RECIPE_MAX_STEPS)
        recipe_errors_add(errs, ptr, "\"%s\" holds %d steps; at most %d are "
                          "allowed.", name, n, RECIPE_MAX_STEPS);
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        ptr_index(p, ptr, i);
        parse_step(it, p, i < RECIPE_MAX_STEPS ? &r->steps[i] : &scratch,
                   errs);
    }
    r->n_steps = n < RECIPE_MAX_STEPS ? n : RECIPE_MAX_STEPS;
}

static void
parse_preset(const cJSON *v, const char *ptr, const char *name, void *target,
             struct recipe_errors *errs)
{
    static const char *const words[] = {"cleanup", NULL};
    struct recipe *r = target;
    int w = get_word(v, ptr, name, words, "a known preset (\"cleanup\")", errs);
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
    int before = recipe_errors_total(errs);
    memset(out, 0, sizeof *out);
    if (!cJSON_IsObject(json)) {
        recipe_errors_add(errs, prefix, "A recipe must be an object with "
                          "\"steps\" or \"preset\", not %s.",
                          json ? type_name(json) : "nothing");
        return CF_EINVAL;
    }
    unsigned seen = walk_object(json, prefix, recipe_fields, 2, FOR_ANY,
                                "a recipe", out, errs);
    if (seen == 3u)
        recipe_errors_add(errs, prefix, "A recipe gives either \"steps\" or "
                          "\"preset\", not both.");
    else if (seen == 0u)
        recipe_errors_add(errs, prefix, "A recipe needs \"steps\" (a list of "
                          "steps) or \"preset\" (\"cleanup\").");
    if (recipe_errors_total(errs) == before && out->preset[0]) {
        char name[RECIPE_PRESET_SIZE]; /* out is reset by the expansion */
        struct cf_error e;             /* cannot fail: name was checked */
        memcpy(name, out->preset, sizeof name);
        if (recipe_preset(name, out, &e) != CF_OK)
            recipe_errors_add(errs, prefix, "%s", e.msg);
    }
    if (recipe_errors_total(errs) != before) {
        memset(out, 0, sizeof *out);
        return CF_EINVAL;
    }
    return CF_OK;
}

/* ----------------------------------------------------------- presets */

/* The presets recipe_preset expands, for listing (GET /v1/presets). */
static const struct {
    const char *name;        /* as recipe_preset takes it */
    const char *description; /* one sentence */
} preset_table[] = {
    {"cleanup", "The paper's final clean-up: an upper full-chord step with "
                "epsilon 0.001, a lower full-chord step with 0.01 and an LE "
                "section step with 0.001, all else default."},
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

/* Appends a full-chord step with default settings. */
static void
add_step(struct recipe *r, enum recipe_surface surface, double epsilon)
{
    struct recipe_step *s = &r->steps[r->n_steps++];
    memset(s, 0, sizeof *s);
    s->surface = surface;
    s->method = RECIPE_CFACS;
    if (surface == RECIPE_LE) {
        cf_le_settings_default(&s->le);
        s->le.epsilon = epsilon;
    } else {
        cf_surface_settings_default(&s->surf);
        s->surf.surface = surface == RECIPE_LOWER ? CF_LOWER : CF_UPPER;
        s->surf.epsilon = epsilon;
    }
}

enum cf_status
recipe_preset(const char *name, struct recipe *out, struct cf_error *err)
{
    if (!name || strcmp(name, "cleanup") != 0) {
        char q[QUOTE_MAX + 4];
        memset(out, 0, sizeof *out);
        return CF_ERROR(err, CF_EINVAL, "unknown preset \"%s\"",
                        quote(q, sizeof q, name ? name : "(null)"));
    }
    memset(out, 0, sizeof *out);
    /* The paper's final clean-up (method.md 5). */
    add_step(out, RECIPE_UPPER, 0.001);
    add_step(out, RECIPE_LOWER, 0.01);
    add_step(out, RECIPE_LE, 0.001);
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
    return method == RECIPE_CFACS ? "cfacs" : "unknown";
}
