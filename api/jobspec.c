/*
 * jobspec.c - the POST /v1/jobs body (jobspec.h): validation, sweep
 * expansion, and the compact texts a job is stored as; the result-table
 * row and the presets document.
 *
 * Design: the body is checked in one pass over its members, every error
 * appended to the caller's list; texts are only built when nothing was
 * wrong so far. A sweep is first checked against the base recipe (each
 * pointer resolved there), then every variant is built as a copy of the
 * base with the values substituted and validated by recipe_parse like any
 * recipe. Errors of the variants are folded into a small table of
 * distinct (pointer, message) pairs, so a bad value shared by 500
 * variants is one error. All texts are written by jsonw (numbers in
 * shortest round-trip form), so they are canonical and valid UTF-8.
 */
#include "api/jobspec.h"

#include "api/airfoil_json.h"
#include "api/document.h"
#include "api/jsonw.h"
#include "api/request.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Distinct variant errors kept before the sweep check stops. */
#define SWEEP_MAX_DISTINCT 32
/* Size of a buffer quoting user text (request_quote). */
#define QUOTE_SIZE 48
/* Length of "/recipe". */
#define RECIPE_PREFIX_LEN 7

/* One key of a sweep. */
struct sweep_key {
    const char *key;     /* the pointer as given (borrowed from doc) */
    const cJSON *values; /* its non-empty array (borrowed) */
    int n_values;        /* entries in values */
    char *token;         /* scratch for decoded tokens (owned) */
};

/* A checked sweep. */
struct sweep {
    int n_keys;                                 /* keys in k */
    struct sweep_key k[JOBSPEC_MAX_SWEEP_KEYS]; /* in document order */
    int n_variants;                             /* product of n_values */
};

/* One distinct error of the expanded variants. */
struct distinct {
    char pointer[RECIPE_POINTER_SIZE]; /* where it is reported */
    char message[RECIPE_MESSAGE_SIZE]; /* the recipe's message */
    bool in_value;                     /* pointer is at a sweep value */
    int first;                         /* first variant showing it */
    int last;                          /* last variant showing it */
    int count;                         /* variants showing it */
};

/* Working memory of one jobspec_parse call (too big for the stack). */
struct scratch {
    struct recipe rec;                     /* recipe_parse output */
    struct recipe_errors local;            /* one variant's errors */
    struct distinct d[SWEEP_MAX_DISTINCT]; /* variant errors so far */
    int n_distinct;                        /* entries in d */
    int stopped_at;                        /* variant where checking
                                               stopped, -1 if none */
    size_t text_bytes;                     /* recipe + parameter text */
};

/* The members of a job body. */
enum { M_AIRFOIL, M_RECIPE, M_VARIANTS, M_SWEEP, M_NAME, M_COUNT };
static const char *const member_names[M_COUNT] = {
    "airfoil", "recipe", "variants", "sweep", "name",
};

/* -------------------------------------------------------- compact text */

/* Writes v into w. Recursion depth is bounded: jsonw refuses to open a
 * container past JSONW_MAX_DEPTH, which ends the descent. */
static enum cf_status
emit(struct jsonw *w, const cJSON *v)
{
    if (cJSON_IsObject(v) || cJSON_IsArray(v)) {
        bool obj = cJSON_IsObject(v);
        enum cf_status st = obj ? jsonw_begin_object(w) : jsonw_begin_array(w);
        for (const cJSON *c = v->child; c && st == CF_OK; c = c->next) {
            if (obj)
                st = jsonw_key(w, c->string ? c->string : "");
            if (st == CF_OK)
                st = emit(w, c);
        }
        if (st == CF_OK)
            st = obj ? jsonw_end_object(w) : jsonw_end_array(w);
        return st;
    }
    if (cJSON_IsString(v))
        return jsonw_string(w, v->valuestring ? v->valuestring : "");
    if (cJSON_IsNumber(v))
        return jsonw_number(w, v->valuedouble);
    if (cJSON_IsBool(v))
        return jsonw_bool(w, cJSON_IsTrue(v));
    if (cJSON_IsNull(v))
        return jsonw_null(w);
    return CF_EINVAL; /* raw or invalid item: nothing parsed gives one */
}

enum cf_status
jobspec_compact(const cJSON *v, char **out, size_t *len, struct cf_error *err)
{
    struct jsonw w;
    enum cf_status st;

    if (len)
        *len = 0;
    if (!out)
        return CF_ERROR(err, CF_EINVAL, "jobspec_compact: out is NULL");
    *out = NULL;
    if (!v)
        return CF_ERROR(err, CF_EINVAL, "jobspec_compact: v is NULL");
    jsonw_init(&w, JSONW_MAX_BYTES);
    st = emit(&w, v);
    if (st == CF_EINVAL && !jsonw_is_failed(&w)) {
        jsonw_clear(&w);
        return CF_ERROR(err, CF_EINVAL, "a raw or invalid JSON item");
    }
    return jsonw_take(&w, out, len, err);
}

/* Compact text of v into *dst, counted in the tally on failure (pointer
 * where). Returns its length, 0 on failure. */
static size_t
store_text(const cJSON *v, char **dst, const char *where,
           struct request_tally *t)
{
    struct cf_error e;
    size_t n = 0;
    enum cf_status st;

