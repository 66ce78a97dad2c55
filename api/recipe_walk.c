/*
 * recipe_walk.c - the table-driven object walk and the value checks of
 * recipe validation (recipe_int.h), and the error list of recipe.h.
 *
 * Every message quotes user text through recipe__quote and every pointer
 * is cut at a UTF-8 character boundary, so what is recorded stays valid
 * UTF-8 however long or odd the input is. No allocation, no state.
 */
#include "recipe_int.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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
    size_t need = lead < 0x80u    ? 1
                  : lead >= 0xF0u ? 4
                  : lead >= 0xE0u ? 3
                  : lead >= 0xC0u ? 2
                                  : 1;
    if (len - (i - 1) < need)
        s[i - 1] = '\0';
}

/* Copies src into dst (capacity cap), shortening it to QUOTE_MAX bytes at
 * a character boundary with "..." appended, for quoting in a message. */
const char *
recipe__quote(char *dst, size_t cap, const char *src)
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
void
recipe__ptr_key(char *out, const char *base, const char *key)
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
void
recipe__ptr_index(char *out, const char *base, int index)
{
    int n = snprintf(out, RECIPE_POINTER_SIZE, "%s/%d", base, index);
    if (n >= RECIPE_POINTER_SIZE)
        utf8_trim(out, RECIPE_POINTER_SIZE - 1);
}

/* "a string", "an array", ... for messages about a wrong type. */
const char *
recipe__type_name(const cJSON *v)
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
    int n =
        snprintf(e->pointer, sizeof e->pointer, "%s", pointer ? pointer : "");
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

void
recipe__add_limit(struct recipe_errors *errs, const char *pointer,
                  const char *fmt, ...)
{
    char msg[RECIPE_MESSAGE_SIZE];
    va_list ap;
    if (!errs)
        return;
    va_start(ap, fmt);
    int n = vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (n < 0)
        msg[0] = '\0';
    else if (n >= (int)sizeof msg)
        utf8_trim(msg, sizeof msg - 1);
    recipe_errors_add(errs, pointer, "%s", msg);
    errs->n_limit++;
}

int
recipe_errors_total(const struct recipe_errors *errs)
{
    return errs ? errs->count + errs->more : 0;
}

/* --------------------------------------------------------- value checks */

/* A finite number, or an error; false on error. */
bool
recipe__get_number(const cJSON *v, const char *ptr, const char *name,
                   struct recipe_errors *errs, double *out)
{
    if (!cJSON_IsNumber(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be a number, not %s.", name,
                          recipe__type_name(v));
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
void
recipe__get_positive(const cJSON *v, const char *ptr, const char *name,
                     struct recipe_errors *errs, double *out)
{
    double x;
    if (!recipe__get_number(v, ptr, name, errs, &x))
        return;
    if (x <= 0.0) {
        recipe_errors_add(errs, ptr, "\"%s\" must be greater than 0 (got %g).",
                          name, x);
        return;
    }
    *out = x;
}

/* A boolean into *out, or an error. */
void
recipe__get_bool(const cJSON *v, const char *ptr, const char *name,
                 struct recipe_errors *errs, bool *out)
{
    if (!cJSON_IsBool(v)) {
        recipe_errors_add(errs, ptr, "\"%s\" must be true or false, not %s.",
                          name, recipe__type_name(v));
        return;
    }
    *out = cJSON_IsTrue(v);
}

/* An integer lo..hi into *out, or an error. */
void
recipe__get_int(const cJSON *v, const char *ptr, const char *name, int lo,
                int hi, struct recipe_errors *errs, int *out)
{
    double x;
    if (!recipe__get_number(v, ptr, name, errs, &x))
        return;
    if (trunc(x) != x || x < lo || x > hi) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an integer from %d to "
                          "%d (got %g).",
                          name, lo, hi, x);
        return;
    }
    *out = (int)x;
}

/* Index of v's string among the NULL-terminated words, or -1 with an
 * error listing them as `choices`. */
