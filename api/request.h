/*
 * request.h - the bodies of POST /v1/smooth and POST /v1/curvature
 * (docs/http-api.md, "Request bodies"), read from a parsed JSON document
 * into an airfoil and a recipe, with every field error collected.
 *
 * Also the small helpers the request decoders share (jobspec.c too): RFC
 * 6901 pointer building and a tally of the errors several parsers record
 * into one list. Reentrant: no global state, nothing printed.
 */
#ifndef CFACS_API_REQUEST_H
#define CFACS_API_REQUEST_H

#include "api/airfoil_json.h"
#include "api/recipe.h"
#include "core/status.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stddef.h>

/* A decoded smooth or curvature request. Caller-owned:
 * request_smooth_init, then a successful request_smooth_parse fills it,
 * request_smooth_clear frees it. */
struct request_smooth {
    struct airfoil_json_airfoil airfoil; /* "airfoil" (owned arrays) */
    struct recipe recipe; /* "recipe"; the cleanup preset when absent;
                             no steps (analysis only) for curvature */
    bool has_recipe;      /* "recipe" was given in the body */
};

/* Sets r empty (airfoil_json_init, no steps, has_recipe false). No
 * allocation. NULL is a no-op. */
void request_smooth_init(struct request_smooth *r);

/* Frees what r owns and leaves it as request_smooth_init does. NULL is a
 * no-op. */
void request_smooth_clear(struct request_smooth *r);

/* Decodes the body doc (borrowed for the call) of POST /v1/smooth
 * (curvature_only false: {"airfoil": A, "recipe": R}, "recipe" optional,
 * default {"preset": "cleanup"}) or POST /v1/curvature (curvature_only
 * true: {"airfoil": A} only).
 *
 * doc must be an object; "airfoil" is required and read by
 * airfoil_json_parse (pointers "/airfoil/..."), "recipe" by recipe_parse
 * ("/recipe/..."). Unknown members (and "recipe" in a curvature request)
 * and repeated members (the first is used) are field errors at their
 * pointer. Every error is appended to errs (not cleared first; may be
 * NULL), never stopping at the first.
 *
 * @param[out] out  treated as uninitialized; filled on success, left as
 *             request_smooth_init leaves it on failure. Allocates; free
 *             with request_smooth_clear.
 * @return CF_OK; CF_ELIMIT when every error recorded is a size limit (too
 *         many points, text too long); CF_ENOMEM when an allocation
 *         failed; CF_EINVAL for any other error (or doc/out NULL).
 * Complexity O(size of doc). */
enum cf_status request_smooth_parse(const cJSON *doc, bool curvature_only,
                                    struct request_smooth *out,
                                    struct recipe_errors *errs) CF_WARN_UNUSED;

/* Writes base + "/" + token into out (size bytes, NUL-terminated) with
 * token escaped per RFC 6901 ('~' as "~0", '/' as "~1"). When it does not
 * fit, the text is cut at a UTF-8 character boundary and never inside an
 * escape. base NULL means "". */
void request_pointer_append(char *out, size_t size, const char *base,
                            const char *token);

/* Counts the errors several parsers append to one list during one
 * decoding call, to derive its status. */
struct request_tally {
    struct recipe_errors *errs; /* the caller's list (may be NULL) */
    int n_errors;               /* errors of this call */
    int n_limit;                /* of which size or count limits */
    bool nomem;                 /* an allocation failed */
};

/* Starts a tally over errs (borrowed; may be NULL). */
void request_tally_init(struct request_tally *t, struct recipe_errors *errs);

/* Records one error (appended to the list); limit marks a size or count
 * limit. */
void request_tally_add(struct request_tally *t, bool limit, const char *pointer,
                       const char *fmt, ...) CF_PRINTF(4, 5);

/* Records an allocation failure (one error at pointer, the first time). */
void request_tally_nomem(struct request_tally *t, const char *pointer);

/* Accounts for a parser that appended to the list and returned st:
 * before is recipe_errors_total() of the list before the call. Its errors
 * count as limits when st is CF_ELIMIT; st CF_ENOMEM marks nomem; a
 * failure that recorded nothing counts as one error. */
void request_tally_took(struct request_tally *t, int before, enum cf_status st);

/* recipe_errors_total of the list (0 without one). */
int request_tally_mark(const struct request_tally *t);

/* CF_OK without errors, else CF_ENOMEM, CF_ELIMIT (only limits) or
 * CF_EINVAL. */
enum cf_status request_tally_status(const struct request_tally *t);

/* Copies s into dst (size bytes, at least 8), shortened to 40 bytes at a
 * UTF-8 character boundary with "..." appended when longer, for quoting
 * user text in a message. Returns dst. */
const char *request_quote(char *dst, size_t size, const char *s);

/* "a string", "an array", "null", ... for a message about the wrong type
 * of v ("nothing" for NULL). Static string. */
const char *request_type_name(const cJSON *v);

/* Walks the members of the object obj (pointer prefix) in document order:
 * found[k] becomes the first member named names[k] (NULL when absent);
 * unknown members ("Unknown field \"x\" in <kind>.") and repeated ones
 * are recorded in t at their pointer. */
void request_walk_members(const cJSON *obj, const char *prefix,
                          const char *const *names, int n_names,
                          const cJSON **found, const char *kind,
                          struct request_tally *t);

#endif /* CFACS_API_REQUEST_H */