    cf_error_init(&e);
    st = jobspec_compact(v, dst, &n, &e);
    if (st == CF_ENOMEM)
        request_tally_nomem(t, where);
    else if (st != CF_OK)
        request_tally_add(t, st == CF_ELIMIT, where,
                          "Cannot store this "
                          "value: %s.",
                          e.msg);
    return st == CF_OK ? n : 0;
}

/* ---------------------------------------------------------------- name */

/* Whether s[0..n) is well-formed UTF-8 (Unicode 15, table 3-7). */
static bool
is_utf8(const unsigned char *s, size_t n)
{
    size_t i = 0;
    while (i < n) {
        unsigned c = s[i];
        size_t k = c < 0x80u                  ? 0
                   : c >= 0xC2u && c <= 0xDFu ? 1
                   : c >= 0xE0u && c <= 0xEFu ? 2
                   : c >= 0xF0u && c <= 0xF4u ? 3
                                              : 4;
        if (k == 4 || n - i <= k)
            return k == 0;
        unsigned lo = c == 0xE0u ? 0xA0u : c == 0xF0u ? 0x90u : 0x80u;
        unsigned hi = c == 0xEDu ? 0x9Fu : c == 0xF4u ? 0x8Fu : 0xBFu;
        if (k > 0 && (s[i + 1] < lo || s[i + 1] > hi))
            return false;
        for (size_t j = 2; j <= k; j++)
            if ((s[i + j] & 0xC0u) != 0x80u)
                return false;
        i += k + 1;
    }
    return true;
}

static void
check_name(const cJSON *v, struct request_tally *t)
{
    size_t n;

    if (!cJSON_IsString(v) || !v->valuestring) {
        request_tally_add(t, false, "/name",
                          "\"name\" must be a string, not "
                          "%s.",
                          request_type_name(v));
        return;
    }
    n = strlen(v->valuestring);
    if (n > JOBSPEC_NAME_MAX)
        request_tally_add(t, false, "/name",
                          "\"name\" is %zu bytes long; at "
                          "most %zu are allowed.",
                          n, JOBSPEC_NAME_MAX);
    else if (!is_utf8((const unsigned char *)v->valuestring, n))
        request_tally_add(t, false, "/name", "\"name\" is not valid UTF-8.");
}

/* ------------------------------------------------------ sweep pointers */

/* Decodes the token of ptr starting at *p (just after a '/') into tok and
 * moves *p to the next '/' or the end. False for a '~' not followed by
 * '0' or '1'. */
static bool
next_token(const char **p, char *tok)
{
    const char *s = *p;
    size_t n = 0;
    for (; *s && *s != '/'; s++) {
        if (*s == '~') {
            if (s[1] != '0' && s[1] != '1')
                return false;
            tok[n++] = s[1] == '0' ? '~' : '/';
            s++;
        } else {
            tok[n++] = *s;
        }
    }
    tok[n] = '\0';
    *p = s;
    return true;
}

/* Index of an array token: decimal digits, no leading zero; -1 if not. */
static int
token_index(const char *tok)
{
    long v = 0;
    if (!tok[0] || (tok[0] == '0' && tok[1]))
        return -1;
    for (const char *c = tok; *c; c++) {
        if (*c < '0' || *c > '9' || v > 100000000L)
            return -1;
        v = v * 10 + (*c - '0');
    }
    return (int)v;
}

/* Quotes the first n bytes of ptr (as request_quote does) into dst. */
static const char *
quote_prefix(char *dst, size_t size, const char *ptr, size_t n)
{
    char tmp[QUOTE_SIZE + 8]; /* more than request_quote keeps */
    size_t m = n < sizeof tmp - 1 ? n : sizeof tmp - 1;
    memcpy(tmp, ptr, m);
    tmp[m] = '\0';
    return request_quote(dst, size, tmp);
}

/* Where a pointer leads: the container holding the target (NULL for the
 * root itself) and the target (NULL for a new member of an object, named
 * by the last token). */
struct place {
    cJSON *parent; /* container, NULL meaning root */
    cJSON *item;   /* existing target, or NULL */
    int index;     /* the target's index when the container is an array */
};

/* Resolves ptr (non-empty, starting with '/') in root; tok (strlen(ptr)
 * + 1 bytes) ends with the last token decoded. On failure writes why
 * into msg and returns false. cJSON's lookups hand out mutable items, so
 * the place can be used to change a tree the caller owns. */
