/*
 * airfoil_json.c - airfoil objects from JSON (airfoil_json.h, method.md 1)
 * and the bounded parsing of JSON documents.
 *
 * Design: the airfoil object is walked once against a table of known
 * fields, which reports unknown and repeated keys (cJSON keeps duplicates
 * as siblings; the first occurrence is used) and remembers each field.
 * Every form that is present is then validated into its own scratch
 * struct airfoil_io_data, so that one call reports the errors of all of
 * them; only when no error was recorded is the one form moved into the
 * output. A context counts this call's errors, how many were size limits,
 * and whether memory ran out, which gives the status. The Selig split
 * mirrors split_selig() in airfoil_io.c (which is static there).
 */
#include "api/airfoil_json.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Bytes of a user-supplied key or value quoted in a message. */
#define QUOTE_MAX 40
/* Size of a quote buffer: QUOTE_MAX bytes, "..." and the NUL. */
#define QUOTE_SIZE (QUOTE_MAX + 4)
/* Most points of a "coordinates" contour: two full surfaces sharing
 * the LE point. */
#define CONTOUR_MAX                                                            \
    (AIRFOIL_IO_MAX_POINTS - 1) /* both surfaces share
                                                * the LE point */

/* The known fields of an airfoil object. */
enum field_id {
    F_COORDINATES,
    F_UPPER,
    F_LOWER,
    F_TEXT,
    F_FORMAT,
    F_NAME,
    F_NORMALIZE,
    F_COUNT
};

static const char *const field_names[F_COUNT] = {
    [F_COORDINATES] = "coordinates",
    [F_UPPER] = "upper",
    [F_LOWER] = "lower",
    [F_TEXT] = "text",
    [F_FORMAT] = "format",
    [F_NAME] = "name",
    [F_NORMALIZE] = "normalize",
};

/* What one airfoil_json_parse call has recorded. */
struct ctx {
    struct recipe_errors *errs; /* the caller's list (may be NULL) */
    int n_errors;               /* errors recorded by this call */
    int n_limit;                /* of which size-limit errors */
    bool nomem;                 /* an allocation failed */
};

/* Points of one JSON array, in array order. */
struct pts {
    double *x; /* abscissae (malloc'd) */
    double *y; /* ordinates (malloc'd) */
    size_t n;  /* number of points */
};

/* ---------------------------------------------------------------- text */

/* Largest length <= n that does not cut s (of length >= n) inside a UTF-8
 * sequence. */
static size_t
utf8_cut(const char *s, size_t n, size_t len)
{
    while (n > 0 && n < len && ((unsigned char)s[n] & 0xC0u) == 0x80u)
        n--;
    return n;
}

/* Copies s into dst (QUOTE_SIZE bytes), shortened to QUOTE_MAX bytes at a
 * character boundary with "..." appended, for quoting in a message. */
static const char *
quote(char *dst, const char *s)
{
    size_t len = strlen(s),
           n = utf8_cut(s, len < QUOTE_MAX ? len : QUOTE_MAX, len);

    memcpy(dst, s, n);
    if (n < len) {
        memcpy(dst + n, "...", 3);
        n += 3;
    }
    dst[n] = '\0';
    return dst;
}

/* Writes base + "/" + key into out (RECIPE_POINTER_SIZE bytes) with key
 * escaped per RFC 6901 ('~' as "~0", '/' as "~1"), truncated at a
 * character boundary when too long. */
static void
ptr_key(char *out, const char *base, const char *key)
{
    size_t cap = RECIPE_POINTER_SIZE, n = strlen(base), klen = strlen(key);
    size_t i;

    n = utf8_cut(base, n > cap - 2 ? cap - 2 : n, n);
    memcpy(out, base, n);
    out[n++] = '/';
    for (i = 0; i < klen && n < cap - 1; i++) {
        if (key[i] == '~' || key[i] == '/') {
            if (n + 2 > cap - 1)
                break;
            out[n++] = '~';
            out[n++] = key[i] == '~' ? '0' : '1';
        } else {
            out[n++] = key[i];
        }
    }
    /* Cut: do not end inside a character. Escapes are ASCII, so the
     * bytes of a multi-byte character were copied one to one. */
    while (i < klen && i > 0 && ((unsigned char)key[i] & 0xC0u) == 0x80u) {
        i--;
        n--;
    }
    out[n] = '\0';
}

