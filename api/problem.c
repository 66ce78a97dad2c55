/*
 * problem.c - the table of problem kinds (problem.h) and the writer of
 * problem documents.
 *
 * Design: one const table indexed by enum problem_kind holds status, type
 * URI and title, so the HTTP side of an error is decided in one place; a
 * _Static_assert keeps it the size of the enum. Documents are written with
 * jsonw, which guarantees valid UTF-8 output.
 */
#include "api/problem.h"

#include "api/jsonw.h"

#include <stdio.h>
#include <string.h>

#define URN "urn:cfacs:problem:"

/* One row of the table in docs/http-api.md. */
struct problem_row {
    int status;        /* HTTP status */
    const char *slug;  /* type after URN */
    const char *uri;   /* URN slug */
    const char *title; /* short fixed title */
};

#define ROW(status, slug, title)                                               \
    {                                                                          \
        status, slug, URN slug, title                                          \
    }

static const struct problem_row rows[] = {
    [PROBLEM_INVALID_JSON] = ROW(400, "invalid-json", "Invalid JSON"),
    [PROBLEM_TOO_DEEP] = ROW(400, "too-deep", "JSON nested too deep"),
    [PROBLEM_INVALID_PARAMETER] =
        ROW(400, "invalid-parameter", "Invalid parameter"),
    [PROBLEM_NOT_FOUND] = ROW(404, "not-found", "Not found"),
    [PROBLEM_METHOD_NOT_ALLOWED] =
        ROW(405, "method-not-allowed", "Method not allowed"),
    [PROBLEM_NOT_ACCEPTABLE] = ROW(406, "not-acceptable", "Not acceptable"),
    [PROBLEM_CONFLICT] = ROW(409, "conflict", "Conflict"),
    [PROBLEM_BODY_TOO_LARGE] = ROW(413, "body-too-large", "Body too large"),
    [PROBLEM_LIMIT_EXCEEDED] = ROW(413, "limit-exceeded", "Limit exceeded"),
    [PROBLEM_UNSUPPORTED_MEDIA_TYPE] =
        ROW(415, "unsupported-media-type", "Unsupported media type"),
    [PROBLEM_INVALID_FIELD] = ROW(422, "invalid-field", "Invalid field"),
    [PROBLEM_UNUSABLE_GEOMETRY] =
        ROW(422, "unusable-geometry", "Unusable geometry"),
    [PROBLEM_NUMERICAL_FAILURE] =
        ROW(422, "numerical-failure", "Numerical failure"),
    [PROBLEM_IDEMPOTENCY_KEY_REUSE] =
        ROW(422, "idempotency-key-reuse", "Idempotency key reused"),
    [PROBLEM_INTERNAL] = ROW(500, "internal", "Internal error"),
    [PROBLEM_OVERLOADED] = ROW(503, "overloaded", "Overloaded"),
    [PROBLEM_DEADLINE_EXCEEDED] =
        ROW(503, "deadline-exceeded", "Deadline exceeded"),
    [PROBLEM_OUT_OF_MEMORY] = ROW(503, "out-of-memory", "Out of memory"),
    [PROBLEM_UNAVAILABLE] = ROW(503, "unavailable", "Service unavailable"),
    [PROBLEM_UNAUTHORIZED] = ROW(401, "unauthorized", "Unauthorized"),
    [PROBLEM_FORBIDDEN] = ROW(403, "forbidden", "Forbidden"),
    [PROBLEM_MISDIRECTED] =
        ROW(421, "misdirected-request", "Misdirected request"),
    [PROBLEM_BAD_REQUEST] = ROW(400, "bad-request", "Bad request"),
    [PROBLEM_NOT_IMPLEMENTED] = ROW(501, "not-implemented", "Not implemented"),
};

_Static_assert(sizeof rows / sizeof rows[0] == PROBLEM_KIND_COUNT,
               "one table row per problem kind");

static const struct problem_row *
row(enum problem_kind kind)
{
    unsigned k = (unsigned)kind;
    return &rows[k < PROBLEM_KIND_COUNT ? k : PROBLEM_INTERNAL];
}