static bool
resolve(const cJSON *root, const char *ptr, char *tok, struct place *pl,
        char *msg, size_t size)
{
    const cJSON *cur = root;
    cJSON *cur_m = NULL; /* cur, mutable; NULL while cur is the root */
    const char *p = ptr;
    char q[QUOTE_SIZE], qp[QUOTE_SIZE];

    pl->parent = NULL;
    pl->item = NULL;
    pl->index = -1;
    while (*p == '/') {
        const char *start = p++;
        cJSON *it;
        int idx = -1;
        if (!next_token(&p, tok)) {
            snprintf(msg, size, "'~' must be followed by 0 or 1");
            return false;
        }
        if (cJSON_IsObject(cur)) {
            it = cJSON_GetObjectItemCaseSensitive(cur, tok);
            if (!it && *p == '\0') {
                pl->parent = cur_m; /* a new member of cur */
                pl->item = NULL;
                pl->index = -1;
                return true;
            }
            if (!it && start == ptr) {
                snprintf(msg, size, "the recipe has no member \"%s\"",
                         request_quote(q, sizeof q, tok));
                return false;
            }
            if (!it) {
                snprintf(
                    msg, size, "\"%s\" has no member \"%s\"",
                    quote_prefix(qp, sizeof qp, ptr, (size_t)(start - ptr)),
                    request_quote(q, sizeof q, tok));
                return false;
            }
        } else if (cJSON_IsArray(cur)) {
            idx = token_index(tok);
            if (idx < 0 || idx >= cJSON_GetArraySize(cur)) {
                snprintf(
                    msg, size,
                    "\"%s\" is not an index of the array "
                    "\"%s\" (%d elements)",
                    request_quote(q, sizeof q, tok),
                    quote_prefix(qp, sizeof qp, ptr, (size_t)(start - ptr)),
                    cJSON_GetArraySize(cur));
                return false;
            }
            it = cJSON_GetArrayItem(cur, idx);
        } else {
            snprintf(msg, size, "\"%s\" is %s, which has no members",
                     quote_prefix(qp, sizeof qp, ptr, (size_t)(start - ptr)),
                     request_type_name(cur));
            return false;
        }
        pl->parent = cur_m;
        pl->item = it;
        pl->index = idx;
        cur = it;
        cur_m = it;
    }
    return true;
}

/* Whether the places of pointers a and b overlap: one equals the other or
 * lies inside it. '/' inside a token is always escaped, so a raw '/'
 * always separates tokens and a string prefix ending at one is a token
 * prefix. */
static bool
overlaps(const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    const char *s = na <= nb ? a : b, *l = na <= nb ? b : a;
    size_t ns = na <= nb ? na : nb;
    return strncmp(s, l, ns) == 0 && (l[ns] == '\0' || l[ns] == '/');
}

/* Checks one sweep member m against the base recipe base (an object, or
 * NULL when the base is not one) and the keys accepted so far; on
 * success adds it to sw. */
static void
sweep_check_key(const cJSON *m, const cJSON *base, struct sweep *sw,
                struct request_tally *t)
{
    const char *key = m->string ? m->string : "";
    char p[RECIPE_POINTER_SIZE], q[QUOTE_SIZE], q2[QUOTE_SIZE], why[160];
    struct place pl;
    struct sweep_key *k = &sw->k[sw->n_keys];
    bool ok = true;

    request_pointer_append(p, sizeof p, "/sweep", key);
    for (int j = 0; j < sw->n_keys; j++)
        if (strcmp(sw->k[j].key, key) == 0) {
            request_tally_add(t, false, p,
                              "Sweep pointer \"%s\" appears "
                              "more than once.",
                              request_quote(q, sizeof q, key));
            return;
        }
    if (!cJSON_IsArray(m) || !m->child) {
        request_tally_add(t, false, p,
                          "A sweep value must be a non-empty "
                          "list of values, not %s.",
                          cJSON_IsArray(m) ? "an empty list"
                                           : request_type_name(m));
        ok = false;
    }
    if (key[0] != '/') {
        request_tally_add(t, false, p,
                          "\"%s\" is not a JSON pointer into "
                          "the recipe (RFC 6901: it must start with '/').",
                          request_quote(q, sizeof q, key));
        return;
    }
    for (int j = 0; j < sw->n_keys; j++)
        if (overlaps(sw->k[j].key, key)) {
            request_tally_add(t, false, p,
                              "Sweep pointers \"%s\" and \"%s\" "
                              "overlap: one points inside the other.",
                              request_quote(q2, sizeof q2, sw->k[j].key),
                              request_quote(q, sizeof q, key));
            return;
        }
    k->token = malloc(strlen(key) + 1);
    if (!k->token) {
        request_tally_nomem(t, p);
        return;
    }
    if (base && !resolve(base, key, k->token, &pl, why, sizeof why)) {
        request_tally_add(t, false, p,
                          "\"%s\" names no place in the "
                          "recipe: %s.",
                          request_quote(q, sizeof q, key), why);
        ok = false;
    }
    if (!ok) {
        free(k->token);
        k->token = NULL;
        return;
    }
    k->key = key;
    k->values = m;
    k->n_values = cJSON_GetArraySize(m);
    sw->n_keys++;
}

/* Checks the "sweep" member v against the base recipe member base.
 * Returns true when every key is good and the variant count is within
 * the limit (sw->n_variants set). */
static bool
sweep_check(const cJSON *v, const cJSON *base, struct sweep *sw,
            struct request_tally *t)
{
    int n = 0, before = t->n_errors;
    double product = 1.0;

    sw->n_keys = 0;
    sw->n_variants = 0;
    if (!cJSON_IsObject(v)) {
        request_tally_add(t, false, "/sweep",
                          "\"sweep\" must be an object "
                          "mapping JSON pointers to lists of values, not %s.",
                          request_type_name(v));
        return false;
    }
    for (const cJSON *m = v->child; m; m = m->next)
        n++;
    if (n > JOBSPEC_MAX_SWEEP_KEYS) {
        request_tally_add(t, true, "/sweep",
                          "\"sweep\" has %d pointers; at "
                          "most %d are allowed.",
                          n, JOBSPEC_MAX_SWEEP_KEYS);
        return false;
    }
    for (const cJSON *m = v->child; m; m = m->next)
        sweep_check_key(m, cJSON_IsObject(base) ? base : NULL, sw, t);
    if (t->n_errors != before || t->nomem)
        return false;
    for (int j = 0; j < sw->n_keys; j++)
        product *= sw->k[j].n_values;
    if (product > JOBSPEC_MAX_VARIANTS) {
        request_tally_add(t, true, "/sweep",
                          "The sweep makes %.15g "
                          "variants; at most %d are allowed.",
                          product, JOBSPEC_MAX_VARIANTS);
        return false;
    }
    sw->n_variants = (int)product;
    return true;
}