/* Writes base + "/" + index into out (RECIPE_POINTER_SIZE bytes). */
static void
ptr_index(char *out, const char *base, size_t index)
{
    char tail[32];
    size_t n = strlen(base), t;

    t = (size_t)snprintf(tail, sizeof tail, "/%zu", index);
    if (n + t >= RECIPE_POINTER_SIZE)
        n = utf8_cut(base, RECIPE_POINTER_SIZE - 1 - t, n);
    memcpy(out, base, n);
    memcpy(out + n, tail, t + 1);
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

/* ---------------------------------------------------------- error list */

static void add_error(struct ctx *c, bool limit, const char *ptr,
                      const char *fmt, ...) CF_PRINTF(4, 5);

/* Records one error of this call; limit marks a size-limit error. */
static void
add_error(struct ctx *c, bool limit, const char *ptr, const char *fmt, ...)
{
    char msg[RECIPE_MESSAGE_SIZE];
    va_list ap;

    va_start(ap, fmt);
    if (vsnprintf(msg, sizeof msg, fmt, ap) < 0)
        msg[0] = '\0';
    va_end(ap);
    recipe_errors_add(c->errs, ptr, "%s", msg);
    c->n_errors++;
    c->n_limit += limit;
}

static void
add_nomem(struct ctx *c, const char *ptr, size_t n)
{
    if (!c->nomem)
        add_error(c, false, ptr, "Out of memory for %zu points.", n);
    c->nomem = true;
}

/* -------------------------------------------------------------- points */

/* Reads one point [x, y] at ptr; false (with errors) when it is not an
 * array of exactly two finite numbers. */
static bool
read_pair(const cJSON *v, const char *ptr, struct ctx *c, double *x, double *y)
{
    char p[RECIPE_POINTER_SIZE];
    const cJSON *e;
    size_t k = 0;
    bool ok = true;

    if (!cJSON_IsArray(v)) {
        add_error(c, false, ptr,
                  "A point must be an array of two numbers [x, y], not %s.",
                  type_name(v));
        return false;
    }
    for (e = v->child; e; e = e->next)
        k++;
    if (k != 2) {
        add_error(c, false, ptr,
                  "A point must be an array of two numbers [x, y]; this one "
                  "has %zu entr%s.",
                  k, k == 1 ? "y" : "ies");
        return false;
    }
    for (e = v->child, k = 0; e; e = e->next, k++) {
        ptr_index(p, ptr, k);
        if (!cJSON_IsNumber(e)) {
            add_error(c, false, p,
                      "The %s coordinate must be a number, not "
                      "%s.",
                      k ? "y" : "x", type_name(e));
            ok = false;
        } else if (!isfinite(e->valuedouble)) {
            add_error(c, false, p,
                      "The %s coordinate must be a finite "
                      "number.",
                      k ? "y" : "x");
            ok = false;
        }
    }
    if (ok) {
        *x = v->child->valuedouble;
        *y = v->child->next->valuedouble;
    }
    return ok;
}

/* Reads the array of points v (field name, at ptr) into p, at most max
 * points. Every point is checked, even past the limit. Returns true when
 * p holds all of them (p->x/y allocated unless there are none). */
static bool
read_points(const cJSON *v, const char *ptr, const char *name, size_t max,
            struct ctx *c, struct pts *p)
{
    char q[RECIPE_POINTER_SIZE];
    const cJSON *e;
    size_t i, n = 0;
    bool ok = true;
    double x, y;

    if (!cJSON_IsArray(v)) {
        add_error(c, false, ptr,
                  "\"%s\" must be an array of points [x, y], "
                  "not %s.",
                  name, type_name(v));
        return false;
    }
    for (e = v->child; e; e = e->next)
        n++;
    if (n > max) {
        add_error(c, true, ptr,
                  "\"%s\" holds %zu points; at most %zu are "
                  "allowed.",
                  name, n, max);
        ok = false;
    } else if (n > 0) {
        p->x = malloc(n * sizeof *p->x);
        p->y = malloc(n * sizeof *p->y);
        if (!p->x || !p->y) {
            add_nomem(c, ptr, n);
            return false;
        }
    }
    for (e = v->child, i = 0; e; e = e->next, i++) {
        ptr_index(q, ptr, i);
        if (!read_pair(e, q, c, &x, &y))
            ok = false;
        else if (ok) {
            p->x[i] = x;
            p->y[i] = y;
        }
    }
    p->n = n;
    return ok;
}

/* Checks the point count of a surface; what names it in the message. */
static bool
check_count(struct ctx *c, const char *ptr, const char *what, size_t n)
{
    if (n < AIRFOIL_IO_MIN_POINTS) {
        add_error(c, false, ptr,
                  "%s has %zu point%s; at least %zu are "
                  "needed.",
                  what, n, n == 1 ? "" : "s", AIRFOIL_IO_MIN_POINTS);
        return false;
    }
    if (n > AIRFOIL_IO_MAX_POINTS) {
        add_error(c, true, ptr,
                  "%s has %zu points; at most %zu are "
                  "allowed.",
                  what, n, AIRFOIL_IO_MAX_POINTS);
        return false;
    }
    return true;
}

/* Copies n points of p from index first (backwards when reversed) into s,
 * with each point's array index in s->line. */
static bool
fill_surface(struct airfoil_io_surface *s, const struct pts *p, size_t first,
             size_t n, bool reversed)
{
    size_t i, k;

    s->x = malloc(n * sizeof *s->x);
    s->y = malloc(n * sizeof *s->y);
    s->line = malloc(n * sizeof *s->line);
    if (!s->x || !s->y || !s->line)
        return false;
    for (i = 0; i < n; i++) {
        k = reversed ? first + n - 1 - i : first + i;
        s->x[i] = p->x[k];
        s->y[i] = p->y[k];
        s->line[i] = k;
    }
    s->n = n;
    return true;
}

/* The LE of a Selig contour: the point of smallest x; among equal x, the
 * one farthest from the midpoint of the first and last (TE) points. The
 * same rule, in the same order of operations, as airfoil_io's reader. */
static size_t
selig_le(const struct pts *p)
{
    double mx = 0.5 * (p->x[0] + p->x[p->n - 1]);
    double my = 0.5 * (p->y[0] + p->y[p->n - 1]);
    double d, dbest = -1.0;
    size_t i, le = 0;

    for (i = 0; i < p->n; i++) {
        d = (p->x[i] - mx) * (p->x[i] - mx) + (p->y[i] - my) * (p->y[i] - my);
        if (p->x[i] < p->x[le] || (p->x[i] == p->x[le] && d > dbest)) {
            le = i;
            dbest = d;
        }
    }
    return le;
}

/* ---------------------------------------------------------------- forms */

static void
parse_coordinates(const cJSON *v, const char *ptr, struct ctx *c,
                  struct airfoil_io_data *af)
{
    char what[96];
    struct pts p = {NULL, NULL, 0};
    size_t le;
    bool ok;

    if (!read_points(v, ptr, "coordinates", CONTOUR_MAX, c, &p))
        goto done;
    if (p.n == 0) {
        add_error(c, false, ptr,
                  "\"coordinates\" holds no points; at least "
                  "%zu are needed (%zu per surface, sharing the LE).",
                  2 * AIRFOIL_IO_MIN_POINTS - 1, AIRFOIL_IO_MIN_POINTS);
        goto done;
    }
    le = selig_le(&p);
    snprintf(what, sizeof what,
             "The upper surface (points 0 to %zu, TE to "
             "LE)",
             le);
    ok = check_count(c, ptr, what, le + 1);
    snprintf(what, sizeof what,
             "The lower surface (points %zu to %zu, LE "
             "to TE)",
             le, p.n - 1);
    if (check_count(c, ptr, what, p.n - le) && ok) {
        if (!fill_surface(&af->upper, &p, 0, le + 1, true) ||
            !fill_surface(&af->lower, &p, le, p.n - le, false))
            add_nomem(c, ptr, p.n);
        af->format = AIRFOIL_IO_SELIG;
    }
done:
    free(p.x);
    free(p.y);
}

/* One surface of the "upper"/"lower" form into s. */
static void
parse_surface(const cJSON *v, const char *ptr, const char *name, struct ctx *c,
              struct airfoil_io_surface *s)
{
    char what[32];
    struct pts p = {NULL, NULL, 0};

    snprintf(what, sizeof what, "\"%s\"", name);
    if (read_points(v, ptr, name, AIRFOIL_IO_MAX_POINTS, c, &p) &&
        check_count(c, ptr, what, p.n) && !fill_surface(s, &p, 0, p.n, false))
        add_nomem(c, ptr, p.n);
    free(p.x);
    free(p.y);
}

/* The "text" form: the format name first, then airfoil_io_parse. */
static void
parse_text(const cJSON *text, const cJSON *format, const char *prefix,
           struct ctx *c, struct airfoil_io_data *af)
{
    char p[RECIPE_POINTER_SIZE], q[QUOTE_SIZE];
    enum airfoil_io_format fmt = AIRFOIL_IO_AUTO;
    struct cf_error e;
    enum cf_status st;
    bool ok = true;

    ptr_key(p, prefix, "format");
    if (format && !cJSON_IsString(format)) {
        add_error(c, false, p,
                  "\"format\" must be a string (auto, selig, "
                  "lednicer or two_surfaces), not %s.",
                  type_name(format));
        ok = false;
    } else if (format && airfoil_io_format_from_str(format->valuestring, &fmt,
                                                    &e) != CF_OK) {
        add_error(c, false, p,
                  "\"format\" must be auto, selig, lednicer or "
                  "two_surfaces, not \"%s\".",
                  quote(q, format->valuestring));
        ok = false;
    }
    ptr_key(p, prefix, "text");
    if (!cJSON_IsString(text)) {
        add_error(c, false, p,
                  "\"text\" must be a string holding a "
                  "coordinate file, not %s.",
                  type_name(text));
        return;
    }
    if (!ok)
        return;
    st = airfoil_io_parse(text->valuestring, strlen(text->valuestring), fmt, af,
                          &e);
    if (st == CF_ENOMEM) {
        c->nomem = true;
        add_error(c, false, p, "Cannot read \"text\": %s.", e.msg);
    } else if (st != CF_OK) {
        add_error(c, st == CF_ELIMIT, p, "Cannot read \"text\": %s.", e.msg);
    }
}

/* "name": a string of at most AIRFOIL_JSON_NAME_MAX bytes; NULL when
 * absent or invalid. */
static const char *
parse_name(const cJSON *v, const char *ptr, struct ctx *c)
{
    size_t n;

    if (!v)
        return NULL;
    if (!cJSON_IsString(v)) {
        add_error(c, false, ptr, "\"name\" must be a string, not %s.",
                  type_name(v));
        return NULL;
    }
    n = strlen(v->valuestring);
    if (n > AIRFOIL_JSON_NAME_MAX) {
        add_error(c, false, ptr,
                  "\"name\" is %zu bytes long; at most %zu "
                  "are allowed.",
                  n, AIRFOIL_JSON_NAME_MAX);
        return NULL;
    }
    return v->valuestring;
}

/* ------------------------------------------------------------ top level */

/* Walks the members of obj, keeping the first occurrence of each known
 * field in f and reporting unknown and repeated ones. */
static void
walk_fields(const cJSON *obj, const char *prefix, struct ctx *c,
            const cJSON *f[F_COUNT])
{
    char p[RECIPE_POINTER_SIZE], q[QUOTE_SIZE];
    const cJSON *m;
    const char *key;
    int k;

    for (m = obj->child; m; m = m->next) {
        key = m->string ? m->string : "";
        ptr_key(p, prefix, key);
        for (k = 0; k < F_COUNT && strcmp(key, field_names[k]) != 0; k++)
            ;
        if (k == F_COUNT)
            add_error(c, false, p,
                      "Unknown field \"%s\" in an airfoil "
                      "(known: coordinates, upper, lower, text, format, "
                      "name, normalize).",
                      quote(q, key));
        else if (f[k])
            add_error(c, false, p,
                      "Field \"%s\" appears more than once in "
                      "an airfoil.",
                      field_names[k]);
        else
            f[k] = m;
    }
}

/* Decides the form from the fields present, reporting none, several,
 * a lone "upper" or "lower", and "format" without "text". */
static enum airfoil_json_form
pick_form(const cJSON *const f[F_COUNT], const char *prefix, struct ctx *c)
{
    char p[RECIPE_POINTER_SIZE], list[96] = "";
    bool has[4] = {false, f[F_COORDINATES] != NULL, f[F_UPPER] || f[F_LOWER],
                   f[F_TEXT] != NULL};
    static const char *const names[4] = {"", "\"coordinates\"",
                                         "\"upper\"/\"lower\"", "\"text\""};
    int k, n = has[1] + has[2] + has[3], seen = 0;

    if (has[2] && (!f[F_UPPER] || !f[F_LOWER])) {
        ptr_key(p, prefix, f[F_UPPER] ? "lower" : "upper");
        add_error(c, false, p,
                  "\"%s\" is given without \"%s\": give both "
                  "surfaces, each from the LE to the TE.",
                  f[F_UPPER] ? "upper" : "lower",
                  f[F_UPPER] ? "lower" : "upper");
    }
    if (f[F_FORMAT] && !f[F_TEXT]) {
        ptr_key(p, prefix, "format");
        add_error(c, false, p, "\"format\" applies only with \"text\".");
    }
    if (n == 0)
        add_error(c, false, prefix,
                  "An airfoil needs \"coordinates\", "
                  "\"upper\" and \"lower\", or \"text\".");
    if (n <= 1)
        return has[1]   ? AIRFOIL_JSON_COORDINATES
               : has[2] ? AIRFOIL_JSON_SURFACES
               : has[3] ? AIRFOIL_JSON_TEXT
                        : AIRFOIL_JSON_NONE;
    for (k = 1; k < 4; k++) {
        if (!has[k])
            continue;
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s%s",
                 seen == 0       ? ""
                 : seen == n - 1 ? " and "
                                 : ", ",
                 names[k]);
        seen++;
    }
    add_error(c, false, prefix,
              "An airfoil takes exactly one of "
              "\"coordinates\", \"upper\" with \"lower\", or \"text\"; this "
              "one gives %s.",
              list);
    return AIRFOIL_JSON_NONE;
}

