/*
 * compare_request.h - the body of POST /v1/compare and of `cfacs compare
 * --request` (docs/http-api.md, openapi.yaml CompareRequest): {"airfoil":
 * AirfoilInput, "step": CompareStep, "methods": [name, ...]}, read into
 * an airfoil and a compare_spec with every field error collected (RFC
 * 6901 pointers, as recipe.h). Reentrant: no global state, nothing
 * printed.
 */
#ifndef CFACS_API_COMPARE_REQUEST_H
#define CFACS_API_COMPARE_REQUEST_H

#include "api/airfoil_json.h"
#include "api/compare.h"
#include "api/recipe.h"
#include "core/status.h"

#include <cJSON.h>
#include <stdbool.h>

/* A decoded comparison request. Caller-owned: compare_request_init, then
 * a successful compare_request_parse fills it, compare_request_clear
 * frees it. */
struct compare_request {
    struct airfoil_json_airfoil airfoil; /* "airfoil" (owned arrays) */
    bool has_airfoil;                    /* "airfoil" was read */
    struct compare_spec spec;            /* "step" and "methods" */
};

/* Sets r empty. No allocation. NULL is a no-op. */
void compare_request_init(struct compare_request *r);

/* Frees what r owns and leaves it as compare_request_init does. NULL is
 * a no-op. */
void compare_request_clear(struct compare_request *r);

/* Decodes the body doc (borrowed for the call).
 *
 * doc must be an object. "step" is required: {"surface": "upper" |
 * "lower" (required), "epsilon" (required, (0, 100]), "segment": [x0,
 * x1], "thickness": {"at": [...], "max": bool} (held by CFACS and the
 * smoothing spline, given back by CDISC's rescaling), "knot_reduction"
 * (CFACS's: "auto", "off" or n0), "cdisc": {"lambda" (0, 1], "sweeps"
 * 1..CF_CDISC_MAX_SWEEPS (default COMPARE_CDISC_SWEEPS), "param" "x" |
 * "t"}}. "methods" (optional; default all three in the order cfacs,
 * smoothing_spline, cdisc) lists distinct method names. "airfoil" is
 * read by airfoil_json_parse; it is required unless airfoil_elsewhere,
 * when the caller supplies the airfoil itself and an "airfoil" member
 * is a field error. Unknown and repeated members are field errors.
 * Errors are appended to errs (not cleared first; may be NULL), never
 * stopping at the first.
 *
 * @param[out] out treated as uninitialized; filled on success, left as
 *             compare_request_init leaves it on failure. Allocates; free
 *             with compare_request_clear.
 * @return CF_OK; CF_ELIMIT when every error is a size limit; CF_ENOMEM;
 *         CF_EINVAL for any other error. O(size of doc). */
enum cf_status compare_request_parse(const cJSON *doc, bool airfoil_elsewhere,
                                     struct compare_request *out,
                                     struct recipe_errors *errs) CF_WARN_UNUSED;

#endif /* CFACS_API_COMPARE_REQUEST_H */
