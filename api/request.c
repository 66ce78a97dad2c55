/*
 * request.c - decoding of the smooth and curvature request bodies
 * (request.h) and the helpers shared with the job decoder.
 *
 * Design: the body object is walked once; its "airfoil" and "recipe"
 * members go to the parsers of airfoil_json.c and recipe.c, which append
 * to the same error list. A tally counts what this call recorded, and how
 * much of it was size limits, which gives the status.
 */
#include "api/request.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Bytes of a user-supplied key quoted in a message. */
#define QUOTE_MAX 40

/* ------------------------------------------------------------- helpers */

/* Largest n' <= n not inside a UTF-8 sequence of s (s[n] is readable
 * when n < its length). */
static size_t
utf8_back(const char *s, size_t n)
{
    while (n > 0 && ((unsigned char)s[n] & 0xC0u) == 0x80u)
        n--;
    return n;
}

void
request_pointer_append(char *out, size_t size, const char *base,
                       const char *token)
{
    size_t n, blen, i;

    if (!out || size == 0)
        return;
    base = base ? base : "";
    token = token ? token : "";
    blen = strlen(base);
    n = blen < size - 1 ? blen : utf8_back(base, size - 1);
    memcpy(out, base, n);
    if (n + 1 < size)
        out[n++] = '/';
    for (i = 0; token[i]; i++) {
        bool esc = token[i] == '~' || token[i] == '/';
        if (n + (esc ? 2 : 1) > size - 1)
            break;
        if (esc) {
            out[n++] = '~';
            out[n++] = token[i] == '~' ? '0' : '1';
        } else {
            out[n++] = token[i];
        }
    }
    /* Cut inside a character: drop the bytes of it already copied.
     * Escapes and the '/' before the token are ASCII, so this never
     * reaches into base. */
    if (token[i] && ((unsigned char)token[i] & 0xC0u) == 0x80u) {
        while (n > 0 && ((unsigned char)out[n - 1] & 0xC0u) == 0x80u)
            n--;
        if (n > 0 && ((unsigned char)out[n - 1] & 0xC0u) == 0xC0u)
            n--;
    }
    out[n] = '\0';
}

void
request_tally_init(struct request_tally *t, struct recipe_errors *errs)
{
    t->errs = errs;
    t->n_errors = 0;
    t->n_limit = 0;
    t->nomem = false;
}

/* Cuts a partial UTF-8 sequence off the end of s (after a truncation). */
static void
utf8_trim_end(char *s)
{
    size_t n = strlen(s), i = n, back = 0, need;
    unsigned char lead;

    while (i > 0 && back < 3 && ((unsigned char)s[i - 1] & 0xC0u) == 0x80u) {
        i--;
        back++;
    }
    if (i == 0)
        return;
    lead = (unsigned char)s[i - 1];
    need = lead >= 0xF0u ? 4 : lead >= 0xE0u ? 3 : lead >= 0xC0u ? 2 : 1;
    if (n - (i - 1) < need)
        s[i - 1] = '\0';
}

void
request_tally_add(struct request_tally *t, bool limit, const char *pointer,
                  const char *fmt, ...)
{
    char msg[RECIPE_MESSAGE_SIZE];
    va_list ap;
    int n;

    va_start(ap, fmt);
    n = vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (n < 0)
        msg[0] = '\0';
    else if ((size_t)n >= sizeof msg)
        utf8_trim_end(msg);
    recipe_errors_add(t->errs, pointer, "%s", msg);
    t->n_errors++;
    t->n_limit += limit;
}

void
request_tally_nomem(struct request_tally *t, const char *pointer)
{
    if (!t->nomem)
        request_tally_add(t, false, pointer, "Out of memory.");
    t->nomem = true;
}

void
request_tally_took(struct request_tally *t, int before, enum cf_status st)
{
    int added = recipe_errors_total(t->errs) - before;

    if (st == CF_OK)
        return;
    if (added < 1)
        added = 1;
    t->n_errors += added;
    if (st == CF_ELIMIT)
        t->n_limit += added;
    if (st == CF_ENOMEM)
        t->nomem = true;
}

int
request_tally_mark(const struct request_tally *t)
{
    return recipe_errors_total(t->errs);
}

enum cf_status
request_tally_status(const struct request_tally *t)
{
    if (t->n_errors == 0 && !t->nomem)
        return CF_OK;
    if (t->nomem)
        return CF_ENOMEM;
    return t->n_errors == t->n_limit ? CF_ELIMIT : CF_EINVAL;
}