/* Validates every form present into forms[form - 1]. */
static void
parse_forms(const cJSON *const f[F_COUNT], const char *prefix, struct ctx *c,
            struct airfoil_io_data forms[3])
{
    char p[RECIPE_POINTER_SIZE];

    if (f[F_COORDINATES]) {
        ptr_key(p, prefix, "coordinates");
        parse_coordinates(f[F_COORDINATES], p, c, &forms[0]);
    }
    if (f[F_UPPER]) {
        ptr_key(p, prefix, "upper");
        parse_surface(f[F_UPPER], p, "upper", c, &forms[1].upper);
    }
    if (f[F_LOWER]) {
        ptr_key(p, prefix, "lower");
        parse_surface(f[F_LOWER], p, "lower", c, &forms[1].lower);
    }
    forms[1].format = AIRFOIL_IO_TWO_SURFACES;
    if (f[F_TEXT])
        parse_text(f[F_TEXT], f[F_FORMAT], prefix, c, &forms[2]);
}

/* Sets af->name to a copy of name, or keeps the file's title, or "". */
static void
set_name(struct airfoil_io_data *af, const char *name, const char *prefix,
         struct ctx *c)
{
    size_t n;
    char *s;

    if (!name && af->name)
        return;
    name = name ? name : "";
    n = strlen(name);
    s = malloc(n + 1);
    if (!s) {
        c->nomem = true;
        add_error(c, false, prefix, "Out of memory for the name.");
        return;
    }
    memcpy(s, name, n + 1);
    free(af->name);
    af->name = s;
}

