/*
 * fuzz_request.c - libFuzzer harness for the JSON request decoders with
 * their validation, as the daemon runs them on a request body: the
 * nesting check and the strict document parser (airfoil_json_doc_parse),
 * then the three request decoders of api/ on the same document
 * (/v1/smooth's request_smooth_parse, /v1/curvature's, /v1/compare's
 * compare_request_parse and /v1/jobs's jobspec_parse), each cleared.
 * Any crash, leak or sanitizer report is a finding. Built and run by
 * make fuzz / make fuzz-smoke.
 */
#include "api/airfoil_json.h"
#include "api/compare_request.h"
#include "api/jobspec.h"
#include "api/request.h"

#include <stdint.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *text = (const char *)data;
    struct cf_error err;
    cf_error_init(&err);
    if (airfoil_json_check_depth(text, size, AIRFOIL_JSON_MAX_DEPTH, &err) !=
        CF_OK)
        return 0;
    cJSON *doc = NULL;
    if (airfoil_json_doc_parse(text, size, &doc, &err) != CF_OK)
        return 0;
    struct recipe_errors errs;
    for (int analysis = 0; analysis < 2; analysis++) {
        struct request_smooth req;
        request_smooth_init(&req);
        recipe_errors_init(&errs);
        (void)request_smooth_parse(doc, analysis != 0, &req, &errs);
        request_smooth_clear(&req);
    }
    struct compare_request *cr = malloc(sizeof *cr);
    if (cr) {
        compare_request_init(cr);
        recipe_errors_init(&errs);
        (void)compare_request_parse(doc, false, cr, &errs);
        compare_request_clear(cr);
        free(cr);
    }
    struct jobspec js;
    jobspec_init(&js);
    recipe_errors_init(&errs);
    (void)jobspec_parse(doc, &js, &errs);
    jobspec_clear(&js);
    cJSON_Delete(doc);
    return 0;
}