int
recipe__get_word(const cJSON *v, const char *ptr, const char *name,
                 const char *const *words, const char *choices,
                 struct recipe_errors *errs)
{
    char q[QUOTE_MAX + 4];
    if (!cJSON_IsString(v) || !v->valuestring) {
        recipe_errors_add(errs, ptr, "\"%s\" must be %s, not %s.", name,
                          choices, recipe__type_name(v));
        return -1;
    }
    for (int i = 0; words[i]; i++)
        if (strcmp(v->valuestring, words[i]) == 0)
            return i;
    recipe_errors_add(errs, ptr, "\"%s\" must be %s, not \"%s\".", name,
                      choices, recipe__quote(q, sizeof q, v->valuestring));
    return -1;
}

/* ------------------------------------------------------- shared fields */

bool
recipe__get_epsilon(const cJSON *v, const char *ptr, const char *name,
                    struct recipe_errors *errs, double *out)
{
    double x;
    if (!recipe__get_number(v, ptr, name, errs, &x))
        return false;
    if (!(x > 0.0 && x <= 100.0)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be greater than 0 and at "
                          "most 100 percent of chord (got %g).",
                          name, x);
        return false;
    }
    *out = x;
    return true;
}

void
recipe__get_segment(const cJSON *v, const char *ptr, const char *name,
                    struct recipe_errors *errs, double *x_start, double *x_end)
{
    char p[RECIPE_POINTER_SIZE];
    double x[2];
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != 2) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an array of two numbers "
                          "[x_start, x_end].",
                          name);
        return;
    }
    bool ok = true;
    for (int i = 0; i < 2; i++) {
        recipe__ptr_index(p, ptr, i);
        if (!recipe__get_number(cJSON_GetArrayItem(v, i), p,
                                i ? "x_end" : "x_start", errs, &x[i])) {
            ok = false;
        } else if (x[i] < 0.0 || x[i] > 1.0) {
            recipe_errors_add(errs, p,
                              "Segment end %g lies outside the chord "
                              "[0, 1].",
                              x[i]);
            ok = false;
        }
    }
    if (ok && !(x[0] < x[1])) {
        recipe_errors_add(errs, ptr,
                          "Segment start %g must be less than its "
                          "end %g.",
                          x[0], x[1]);
    } else if (ok) {
        *x_start = x[0];
        *x_end = x[1];
    }
}

void
recipe__get_stations(const cJSON *v, const char *ptr, const char *name,
                     struct recipe_errors *errs, double *stations, int *n_out)
{
    char p[RECIPE_POINTER_SIZE];
    if (!cJSON_IsArray(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an array of stations, "
                          "not %s.",
                          name, recipe__type_name(v));
        return;
    }
    int n = cJSON_GetArraySize(v), i = 0;
    if (n > CF_MAX_STATIONS)
        recipe__add_limit(errs, ptr,
                          "\"%s\" lists %d stations; at most %d "
                          "are allowed.",
                          name, n, CF_MAX_STATIONS);
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        double x;
        recipe__ptr_index(p, ptr, i);
        if (!recipe__get_number(it, p, "station", errs, &x))
            continue;
        if (!(x > 0.0 && x < 1.0)) {
            recipe_errors_add(errs, p,
                              "A thickness station must lie strictly "
                              "between 0 and 1 (got %g).",
                              x);
            continue;
        }
        bool repeated = false;
        for (int j = 0; j < *n_out && !repeated; j++)
            repeated = stations[j] == x;
        if (repeated)
            recipe_errors_add(errs, p,
                              "Thickness station %g is listed more "
                              "than once.",
                              x);
        else if (*n_out < CF_MAX_STATIONS)
            stations[(*n_out)++] = x;
    }
}