void
airfoil_json_init(struct airfoil_json_airfoil *af)
{
    if (!af)
        return;
    airfoil_io_init(&af->data);
    af->normalize = true;
    af->form = AIRFOIL_JSON_NONE;
}

void
airfoil_json_clear(struct airfoil_json_airfoil *af)
{
    if (!af)
        return;
    airfoil_io_clear(&af->data);
    airfoil_json_init(af);
}

enum cf_status
airfoil_json_parse(const cJSON *json, const char *prefix,
                   struct airfoil_json_airfoil *out, struct recipe_errors *errs)
{
    struct ctx c = {errs, 0, 0, false};
    const cJSON *f[F_COUNT] = {NULL};
    struct airfoil_io_data forms[3];
    char p[RECIPE_POINTER_SIZE];
    const char *name;
    enum airfoil_json_form form;
    int k;

    prefix = prefix ? prefix : "";
    airfoil_json_init(out);
    if (!out) {
        add_error(&c, false, prefix, "airfoil_json_parse: out is NULL.");
        return CF_EINVAL;
    }
    if (!cJSON_IsObject(json)) {
        add_error(&c, false, prefix, "An airfoil must be an object, not %s.",
                  json ? type_name(json) : "nothing");
        return CF_EINVAL;
    }
    for (k = 0; k < 3; k++)
        airfoil_io_init(&forms[k]);
    walk_fields(json, prefix, &c, f);
    form = pick_form(f, prefix, &c);
    parse_forms(f, prefix, &c, forms);
    ptr_key(p, prefix, "name");
    name = parse_name(f[F_NAME], p, &c);
    ptr_key(p, prefix, "normalize");
    if (f[F_NORMALIZE] && !cJSON_IsBool(f[F_NORMALIZE]))
        add_error(&c, false, p,
                  "\"normalize\" must be true or false, not "
                  "%s.",
                  type_name(f[F_NORMALIZE]));
    if (c.n_errors == 0 && form != AIRFOIL_JSON_NONE) {
        const struct airfoil_io_data *d = &forms[form - 1];
        if (d->upper.n + d->lower.n > AIRFOIL_IO_MAX_POINTS)
            add_error(&c, true, prefix,
                      "The two surfaces have %zu points together (%zu "
                      "upper, %zu lower); at most %zu are allowed.",
                      d->upper.n + d->lower.n, d->upper.n, d->lower.n,
                      AIRFOIL_IO_MAX_POINTS);
    }
    if (c.n_errors == 0 && form != AIRFOIL_JSON_NONE) {
        out->data = forms[form - 1];
        airfoil_io_init(&forms[form - 1]);
        out->form = form;
        out->normalize = !f[F_NORMALIZE] || cJSON_IsTrue(f[F_NORMALIZE]);
        set_name(&out->data, name, prefix, &c);
    }
    for (k = 0; k < 3; k++)
        airfoil_io_clear(&forms[k]);
    if (c.n_errors == 0)
        return CF_OK;
    airfoil_json_clear(out);
    return c.nomem                   ? CF_ENOMEM
           : c.n_errors == c.n_limit ? CF_ELIMIT
                                     : CF_EINVAL;
}