static void
sweep_free(struct sweep *sw)
{
    for (int j = 0; j < sw->n_keys; j++) {
        free(sw->k[j].token);
        sw->k[j].token = NULL;
    }
    sw->n_keys = 0;
}

/* ----------------------------------------------------- sweep expansion */

/* The value index of each key in variant v: mixed radix, the last key
 * varying fastest. */
static void
variant_indices(const struct sweep *sw, int v, int *idx)
{
    for (int j = sw->n_keys - 1; j >= 0; j--) {
        idx[j] = v % sw->k[j].n_values;
        v /= sw->k[j].n_values;
    }
}

/* Puts a copy of value at the place key names in root (a copy of the
 * base recipe, so the place exists). CF_ENOMEM, or CF_EINTERNAL if the
 * place is gone (cannot happen: sweep keys do not overlap). */
static enum cf_status
substitute(cJSON *root, struct sweep_key *k, const cJSON *value)
{
    struct place pl;
    char why[160];
    cJSON *dup, *parent;
    bool ok;

    if (!resolve(root, k->key, k->token, &pl, why, sizeof why))
        return CF_EINTERNAL;
    dup = cJSON_Duplicate(value, 1);
    if (!dup)
        return CF_ENOMEM;
    parent = pl.parent ? pl.parent : root;
    if (!pl.item)
        ok = cJSON_AddItemToObject(parent, k->token, dup);
    else if (cJSON_IsArray(parent))
        ok = cJSON_ReplaceItemInArray(parent, pl.index, dup);
    else
        ok = cJSON_ReplaceItemInObjectCaseSensitive(parent, k->token, dup);
    if (!ok) {
        cJSON_Delete(dup); /* cJSON took no ownership: its key copy failed */
        return CF_ENOMEM;
    }
    return CF_OK;
}

/* Builds variant v of the sweep as a new tree (*out; free with
 * cJSON_Delete). */
static enum cf_status
build_variant(const cJSON *base, struct sweep *sw, const int *idx, cJSON **out)
{
    cJSON *root = cJSON_Duplicate(base, 1);
    enum cf_status st = root ? CF_OK : CF_ENOMEM;

    for (int j = 0; j < sw->n_keys && st == CF_OK; j++)
        st = substitute(root, &sw->k[j],
                        cJSON_GetArrayItem(sw->k[j].values, idx[j]));
    if (st != CF_OK) {
        cJSON_Delete(root);
        root = NULL;
    }
    *out = root;
    return st;
}

/* Copies src into dst (RECIPE_POINTER_SIZE bytes), cut at a UTF-8
 * character boundary when too long. */
static void
copy_pointer(char *dst, const char *src)
{
    size_t n = strlen(src);
    if (n >= RECIPE_POINTER_SIZE) {
        n = RECIPE_POINTER_SIZE - 1;
        while (n > 0 && ((unsigned char)src[n] & 0xC0u) == 0x80u)
            n--;
    }
    memcpy(dst, src, n);
    dst[n] = '\0';
}

/* Where an error of a variant recipe at rptr ("/recipe/...") is reported:
 * inside a swept value, at that value of the sweep (plus the rest of the
 * path inside it); else at rptr. Returns whether it is a sweep value. */
static bool
error_place(const struct sweep *sw, const int *idx, const char *rptr, char *out)
{
    char buf[2 * RECIPE_POINTER_SIZE + 32];
    if (strncmp(rptr, "/recipe", RECIPE_PREFIX_LEN) == 0) {
        const char *rest = rptr + RECIPE_PREFIX_LEN;
        for (int j = 0; j < sw->n_keys; j++) {
            size_t n = strlen(sw->k[j].key);
            if (strncmp(rest, sw->k[j].key, n) != 0 ||
                (rest[n] != '\0' && rest[n] != '/'))
                continue;
            request_pointer_append(buf, RECIPE_POINTER_SIZE, "/sweep",
                                   sw->k[j].key);
            size_t used = strlen(buf);
            snprintf(buf + used, sizeof buf - used, "/%d%s", idx[j], rest + n);
            copy_pointer(out, buf);
            return true;
        }
    }
    copy_pointer(out, rptr);
    return false;
}

/* Folds the errors of variant v (in sc->local) into the distinct table.
 * Returns false when the table is full and checking must stop. */