void
recipe__get_knots(const cJSON *v, const char *ptr, const char *name,
                  struct recipe_errors *errs, enum cf_knot_reduction *mode,
                  int *n0)
{
    if (cJSON_IsString(v) && v->valuestring &&
        strcmp(v->valuestring, "auto") == 0) {
        *mode = CF_KNOTS_AUTO;
    } else if (cJSON_IsString(v) && v->valuestring &&
               strcmp(v->valuestring, "off") == 0) {
        *mode = CF_KNOTS_OFF;
    } else if (cJSON_IsNumber(v) && isfinite(v->valuedouble) &&
               v->valuedouble >= 1.0 && v->valuedouble <= RECIPE_N0_MAX &&
               trunc(v->valuedouble) == v->valuedouble) {
        *mode = CF_KNOTS_FIXED;
        *n0 = (int)v->valuedouble;
    } else {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be \"auto\", \"off\" or an "
                          "integer n0 from 1 to %d.",
                          name, RECIPE_N0_MAX);
    }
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
unsigned
recipe__walk_object(const cJSON *obj, const char *ptr,
                    const struct field_spec *spec, int n_spec, unsigned allow,
                    const char *kind, void *target, struct recipe_errors *errs)
{
    unsigned seen = 0;
    char p[RECIPE_POINTER_SIZE], q[QUOTE_MAX + 4];
    for (const cJSON *m = obj->child; m; m = m->next) {
        const char *key = m->string ? m->string : "";
        recipe__ptr_key(p, ptr, key);
        int k = find_spec(spec, n_spec, key);
        if (k < 0) {
            recipe_errors_add(errs, p, "Unknown field \"%s\" in %s.",
                              recipe__quote(q, sizeof q, key), kind);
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

/* ------------------------------------------------------------ target */

static void
parse_max_extrema(const cJSON *v, const char *ptr, const char *name,
                  void *target, struct recipe_errors *errs)
{
    struct recipe_target *t = target;
    recipe__get_int(v, ptr, name, 0, RECIPE_MAX_EXTREMA, errs, &t->max_extrema);
}

/* "monotone": [[x_a, x_b], ...], each a segment of the chord. */
static void
parse_monotone(const cJSON *v, const char *ptr, const char *name, void *target,
               struct recipe_errors *errs)
{
    struct recipe_target *t = target;
    char p[RECIPE_POINTER_SIZE];
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) == 0) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be a non-empty array of [x_a, x_b] "
                          "ranges, not %s.",
                          name, recipe__type_name(v));
        return;
    }
    int n = cJSON_GetArraySize(v), i = 0;
    if (n > RECIPE_MAX_MONOTONE) {
        recipe__add_limit(errs, ptr,
                          "\"%s\" holds %d ranges; at most %d are allowed.",
                          name, n, RECIPE_MAX_MONOTONE);
        return;
    }
    for (const cJSON *it = v->child; it; it = it->next, i++) {
        double a = -1.0, b = -1.0;
        recipe__ptr_index(p, ptr, i);
        recipe__get_segment(it, p, "monotone range", errs, &a, &b);
        if (a >= 0.0) {
            t->monotone[t->n_monotone][0] = a;
            t->monotone[t->n_monotone][1] = b;
            t->n_monotone++;
        }
    }
}

static void
parse_accept_bounds(const cJSON *v, const char *ptr, const char *name,
                    void *target, struct recipe_errors *errs)
{
    struct recipe_target *t = target;
    recipe__get_bool(v, ptr, name, errs, &t->accept_bounds);
}

static const struct field_spec target_fields[] = {
    {"max_extrema", 1u, parse_max_extrema},
    {"monotone", 1u, parse_monotone},
    {"accept_bounds", 1u, parse_accept_bounds},
};

bool
recipe__get_target(const cJSON *v, const char *ptr, const char *name,
                   struct recipe_errors *errs, struct recipe_target *out)
{
    if (!cJSON_IsObject(v)) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" must be an object with \"max_extrema\" "
                          "and/or \"monotone\", not %s.",
                          name, recipe__type_name(v));
        return false;
    }
    int before = recipe_errors_total(errs);
    unsigned seen = recipe__walk_object(v, ptr, target_fields, 3, 1u,
                                        "a \"target\"", out, errs);
    if (recipe_errors_total(errs) != before)
        return false;
    if ((seen & 3u) == 0u) {
        recipe_errors_add(errs, ptr,
                          "\"%s\" holds no goal: give \"max_extrema\" "
                          "(most curvature extrema in the segment) or "
                          "\"monotone\" ranges.",
                          name);
        return false;
    }
    return true;
}