/* ------------------------------------------------------------ documents */

enum cf_status
airfoil_json_check_depth(const char *buf, size_t len, int max_depth,
                         struct cf_error *err)
{
    bool in_string = false;
    int depth = 0;
    size_t i;

    if ((!buf && len > 0) || max_depth < 1)
        return CF_ERROR(err, CF_EINVAL, "airfoil_json_check_depth: %s",
                        max_depth < 1 ? "max_depth < 1" : "buf is NULL");
    for (i = 0; i < len; i++) {
        if (in_string) {
            if (buf[i] == '\\')
                i++; /* the escaped byte cannot end the string */
            else if (buf[i] == '"')
                in_string = false;
        } else if (buf[i] == '"') {
            in_string = true;
        } else if (buf[i] == '[' || buf[i] == '{') {
            if (++depth > max_depth)
                return CF_ERROR(err, CF_ELIMIT,
                                "byte %zu: JSON nesting deeper than %d "
                                "levels",
                                i, max_depth);
        } else if ((buf[i] == ']' || buf[i] == '}') && depth > 0) {
            depth--;
        }
    }
    return CF_OK;
}

static bool
is_json_space(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r';
}

/* Whether the number token s[0..n) follows RFC 8259 section 6:
 * -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?  (cJSON itself also takes
 * "01", "1." and ".5"). */