static bool
fold_errors(struct scratch *sc, const struct sweep *sw, const int *idx, int v)
{
    for (int i = 0; i < sc->local.count; i++) {
        const struct recipe_error *e = &sc->local.e[i];
        char ptr[RECIPE_POINTER_SIZE];
        bool in_value = error_place(sw, idx, e->pointer, ptr);
        int k;
        for (k = 0; k < sc->n_distinct; k++)
            if (strcmp(sc->d[k].pointer, ptr) == 0 &&
                strcmp(sc->d[k].message, e->message) == 0)
                break;
        if (k < sc->n_distinct) {
            if (sc->d[k].last != v)
                sc->d[k].count++;
            sc->d[k].last = v;
            continue;
        }
        if (sc->n_distinct == SWEEP_MAX_DISTINCT) {
            sc->stopped_at = v;
            return false;
        }
        struct distinct *d = &sc->d[sc->n_distinct++];
        memcpy(d->pointer, ptr, sizeof d->pointer);
        memcpy(d->message, e->message, sizeof d->message);
        d->in_value = in_value;
        d->first = v;
        d->last = v;
        d->count = 1;
    }
    return true;
}

/* Appends the distinct variant errors to the tally, in order of first
 * appearance. */
static void
report_distinct(const struct scratch *sc, int n_variants,
                struct request_tally *t)
{
    for (int k = 0; k < sc->n_distinct; k++) {
        const struct distinct *d = &sc->d[k];
        if (d->in_value)
            request_tally_add(t, false, d->pointer, "%s", d->message);
        else if (d->count == 1)
            request_tally_add(t, false, d->pointer, "In sweep variant %d: %s",
                              d->first, d->message);
        else
            request_tally_add(t, false, d->pointer,
                              "In %d sweep variants "
                              "(the first is variant %d): %s",
                              d->count, d->first, d->message);
    }
    if (sc->stopped_at >= 0)
        request_tally_add(t, false, "/sweep",
                          "Checking stopped at sweep "
                          "variant %d of %d after %d different errors; fix "
                          "these first.",
                          sc->stopped_at, n_variants, sc->n_distinct);
}

/* Adds n bytes of variant text to the budget; false (and a limit error
 * at where) when it is exceeded. */
static bool
spend(struct scratch *sc, size_t n, const char *where, struct request_tally *t)
{
    sc->text_bytes += n;
    if (sc->text_bytes <= JOBSPEC_MAX_TEXT_BYTES)
        return true;
    request_tally_add(t, true, where,
                      "The job's recipes come to more than "
                      "%zu bytes of JSON; make them smaller or use fewer "
                      "variants.",
                      JOBSPEC_MAX_TEXT_BYTES);
    return false;
}

/* The parameters object of variant v: each key with its value. */
static enum cf_status
write_parameters(const struct sweep *sw, const int *idx, char **out,
                 size_t *len)
{
    struct jsonw w;
    enum cf_status st;

    jsonw_init(&w, JSONW_MAX_BYTES);
    st = jsonw_begin_object(&w);
    for (int j = 0; j < sw->n_keys && st == CF_OK; j++) {
        st = jsonw_key(&w, sw->k[j].key);
        if (st == CF_OK)
            st = emit(&w, cJSON_GetArrayItem(sw->k[j].values, idx[j]));
    }
    jsonw_end_object(&w);
    if (st == CF_EINVAL && !jsonw_is_failed(&w)) {
        jsonw_clear(&w);
        return CF_EINVAL;
    }
    return jsonw_take(&w, out, len, NULL);
}

/* Stores variant v's texts into out; false when storing must stop. */
static bool
store_variant(const cJSON *recipe, const struct sweep *sw, const int *idx,
              int v, struct jobspec *out, struct scratch *sc,
              struct request_tally *t)
{
    size_t n = store_text(recipe, &out->recipes[v], "/sweep", t), np = 0;
    enum cf_status st;

    if (!out->recipes[v])
        return false;
    st = write_parameters(sw, idx, &out->parameters[v], &np);
    if (st == CF_ENOMEM)
        request_tally_nomem(t, "/sweep");
    else if (st != CF_OK)
        request_tally_add(t, st == CF_ELIMIT, "/sweep",
                          "Cannot store the "
                          "values of sweep variant %d.",
                          v);
    return st == CF_OK && spend(sc, n + np, "/sweep", t);
}

/* Builds and checks every variant of the sweep; with store, also keeps
 * their texts in out (arrays already allocated) while no error has been
 * found. */
static void
sweep_expand(const cJSON *base, struct sweep *sw, struct jobspec *out,
             bool store, struct scratch *sc, struct request_tally *t)
{
    int idx[JOBSPEC_MAX_SWEEP_KEYS];

    sc->n_distinct = 0;
    sc->stopped_at = -1;
    for (int v = 0; v < sw->n_variants; v++) {
        cJSON *recipe = NULL;
        variant_indices(sw, v, idx);
        enum cf_status st = build_variant(base, sw, idx, &recipe);
        if (st != CF_OK) {
            if (st == CF_ENOMEM)
                request_tally_nomem(t, "/sweep");
            else
                request_tally_add(t, false, "/sweep",
                                  "Internal error: "
                                  "sweep variant %d cannot be built.",
                                  v);
            break;
        }
        recipe_errors_init(&sc->local);
        st = recipe_parse(recipe, "/recipe", &sc->rec, &sc->local);
        bool go = true;
        if (st != CF_OK)
            go = fold_errors(sc, sw, idx, v);
        else if (store && sc->n_distinct == 0 && !t->n_errors && !t->nomem)
            store = store_variant(recipe, sw, idx, v, out, sc, t);
        cJSON_Delete(recipe);
        if (!go || t->nomem)
            break;
    }
    report_distinct(sc, sw->n_variants, t);
}

/* ------------------------------------------------------------ job body */