const char *
request_quote(char *dst, size_t size, const char *s)
{
    size_t len, n, max;

    if (!dst || size < 8) {
        if (dst && size > 0)
            dst[0] = '\0';
        return dst;
    }
    s = s ? s : "";
    len = strlen(s);
    max = size - 4 < QUOTE_MAX ? size - 4 : QUOTE_MAX;
    n = len <= max ? len : utf8_back(s, max);
    memcpy(dst, s, n);
    if (n < len) {
        memcpy(dst + n, "...", 3);
        n += 3;
    }
    dst[n] = '\0';
    return dst;
}

void
request_walk_members(const cJSON *obj, const char *prefix,
                     const char *const *names, int n_names, const cJSON **found,
                     const char *kind, struct request_tally *t)
{
    char p[RECIPE_POINTER_SIZE], q[QUOTE_MAX + 4];
    int k;

    for (k = 0; k < n_names; k++)
        found[k] = NULL;
    for (const cJSON *m = obj ? obj->child : NULL; m; m = m->next) {
        const char *key = m->string ? m->string : "";
        for (k = 0; k < n_names && strcmp(names[k], key) != 0; k++)
            ;
        request_pointer_append(p, sizeof p, prefix, key);
        if (k == n_names)
            request_tally_add(t, false, p, "Unknown field \"%s\" in %s.",
                              request_quote(q, sizeof q, key), kind);
        else if (found[k])
            request_tally_add(t, false, p,
                              "Field \"%s\" appears more than once in %s.",
                              names[k], kind);
        else
            found[k] = m;
    }
}

const char *
request_type_name(const cJSON *v)
{
    if (!v)
        return "nothing";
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

/* ------------------------------------------------------ smooth request */

void
request_smooth_init(struct request_smooth *r)
{
    if (!r)
        return;
    airfoil_json_init(&r->airfoil);
    memset(&r->recipe, 0, sizeof r->recipe);
    r->has_recipe = false;
}

void
request_smooth_clear(struct request_smooth *r)
{
    if (!r)
        return;
    airfoil_json_clear(&r->airfoil);
    request_smooth_init(r);
}

/* What a request body may hold. */
enum { M_AIRFOIL, M_RECIPE, M_COUNT };
static const char *const member_names[M_COUNT] = {"airfoil", "recipe"};

enum cf_status
request_smooth_parse(const cJSON *doc, bool curvature_only,
                     struct request_smooth *out, struct recipe_errors *errs)
{
    struct request_tally t;
    const cJSON *m[M_COUNT];
    const char *kind =
        curvature_only ? "a curvature request" : "a smooth request";
    int mark;

    request_tally_init(&t, errs);
    request_smooth_init(out);
    if (!out) {
        request_tally_add(&t, false, "", "request_smooth_parse: out is NULL.");
        return CF_EINVAL;
    }
    if (!cJSON_IsObject(doc)) {
        request_tally_add(&t, false, "",
                          "The request body must be a JSON "
                          "object with \"airfoil\", not %s.",
                          request_type_name(doc));
        return CF_EINVAL;
    }
    /* A curvature request knows only "airfoil": "recipe" is unknown. */
    request_walk_members(doc, "", member_names, curvature_only ? 1 : M_COUNT, m,
                         kind, &t);
    if (curvature_only)
        m[M_RECIPE] = NULL;
    mark = request_tally_mark(&t);
    if (!m[M_AIRFOIL])
        request_tally_add(&t, false, "/airfoil", "\"airfoil\" is required.");
    else
        request_tally_took(
            &t, mark,
            airfoil_json_parse(m[M_AIRFOIL], "/airfoil", &out->airfoil, errs));
    if (m[M_RECIPE]) {
        mark = request_tally_mark(&t);
        request_tally_took(
            &t, mark, recipe_parse(m[M_RECIPE], "/recipe", &out->recipe, errs));
        out->has_recipe = true;
    } else if (!curvature_only) {
        struct cf_error e; /* cannot fail: a known preset */
        cf_error_init(&e);
        if (recipe_preset("cleanup", &out->recipe, &e) != CF_OK)
            request_tally_add(&t, false, "/recipe", "%s", e.msg);
    }
    if (request_tally_status(&t) != CF_OK)
        request_smooth_clear(out);
    return request_tally_status(&t);
}