static bool
is_json_number(const char *s, size_t n)
{
    size_t i = 0;
    if (i < n && s[i] == '-')
        i++;
    if (i < n && s[i] == '0')
        i++;
    else if (i < n && s[i] >= '1' && s[i] <= '9')
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
    else
        return false;
    if (i < n && s[i] == '.') {
        size_t d = ++i;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
        if (i == d)
            return false;
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            i++;
        size_t d = i;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
        if (i == d)
            return false;
    }
    return i == n;
}

/* Every number outside strings is an RFC 8259 number: a token is the
 * longest run of number characters (and letters, so "1e5x" is one bad
 * token, not two). */
static enum cf_status
check_numbers(const char *buf, size_t len, struct cf_error *err)
{
    bool in_string = false;
    for (size_t i = 0; i < len; i++) {
        char c = buf[i];
        if (in_string) {
            if (c == '\\')
                i++;
            else if (c == '"')
                in_string = false;
            continue;
        }
        if (c == '"') {
            in_string = true;
            continue;
        }
        if (c != '-' && c != '.' && !(c >= '0' && c <= '9'))
            continue;
        size_t j = i;
        while (j < len && (buf[j] == '-' || buf[j] == '+' || buf[j] == '.' ||
                           (buf[j] >= '0' && buf[j] <= '9') ||
                           (buf[j] >= 'a' && buf[j] <= 'z') ||
                           (buf[j] >= 'A' && buf[j] <= 'Z')))
            j++;
        if (!is_json_number(buf + i, j - i))
            return CF_ERROR(err, CF_EPARSE,
                            "byte %zu: invalid JSON: %.*s is not a number", i,
                            (int)(j - i > 40 ? 40 : j - i), buf + i);
        i = j - 1;
    }
    return CF_OK;
}