void
jobspec_init(struct jobspec *js)
{
    if (!js)
        return;
    memset(js, 0, sizeof *js);
}

void
jobspec_clear(struct jobspec *js)
{
    if (!js)
        return;
    for (int k = 0; k < js->n_variants; k++) {
        if (js->recipes)
            free(js->recipes[k]);
        if (js->parameters)
            free(js->parameters[k]);
    }
    free(js->recipes);
    free(js->parameters);
    free(js->name);
    free(js->airfoil);
    free(js->canonical);
    jobspec_init(js);
}

/* Checks "variants": a non-empty array of at most JOBSPEC_MAX_VARIANTS
 * recipes, each validated at /variants/<k>. */
static void
check_variants(const cJSON *v, struct scratch *sc, struct request_tally *t)
{
    char p[RECIPE_POINTER_SIZE];
    int n = 0, k = 0;

    if (!cJSON_IsArray(v)) {
        request_tally_add(t, false, "/variants",
                          "\"variants\" must be a "
                          "non-empty list of recipes, not %s.",
                          request_type_name(v));
        return;
    }
    n = cJSON_GetArraySize(v);
    if (n == 0) {
        request_tally_add(t, false, "/variants",
                          "\"variants\" must hold at "
                          "least one recipe.");
        return;
    }
    if (n > JOBSPEC_MAX_VARIANTS) {
        request_tally_add(t, true, "/variants",
                          "\"variants\" holds %d "
                          "recipes; at most %d are allowed.",
                          n, JOBSPEC_MAX_VARIANTS);
        return;
    }
    for (const cJSON *it = v->child; it; it = it->next, k++) {
        int mark = request_tally_mark(t);
        snprintf(p, sizeof p, "/variants/%d", k);
        request_tally_took(t, mark, recipe_parse(it, p, &sc->rec, t->errs));
    }
}

/* Checks which of "recipe", "variants" and "sweep" are given. */
static void
check_form(const cJSON *const *m, struct request_tally *t)
{
    if (m[M_RECIPE] && m[M_VARIANTS])
        request_tally_add(t, false, "",
                          "A job gives either \"recipe\" "
                          "(with an optional \"sweep\") or \"variants\", not "
                          "both.");
    else if (!m[M_RECIPE] && !m[M_VARIANTS])
        request_tally_add(t, false, "",
                          "A job needs \"recipe\" (one recipe, "
                          "optionally with \"sweep\") or \"variants\" (a list "
                          "of recipes).");
    if (m[M_SWEEP] && !m[M_RECIPE])
        request_tally_add(t, false, "/sweep",
                          "\"sweep\" needs a base "
                          "\"recipe\".");
}

/* Allocates out's variant arrays and stores the texts that do not depend
 * on the variants. */
static bool
store_common(const cJSON *doc, const cJSON *const *m, int n,
             struct jobspec *out, struct request_tally *t)
{
    const char *name = m[M_NAME] ? m[M_NAME]->valuestring : "";
    size_t len = strlen(name);

    out->recipes = calloc((size_t)n, sizeof *out->recipes);
    out->parameters = calloc((size_t)n, sizeof *out->parameters);
    out->name = malloc(len + 1);
    if (!out->recipes || !out->parameters || !out->name) {
        request_tally_nomem(t, "");
        return false;
    }
    out->n_variants = n;
    memcpy(out->name, name, len + 1);
    store_text(doc, &out->canonical, "", t);
    store_text(m[M_AIRFOIL], &out->airfoil, "/airfoil", t);
    return !t->n_errors && !t->nomem;
}

/* Stores the texts of a job without a sweep: the one recipe, or each of
 * "variants"; parameters are all "{}". */
static void
store_plain(const cJSON *const *m, struct jobspec *out, struct scratch *sc,
            struct request_tally *t)
{
    const cJSON *it = m[M_VARIANTS] ? m[M_VARIANTS]->child : m[M_RECIPE];
    const char *where = m[M_VARIANTS] ? "/variants" : "/recipe";

    for (int k = 0; k < out->n_variants && it; k++, it = it->next) {
        size_t n = store_text(it, &out->recipes[k], where, t);
        if (!out->recipes[k])
            return; /* recorded by store_text */
        out->parameters[k] = malloc(3);
        if (!out->parameters[k]) {
            request_tally_nomem(t, where);
            return;
        }
        memcpy(out->parameters[k], "{}", 3);
        if (!spend(sc, n + 2, where, t))
            return;
        if (!m[M_VARIANTS])
            break;
    }
}

/* The checks of jobspec_parse, on an object doc; the members end in m. */
static void
check_body(const cJSON *doc, const cJSON **m, struct sweep *sw, bool *base_ok,
           bool *sweep_ok, struct scratch *sc, struct request_tally *t)
{
    int mark;

    request_walk_members(doc, "", member_names, M_COUNT, m, "a job", t);
    if (m[M_NAME])
        check_name(m[M_NAME], t);
    mark = request_tally_mark(t);
    if (!m[M_AIRFOIL]) {
        request_tally_add(t, false, "/airfoil", "\"airfoil\" is required.");
    } else {
        struct airfoil_json_airfoil af; /* checked, then dropped */
        request_tally_took(
            t, mark,
            airfoil_json_parse(m[M_AIRFOIL], "/airfoil", &af, t->errs));
        airfoil_json_clear(&af);
    }
    check_form(m, t);
    if (m[M_RECIPE]) {
        mark = request_tally_mark(t);
        *base_ok =
            recipe_parse(m[M_RECIPE], "/recipe", &sc->rec, t->errs) == CF_OK;
        request_tally_took(t, mark, *base_ok ? CF_OK : CF_EINVAL);
    }
    if (m[M_VARIANTS])
        check_variants(m[M_VARIANTS], sc, t);
    if (m[M_SWEEP] && m[M_RECIPE])
        *sweep_ok = sweep_check(m[M_SWEEP], m[M_RECIPE], sw, t);
}

