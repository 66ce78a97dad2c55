/*
 * airfoil_json.h - airfoils given as JSON (method.md 1), and the bounded
 * parsing of whole JSON documents.
 *
 * An airfoil object takes exactly one of three forms:
 *   {"coordinates": [[x, y], ...]}      one Selig contour, TE -> upper ->
 *                                       LE -> lower -> TE
 *   {"upper": [[x, y], ...], "lower": [...]}   each surface LE -> TE
 *   {"text": "<file contents>", "format": "auto"}   a coordinate file,
 *                                       read by airfoil_io_parse
 * plus the optional fields "name" (a string of at most
 * AIRFOIL_JSON_NAME_MAX bytes) and "normalize" (true or false, default
 * true). "format" (auto, selig, lednicer or two_surfaces; default auto) is
 * allowed only with "text".
 *
 * Field errors are collected, never stopping at the first, into the same
 * struct recipe_errors the recipe parser uses (api/recipe.h), each with the
 * RFC 6901 pointer of the offending value ("/airfoil/coordinates/17/1")
 * and one sentence. Reentrant: no global state, nothing printed.
 */
#ifndef CFACS_API_AIRFOIL_JSON_H
#define CFACS_API_AIRFOIL_JSON_H

#include <cJSON.h>
#include <stdbool.h>
#include <stddef.h>

#include "api/airfoil_io.h"
#include "api/recipe.h"
#include "core/status.h"

/* Longest "name", in bytes (excluding the NUL). */
#define AIRFOIL_JSON_NAME_MAX ((size_t)200)
/* Largest JSON document airfoil_json_doc_parse accepts, in bytes. */
#define AIRFOIL_JSON_DOC_MAX_BYTES ((size_t)16 * 1024 * 1024)
/* Deepest nesting of arrays and objects airfoil_json_doc_parse accepts
 * (the airfoil forms need 3 levels below the document's root). */
#define AIRFOIL_JSON_MAX_DEPTH 32

/* Which form an airfoil object used. Values are stable. */
enum airfoil_json_form {
    AIRFOIL_JSON_NONE = 0,        /* nothing parsed (init, or failure) */
    AIRFOIL_JSON_COORDINATES = 1, /* "coordinates": one Selig contour */
    AIRFOIL_JSON_SURFACES = 2,    /* "upper" and "lower" */
    AIRFOIL_JSON_TEXT = 3,        /* "text" (+ "format") */
};

/* A parsed airfoil object. Caller-owned: airfoil_json_init, then a
 * successful airfoil_json_parse fills it, airfoil_json_clear frees it. */
struct airfoil_json_airfoil {
    /* The surfaces, each LE -> TE, values bit-identical to the input
     * numbers, and the name (the "name" field; for "text" without one,
     * the file's title; "" when none; never NULL once filled). format is
     * SELIG for "coordinates", TWO_SURFACES for "upper"/"lower", and the
     * layout read for "text". upper.line[i] / lower.line[i] hold the
     * source of each point: for "text" the 1-based line number, for the
     * other forms the 0-based index of the point in its JSON array
     * ("coordinates", "upper" or "lower"), so callers can build pointers
     * such as /airfoil/coordinates/<index>. */
    struct airfoil_io_data data;
    bool normalize;              /* "normalize" (default true) */
    enum airfoil_json_form form; /* the form used */
};

/* Sets af to empty (airfoil_io_init on data, normalize true, form NONE).
 * No allocation. NULL is a no-op. */
void airfoil_json_init(struct airfoil_json_airfoil *af);

/* Frees what af owns and leaves it as airfoil_json_init does. NULL, and a
 * struct that was only initialized, are no-ops. */
void airfoil_json_clear(struct airfoil_json_airfoil *af);

/* Validates the airfoil object json (borrowed for the call) and fills out.
 *
 * prefix is the JSON pointer of json in the caller's document ("" for the
 * root, "/airfoil" when embedded; NULL means ""); every error pointer
 * starts with it. Errors are appended to errs without clearing it (call
 * recipe_errors_init first), so several parts of a document share one
 * list; errs may be NULL when only the status matters.
 *
 * Checks: json is an object; unknown and repeated fields (only the first
 * occurrence is used); exactly one form; every point an array of exactly
 * two finite numbers; at least AIRFOIL_IO_MIN_POINTS and at most
 * AIRFOIL_IO_MAX_POINTS points per surface and on both together (a
 * limit error at <prefix>) (the "coordinates" contour is
 * split at the point of smallest x, ties going to the one farthest from
 * the midpoint of the first and last points, exactly as the Selig file
 * reader does; both surfaces share that LE point); the "text" is read by
 * airfoil_io_parse (its message is carried, pointer <prefix>/text); the
 * "format" name; "name" a string of at most AIRFOIL_JSON_NAME_MAX bytes;
 * "normalize" a boolean. Geometry checks (monotonic x, LE at the origin
 * when normalize is false) are left to the normalization step.
 *
 * @param[out] out  treated as uninitialized (clear a previous result
 *             first); filled on success, left as airfoil_json_init leaves
 *             it on failure. Allocates; free with airfoil_json_clear.
 * @return CF_OK; CF_ELIMIT when every error this call recorded is a size
 *         limit (too many points, text too long); CF_EINVAL when it
 *         recorded any other error (or json/out is NULL); CF_ENOMEM on an
 *         allocation failure (an error is recorded too, pointer prefix).
 * Complexity O(size of json) time and memory.
 */
enum cf_status airfoil_json_parse(const cJSON *json, const char *prefix,
                                  struct airfoil_json_airfoil *out,
                                  struct recipe_errors *errs) CF_WARN_UNUSED;

/* Checks that the raw JSON text buf[0..len) nests arrays and objects at
 * most max_depth deep, without building anything (so it is safe to run
 * before cJSON, whose recursive parser can overflow a small stack).
 * Brackets inside strings are skipped, honouring backslash escapes; the
 * text need not be valid JSON (cJSON judges that afterwards).
 * @return CF_OK; CF_ELIMIT when the depth exceeds max_depth (the message
 *         names the byte offset, 0-based, of the first bracket too deep);
 *         CF_EINVAL for buf NULL with len > 0 or max_depth < 1.
 * Complexity O(len) time, O(1) memory.
 */
enum cf_status airfoil_json_check_depth(const char *buf, size_t len,
                                        int max_depth,
                                        struct cf_error *err) CF_WARN_UNUSED;

/* Parses a whole JSON document: at most AIRFOIL_JSON_DOC_MAX_BYTES bytes,
 * nesting at most AIRFOIL_JSON_MAX_DEPTH deep (checked first, by
 * airfoil_json_check_depth), every number in RFC 8259 form (cJSON
 * alone would take "01", "1." and ".5"), one value and nothing but
 * whitespace after it. buf need not be NUL-terminated and is borrowed for the call.
 * @param[out] out  the tree (free with cJSON_Delete); NULL on failure
 * @return CF_OK; CF_ELIMIT for a document too large or too deep; CF_EPARSE
 *         for invalid JSON (message names the byte offset, 0-based, where
 *         cJSON stopped), an empty document or trailing non-whitespace
 *         (message names its byte offset); CF_EINVAL for NULL arguments.
 *         cJSON reports allocation failures as syntax errors, so an
 *         out-of-memory parse shows as CF_EPARSE.
 * Complexity O(len).
 */
enum cf_status airfoil_json_doc_parse(const char *buf, size_t len, cJSON **out,
                                      struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_AIRFOIL_JSON_H */