enum cf_status
airfoil_json_doc_parse(const char *buf, size_t len, cJSON **out,
                       struct cf_error *err)
{
    const char *end = NULL;
    enum cf_status st;
    size_t i;
    cJSON *root;

    if (out)
        *out = NULL;
    if (!out || (!buf && len > 0))
        return CF_ERROR(err, CF_EINVAL, "airfoil_json_doc_parse: %s is NULL",
                        out ? "buf" : "out");
    if (len > AIRFOIL_JSON_DOC_MAX_BYTES)
        return CF_ERROR(err, CF_ELIMIT,
                        "JSON document is %zu bytes, limit "
                        "%zu",
                        len, AIRFOIL_JSON_DOC_MAX_BYTES);
    st = airfoil_json_check_depth(buf, len, AIRFOIL_JSON_MAX_DEPTH, err);
    if (st != CF_OK)
        return st;
    st = check_numbers(buf, len, err);
    if (st != CF_OK)
        return st;
    for (i = 0; i < len && is_json_space(buf[i]); i++)
        ;
    if (i == len)
        return CF_ERROR(err, CF_EPARSE, "empty JSON document");
    /* require_null_terminated 0: buf need not end in a NUL; the end
     * pointer is checked for trailing data below. On failure cJSON sets
     * end to where it stopped (no use of its global error pointer). */
    root = cJSON_ParseWithLengthOpts(buf, len, &end, 0);
    if (!root) {
        i = end && end >= buf && end <= buf + len ? (size_t)(end - buf) : 0;
        return CF_ERROR(err, CF_EPARSE, "byte %zu: invalid JSON", i);
    }
    for (i = (size_t)(end - buf); i < len && is_json_space(buf[i]); i++)
        ;
    if (i < len) {
        cJSON_Delete(root);
        return CF_ERROR(err, CF_EPARSE,
                        "byte %zu: unexpected data after the JSON value", i);
    }
    *out = root;
    return CF_OK;
}