enum cf_status
jobspec_parse(const cJSON *doc, struct jobspec *out, struct recipe_errors *errs)
{
    struct request_tally t;
    const cJSON *m[M_COUNT] = {NULL};
    struct sweep sw = {0};
    struct scratch *sc;
    bool base_ok = false, sweep_ok = false, store;
    enum cf_status st;

    request_tally_init(&t, errs);
    jobspec_init(out);
    if (!out) {
        request_tally_add(&t, false, "", "jobspec_parse: out is NULL.");
        return CF_EINVAL;
    }
    if (!cJSON_IsObject(doc)) {
        request_tally_add(&t, false, "",
                          "The request body must be a JSON "
                          "object with \"airfoil\" and \"recipe\" or "
                          "\"variants\", not %s.",
                          request_type_name(doc));
        return CF_EINVAL;
    }
    sc = calloc(1, sizeof *sc);
    if (!sc) {
        request_tally_nomem(&t, "");
        return CF_ENOMEM;
    }
    check_body(doc, m, &sw, &base_ok, &sweep_ok, sc, &t);
    store = !t.n_errors && !t.nomem &&
            store_common(doc, m,
                         m[M_VARIANTS] ? cJSON_GetArraySize(m[M_VARIANTS])
                         : m[M_SWEEP]  ? sw.n_variants
                                       : 1,
                         out, &t);
    if (m[M_SWEEP] && base_ok && sweep_ok && !t.nomem)
        sweep_expand(m[M_RECIPE], &sw, out, store, sc, &t);
    else if (store)
        store_plain(m, out, sc, &t);
    sweep_free(&sw);
    free(sc);
    st = request_tally_status(&t);
    if (st != CF_OK)
        jobspec_clear(out);
    return st;
}

/* ---------------------------------------------------- result documents */

static void
num(struct jsonw *w, const char *key, double v)
{
    jsonw_key(w, key);
    jsonw_number_or_null(w, v);
}

