/*
 * problem.h - RFC 9457 problem documents and the single table mapping
 * errors to HTTP (docs/http-api.md, "Errors"; style.md rule 6).
 *
 * One row per problem kind: its HTTP status, type URI
 * ("urn:cfacs:problem:<slug>") and title. The status codes of the layers
 * below (enum cf_status) map onto kinds here and nowhere else. Knows no
 * HTTP library: the status is just an int. Reentrant, no global mutable
 * state, nothing printed.
 */
#ifndef CFACS_API_PROBLEM_H
#define CFACS_API_PROBLEM_H

#include "api/recipe.h"
#include "core/status.h"

#include <stddef.h>

/* Longest detail, instance and request_id written, in bytes; longer ones are cut at a
 * UTF-8 character boundary (so a problem document stays small and
 * problem_write cannot hit a size limit). */
#define PROBLEM_TEXT_MAX ((size_t)2048)

/* The kinds of problem, one per row of the table in docs/http-api.md, in
 * its order. Values are stable (new kinds are added before the count). */
enum problem_kind {
    PROBLEM_INVALID_JSON = 0,           /* 400 invalid-json */
    PROBLEM_TOO_DEEP = 1,               /* 400 too-deep */
    PROBLEM_INVALID_PARAMETER = 2,      /* 400 invalid-parameter */
    PROBLEM_NOT_FOUND = 3,              /* 404 not-found */
    PROBLEM_METHOD_NOT_ALLOWED = 4,     /* 405 method-not-allowed */
    PROBLEM_NOT_ACCEPTABLE = 5,         /* 406 not-acceptable */
    PROBLEM_CONFLICT = 6,               /* 409 conflict */
    PROBLEM_BODY_TOO_LARGE = 7,         /* 413 body-too-large */
    PROBLEM_LIMIT_EXCEEDED = 8,         /* 413 limit-exceeded */
    PROBLEM_UNSUPPORTED_MEDIA_TYPE = 9, /* 415 unsupported-media-type */
    PROBLEM_INVALID_FIELD = 10,         /* 422 invalid-field */
    PROBLEM_UNUSABLE_GEOMETRY = 11,     /* 422 unusable-geometry */
    PROBLEM_NUMERICAL_FAILURE = 12,     /* 422 numerical-failure */
    PROBLEM_IDEMPOTENCY_KEY_REUSE = 13, /* 422 idempotency-key-reuse */
    PROBLEM_INTERNAL = 14,              /* 500 internal */
    PROBLEM_OVERLOADED = 15,            /* 503 overloaded */
    PROBLEM_DEADLINE_EXCEEDED = 16,     /* 503 deadline-exceeded */
    PROBLEM_OUT_OF_MEMORY = 17,         /* 503 out-of-memory */
    PROBLEM_UNAVAILABLE = 18,           /* 503 unavailable */
    PROBLEM_UNAUTHORIZED = 19,          /* 401 unauthorized */
    PROBLEM_FORBIDDEN = 20,             /* 403 forbidden */
    PROBLEM_MISDIRECTED = 21,           /* 421 misdirected-request */
    PROBLEM_BAD_REQUEST = 22,           /* 400 bad-request (HTTP framing) */
    PROBLEM_NOT_IMPLEMENTED = 23,       /* 501 not-implemented */
    PROBLEM_KIND_COUNT                  /* number of kinds; not a kind */
};

/* HTTP status of kind (400..503). A value out of range is treated as
 * PROBLEM_INTERNAL (500), here and in every function below. */
int problem_status(enum problem_kind kind);

/* The slug of kind ("invalid-field"), as in the table. Static string. */
const char *problem_slug(enum problem_kind kind);

/* The type URI of kind ("urn:cfacs:problem:invalid-field"). Static. */
const char *problem_type_uri(enum problem_kind kind);

/* The title of kind ("Invalid field"): short, fixed per kind. Static. */
const char *problem_title(enum problem_kind kind);

/* The kind for an error met while reading a request (document parsing,
 * request_smooth_parse, jobspec_parse): CF_EPARSE invalid-json, CF_ELIMIT
 * limit-exceeded, CF_EINVAL invalid-field, CF_ENOMEM out-of-memory,
 * anything else (CF_OK included: no error to report) internal. */
enum problem_kind problem_kind_for_parse(enum cf_status code);

/* The kind for an error of run_recipe: CF_EINVAL unusable-geometry,
 * CF_ENUMERIC and CF_EMAXITER numerical-failure, CF_ELIMIT
 * limit-exceeded, CF_ENOMEM out-of-memory, anything else internal. */
enum problem_kind problem_kind_for_run(enum cf_status code);

/* Writes "1 field is invalid." or "N fields are invalid." (N counting
 * the errors left out too) into buf (size bytes, NUL-terminated, cut if
 * too small), a detail for an invalid-field problem. errs NULL counts 0. */
void problem_detail_for_errors(const struct recipe_errors *errs, char *buf,
                               size_t size);

/* Writes the problem document of kind as compact JSON: "type", "title",
 * "status", then "detail", "instance" and "request_id" when non-NULL,
 * then, only when errors is non-NULL, "errors" ([{"pointer", "message"}],
 * possibly empty) and "errors_more" (errors->more, possibly 0). Strings
 * are borrowed for the call and written as valid UTF-8 JSON whatever
 * bytes they hold (ill-formed sequences become U+FFFD); detail,
 * instance and request_id are cut to PROBLEM_TEXT_MAX bytes.
 * @param[out] out  malloc'd NUL-terminated text (free with free()); NULL
 *             on failure
 * @param[out] len  its length; 0 on failure; may be NULL
 * @return CF_OK; CF_ENOMEM (CF_EINVAL for out NULL).
 * Complexity O(length of the strings + errors). */
enum cf_status problem_write(enum problem_kind kind, const char *detail,
                             const char *instance, const char *request_id,
                             const struct recipe_errors *errors, char **out,
                             size_t *len, struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_PROBLEM_H */