int
problem_status(enum problem_kind kind)
{
    return row(kind)->status;
}

const char *
problem_slug(enum problem_kind kind)
{
    return row(kind)->slug;
}

const char *
problem_type_uri(enum problem_kind kind)
{
    return row(kind)->uri;
}

const char *
problem_title(enum problem_kind kind)
{
    return row(kind)->title;
}

enum problem_kind
problem_kind_for_parse(enum cf_status code)
{
    switch (code) {
    case CF_EPARSE:
        return PROBLEM_INVALID_JSON;
    case CF_ELIMIT:
        return PROBLEM_LIMIT_EXCEEDED;
    case CF_EINVAL:
        return PROBLEM_INVALID_FIELD;
    case CF_ENOMEM:
        return PROBLEM_OUT_OF_MEMORY;
    default:
        return PROBLEM_INTERNAL;
    }
}

enum problem_kind
problem_kind_for_run(enum cf_status code)
{
    switch (code) {
    case CF_EINVAL:
        return PROBLEM_UNUSABLE_GEOMETRY;
    case CF_ENUMERIC:
    case CF_EMAXITER:
        return PROBLEM_NUMERICAL_FAILURE;
    case CF_ELIMIT:
        return PROBLEM_LIMIT_EXCEEDED;
    case CF_ENOMEM:
        return PROBLEM_OUT_OF_MEMORY;
    default:
        return PROBLEM_INTERNAL;
    }
}

void
problem_detail_for_errors(const struct recipe_errors *errs, char *buf,
                          size_t size)
{
    int n = recipe_errors_total(errs);
    if (!buf || size == 0)
        return;
    snprintf(buf, size,
             n == 1 ? "%d field is invalid." : "%d fields are invalid.", n);
}

/* Writes key and s, cut to PROBLEM_TEXT_MAX bytes at a character
 * boundary (jsonw replaces whatever is ill-formed besides). */
static void
text_member(struct jsonw *w, const char *key, const char *s)
{
    size_t n = strlen(s);
    if (n > PROBLEM_TEXT_MAX) {
        n = PROBLEM_TEXT_MAX;
        while (n > 0 && ((unsigned char)s[n] & 0xC0u) == 0x80u)
            n--;
    }
    jsonw_key(w, key);
    jsonw_string_n(w, s, n);
}

enum cf_status
problem_write(enum problem_kind kind, const char *detail, const char *instance,
              const char *request_id, const struct recipe_errors *errors,
              char **out, size_t *len, struct cf_error *err)
{
    struct jsonw w;
    const struct problem_row *r = row(kind);

    if (len)
        *len = 0;
    if (!out)
        return CF_ERROR(err, CF_EINVAL, "problem_write: out is NULL");
    *out = NULL;
    jsonw_init(&w, 0);
    jsonw_begin_object(&w);
    jsonw_key(&w, "type");
    jsonw_string(&w, r->uri);
    jsonw_key(&w, "title");
    jsonw_string(&w, r->title);
    jsonw_key(&w, "status");
    jsonw_int(&w, r->status);
    if (detail)
        text_member(&w, "detail", detail);
    if (instance)
        text_member(&w, "instance", instance);
    if (request_id)
        text_member(&w, "request_id", request_id);
    if (errors) {
        int n = errors->count < RECIPE_MAX_ERRORS ? errors->count
                                                  : RECIPE_MAX_ERRORS;
        jsonw_key(&w, "errors");
        jsonw_begin_array(&w);
        for (int i = 0; i < n; i++) {
            jsonw_begin_object(&w);
            const struct recipe_error *e = &errors->e[i];
            jsonw_key(&w, "pointer");
            jsonw_string_n(&w, e->pointer,
                           strnlen(e->pointer, sizeof e->pointer));
            jsonw_key(&w, "message");
            jsonw_string_n(&w, e->message,
                           strnlen(e->message, sizeof e->message));
            jsonw_end_object(&w);
        }
        jsonw_end_array(&w);
        jsonw_key(&w, "errors_more");
        jsonw_int(&w, errors->more > 0 ? errors->more : 0);
    }
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}