static void
write_row_step(struct jsonw *w, const struct run_result *r, int ks)
{
    const struct cf_step_info *in = &r->step[ks];
    jsonw_begin_object(w);
    jsonw_key(w, "surface");
    jsonw_string(w, recipe_surface_name(r->step_surface[ks]));
    jsonw_key(w, "method");
    jsonw_string(w, recipe_method_name(r->step_method[ks]));
    jsonw_key(w, "outcome");
    jsonw_string(w, document_outcome_name(in->outcome));
    jsonw_key(w, "met");
    jsonw_bool(w, r->step_met[ks]);
    if (r->step_eps_kind[ks] == RECIPE_EPS_SEARCH && r->goal) {
        jsonw_key(w, "target_outcome");
        jsonw_string(w, r->goal[ks].met ? "target_met" : "target_unreachable");
    }
    num(w, "epsilon_target", in->epsilon_target);
    num(w, "epsilon_achieved", in->epsilon_achieved);
    num(w, "max_abs_change", in->max_abs_change);
    num(w, "roughness_before", in->roughness_before);
    num(w, "roughness_after", in->roughness_after);
    jsonw_key(w, "thickness");
    jsonw_begin_array(w);
    int n = in->n_stations < 0                     ? 0
            : in->n_stations > CF_MAX_STATIONS + 1 ? CF_MAX_STATIONS + 1
                                                   : in->n_stations;
    for (int k = 0; k < n; k++) {
        jsonw_begin_object(w);
        num(w, "x", in->station[k]);
        num(w, "before", in->thickness_before[k]);
        num(w, "after", in->thickness_after[k]);
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
    jsonw_end_object(w);
}

enum cf_status
jobspec_summary_row(const struct run_result *r, const struct recipe *recipe,
                    char **out, size_t *len, struct cf_error *err)
{
    struct jsonw w;

    if (len)
        *len = 0;
    if (out)
        *out = NULL;
    if (!r || !out)
        return CF_ERROR(err, CF_EINVAL, "jobspec_summary_row: %s is NULL",
                        r ? "out" : "r");
    if (r->n_steps < 0 || r->n_steps > RECIPE_MAX_STEPS ||
        (recipe && recipe->n_steps != r->n_steps))
        return CF_ERROR(err, CF_EINVAL,
                        "jobspec_summary_row: the result "
                        "has %d steps, the recipe %d",
                        r->n_steps, recipe ? recipe->n_steps : -1);
    jsonw_init(&w, 0);
    jsonw_begin_object(&w);
    jsonw_key(&w, "all_reached");
    jsonw_bool(&w, r->all_reached);
    jsonw_key(&w, "all_met");
    jsonw_bool(&w, r->all_met);
    num(&w, "max_change", r->max_change);
    jsonw_key(&w, "steps");
    jsonw_begin_array(&w);
    for (int i = 0; i < r->n_steps; i++)
        write_row_step(&w, r, i);
    jsonw_end_array(&w);
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}

/* Writes the members of an upper or lower step beyond surface, method
 * and epsilon: every one recipe_parse takes, so the step reads back as
 * itself ("alpha_bar" only when set: absent means "from the data"). */
static void
write_surface_members(struct jsonw *w, const struct cf_surface_settings *s)
{
    static const char *const knots[] = {"auto", "off"};
    jsonw_key(w, "segment");
    jsonw_begin_array(w);
    jsonw_number_or_null(w, s->x_start);
    jsonw_number_or_null(w, s->x_end);
    jsonw_end_array(w);
    if (s->n_stations > 0 || s->thickness_max) {
        int n =
            s->n_stations < CF_MAX_STATIONS ? s->n_stations : CF_MAX_STATIONS;
        jsonw_key(w, "thickness");
        jsonw_begin_object(w);
        jsonw_key(w, "at");
        jsonw_doubles_or_null(w, s->stations, (size_t)(n > 0 ? n : 0));
        jsonw_key(w, "max");
        jsonw_bool(w, s->thickness_max);
        jsonw_key(w, "mode");
        jsonw_string(w, s->thickness_mode == CF_THICKNESS_EXACT ? "exact"
                                                                : "nearest");
        jsonw_end_object(w);
    }
    jsonw_key(w, "knot_reduction");
    if (s->knot_reduction == CF_KNOTS_FIXED)
        jsonw_int(w, s->n0);
    else
        jsonw_string(w, knots[s->knot_reduction == CF_KNOTS_OFF]);
    num(w, "tau0", s->tau0);
    jsonw_key(w, "tau");
    jsonw_string(w, s->tau == CF_TAU_UNIFORM ? "uniform" : "paper");
    if (s->alpha_bar > 0)
        num(w, "alpha_bar", s->alpha_bar);
}

/* Writes "epsilon" as the step means it (a number, {"max": x}, or the
 * search range) and the step's "target". */
static void
write_epsilon(struct jsonw *w, const struct recipe_step *s, double eps)
{
    jsonw_key(w, "epsilon");
    if (s->eps_kind == RECIPE_EPS_EXACT) {
        jsonw_number_or_null(w, eps);
        return;
    }
    jsonw_begin_object(w);
    if (s->eps_kind == RECIPE_EPS_SEARCH && s->has_target)
        num(w, "min", s->target.eps_min);
    num(w, "max",
        s->eps_kind == RECIPE_EPS_SEARCH && s->has_target ? s->target.eps_max
                                                          : eps);
    jsonw_end_object(w);
    if (!s->has_target)
        return;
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
            jsonw_doubles_or_null(w, s->target.monotone[k], 2);
        jsonw_end_array(w);
    }
    if (s->target.accept_bounds) {
        jsonw_key(w, "accept_bounds");
        jsonw_bool(w, true);
    }
    jsonw_end_object(w);
}

/* Writes the steps of one preset recipe, every member written. */
static void
write_preset_steps(struct jsonw *w, const struct recipe *r)
{
    jsonw_key(w, "steps");
    jsonw_begin_array(w);
    for (int i = 0; i < r->n_steps; i++) {
        const struct recipe_step *s = &r->steps[i];
        jsonw_begin_object(w);
        jsonw_key(w, "surface");
        jsonw_string(w, recipe_surface_name(s->surface));
        jsonw_key(w, "method");
        jsonw_string(w, recipe_method_name(s->method));
        if (s->surface == RECIPE_LE) {
            write_epsilon(w, s, s->le.epsilon);
            num(w, "beta", s->le.beta);
            num(w, "delta", s->le.delta);
            jsonw_key(w, "fix_le_point");
            jsonw_bool(w, s->le.fix_le_point);
        } else {
            write_epsilon(w, s, s->surf.epsilon);
            write_surface_members(w, &s->surf);
        }
        jsonw_end_object(w);
    }
    jsonw_end_array(w);
}

enum cf_status
jobspec_presets_write(char **out, size_t *len, struct cf_error *err)
{
    struct jsonw w;
    struct recipe *r;

    if (len)
        *len = 0;
    if (!out)
        return CF_ERROR(err, CF_EINVAL, "jobspec_presets_write: out is NULL");
    *out = NULL;
    r = malloc(sizeof *r);
    if (!r)
        return CF_ERROR(err, CF_ENOMEM, "out of memory for a recipe");
    jsonw_init(&w, 0);
    jsonw_begin_object(&w);
    jsonw_key(&w, "presets");
    jsonw_begin_array(&w);
    for (int i = 0; i < recipe_preset_count(); i++) {
        struct cf_error e;
        cf_error_init(&e);
        if (recipe_preset(recipe_preset_name(i), r, &e) != CF_OK) {
            jsonw_clear(&w);
            free(r);
            return CF_ERROR(err, CF_EINTERNAL, "preset %d: %s", i, e.msg);
        }
        jsonw_begin_object(&w);
        jsonw_key(&w, "name");
        jsonw_string(&w, recipe_preset_name(i));
        jsonw_key(&w, "description");
        jsonw_string(&w, recipe_preset_description(i));
        write_preset_steps(&w, r);
        jsonw_end_object(&w);
    }
    jsonw_end_array(&w);
    jsonw_end_object(&w);
    free(r);
    return jsonw_take(&w, out, len, err);
}
