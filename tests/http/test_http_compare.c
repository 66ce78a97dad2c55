/*
 * test_http_compare.c - POST /v1/compare against a running build/cfacsd,
 * once with --workers 1 and once with --workers 3 (style.md rule 15): the
 * comparison document (bit-identical, timings masked, to the in-process
 * run of api/compare.h, and with the paper's Fig. 5 finding in it), field
 * errors (422 with pointers), the other error classes of the route
 * (400, 415, 422 unusable-geometry), the CORS preflight; then the
 * responses this program recorded are validated against openapi.yaml
 * with scripts/check-openapi.sh.
 *
 * Each scenario returns a bit-coded failure value (bit k = step k red);
 * the x-req ids of openapi.yaml that a step covers are cited in its
 * comment.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include "api/compare.h"
#include "api/compare_request.h"

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static struct hdaemon *D; /* the daemon of the current round */
static char *sc_text;     /* tests/data/airfoils/sc20714.dat */
static char *sc_quoted;   /* sc_text as a JSON string */
static char why[512];     /* h_problem's explanation */

static bool
prob(const struct hresp *r, int status, const char *slug)
{
    return h_problem(r, status, slug, "/v1/compare", why, sizeof why);
}

/* The document api/ writes for body, timings masked; NULL on error. */
static char *
inproc_compare(const char *body)
{
    cJSON *doc = cJSON_Parse(body);
    struct compare_request req;
    struct compare_result r;
    struct cf_error err;
    char *text = NULL, *masked = NULL;
    size_t len = 0;
    cf_error_init(&err);
    compare_result_init(&r);
    if (compare_request_parse(doc, false, &req, NULL) == CF_OK &&
        compare_run(&req.airfoil.data, req.airfoil.normalize, &req.spec, &r,
                    &err) == CF_OK &&
        compare_document_write(&r, req.airfoil.data.name, &text, &len,
                               &err) == CF_OK)
        masked = h_masked(text);
    free(text);
    compare_result_clear(&r);
    compare_request_clear(&req);
    cJSON_Delete(doc);
    return masked;
}

/* The method object named m of a comparison document. */
static const cJSON *
method_of(const cJSON *doc, const char *m)
{
    const cJSON *ms = cJSON_GetObjectItemCaseSensitive(doc, "methods");
    for (const cJSON *e = ms ? ms->child : NULL; e; e = e->next) {
        const char *name = hj_str(e, "method");
        if (name && !strcmp(name, m))
            return e;
    }
    return NULL;
}

/* The te entry's mean change of a method's curvature bias. */
static double
te_bias(const cJSON *m)
{
    const cJSON *b = cJSON_GetObjectItemCaseSensitive(m, "curvature_bias");
    for (const cJSON *e = b ? b->child : NULL; e; e = e->next) {
        const char *g = hj_str(e, "region");
        if (g && !strcmp(g, "te"))
            return hj_num(e, "mean_change");
    }
    return NAN;
}

/* R-CMP-001, R-CMP-004, R-CMP-005, R-CMP-006: the comparison document of
 * the paper's Fig. 5 situation, as api/ makes it (each method's run
 * equal to the in-process one, its members validated against the spec). */
static unsigned
scenario_document(void)
{
    unsigned f = 0;
    char *body = h_fmt("{\"airfoil\":{\"text\":%s},\"step\":{\"surface\":"
                       "\"lower\",\"epsilon\":0.01}}",
                       sc_quoted);
    struct hresp r;
    hc_post(D, "/v1/compare", body, &r);
    cJSON *doc = hc_json(&r);
    STEP(f, 0, r.status == 200 && doc &&
                   h_header_is(&r, "content-type", "application/json"),
         "status %ld %.300s", r.status, r.body);
    STEP(f, 1, hj_len(doc, "methods") == 3 && hj_len(doc, "regions") == 3 &&
                   !strcmp(hj_str(doc, "curvature") ? hj_str(doc, "curvature")
                                                    : "",
                           "analytic"),
         "members: %d methods", hj_len(doc, "methods"));
    double cf = te_bias(method_of(doc, "cfacs"));
    double ss = te_bias(method_of(doc, "smoothing_spline"));
    STEP(f, 2, fabs(ss) > fabs(cf), "TE bias: spline %g, CFACS %g", ss, cf);
    char *mine = inproc_compare(body);
    char *theirs = r.status == 200 ? h_masked(r.body) : NULL;
    STEP(f, 3, mine && theirs && !strcmp(mine, theirs),
         "daemon and in-process documents differ (%zu, %zu bytes)",
         mine ? strlen(mine) : 0, theirs ? strlen(theirs) : 0);
    free(mine);
    free(theirs);
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);

    /* a segment run of two methods, in the order asked */
    body = h_fmt("{\"airfoil\":{\"text\":%s},\"step\":{\"surface\":\"upper\","
                 "\"epsilon\":0.02,\"segment\":[0.04,0.5]},\"methods\":"
                 "[\"cdisc\",\"cfacs\"]}",
                 sc_quoted);
    hc_post(D, "/v1/compare", body, &r);
    doc = hc_json(&r);
    const cJSON *m0 = cJSON_GetArrayItem(
        cJSON_GetObjectItemCaseSensitive(doc, "methods"), 0);
    STEP(f, 4, r.status == 200 && hj_len(doc, "methods") == 2 &&
                   !strcmp(hj_str(m0, "method") ? hj_str(m0, "method") : "",
                           "cdisc") &&
                   hj_len(m0, "blending") == 2,
         "segment run: status %ld", r.status);
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);
    return f;
}

/* R-CMP-002, R-CMP-003, R-RUN-001: field errors, all at once, with
 * their pointers. */
static unsigned
scenario_field_errors(void)
{
    unsigned f = 0;
    char *body = h_fmt("{\"airfoil\":{\"text\":%s},\"step\":{\"surface\":"
                       "\"le\",\"epsilon\":0.01,\"cdisc\":{\"lambda\":2}},"
                       "\"methods\":[\"cfacs\",\"cfacs\"],\"recipe\":{}}",
                       sc_quoted);
    struct hresp r;
    hc_post(D, "/v1/compare", body, &r);
    STEP(f, 0, prob(&r, 422, "invalid-field"), "%s %.300s", why, r.body);
    STEP(f, 1, h_has_error_pointer(&r, "/step/surface") &&
                   h_has_error_pointer(&r, "/step/cdisc/lambda") &&
                   h_has_error_pointer(&r, "/methods/1") &&
                   h_has_error_pointer(&r, "/recipe"),
         "pointers: %.600s", r.body);
    cJSON *doc = hc_json(&r);
    STEP(f, 2, hj_len(doc, "errors") == 4, "%d errors", hj_len(doc, "errors"));
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);
    hc_post(D, "/v1/compare", "{\"step\":{\"surface\":\"upper\"}}", &r);
    STEP(f, 3, prob(&r, 422, "invalid-field") &&
                   h_has_error_pointer(&r, "/airfoil") &&
                   h_has_error_pointer(&r, "/step/epsilon"),
         "required members: %s %.300s", why, r.body);
    hc_clear(&r);
    return f;
}

/* The route's other errors: 400 (not JSON), 415 (not JSON content),
 * 422 unusable-geometry (a method cannot use the airfoil). */
static unsigned
scenario_other_errors(void)
{
    unsigned f = 0;
    struct hresp r;
    hc_post(D, "/v1/compare", "{\"step\":", &r);
    STEP(f, 0, prob(&r, 400, "invalid-json"), "%s %.200s", why, r.body);
    hc_clear(&r);
    hc_do(D,
          &(struct hreq){.path = "/v1/compare", .body = "{}",
                         .content_type = "text/plain"},
          &r);
    STEP(f, 1, prob(&r, 415, "unsupported-media-type"), "%s %.200s", why,
         r.body);
    hc_clear(&r);
    /* normalize false with the LE away from (0, 0) */
    hc_post(D, "/v1/compare",
            "{\"airfoil\":{\"normalize\":false,"
            "\"upper\":[[0,0.01],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0]],"
            "\"lower\":[[0,0.01],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
            "[1,0]]},\"step\":{\"surface\":\"upper\",\"epsilon\":0.01}}",
            &r);
    STEP(f, 2, prob(&r, 422, "unusable-geometry"), "%s %.300s", why, r.body);
    hc_clear(&r);
    return f;
}

/* The CORS preflight of the route. */
static unsigned
scenario_preflight(void)
{
    unsigned f = 0;
    struct hresp r;
    hc_do(D, &(struct hreq){.method = "OPTIONS", .path = "/v1/compare"}, &r);
    const char *allow = hc_header(&r, "allow");
    STEP(f, 0, r.status == 204 && allow &&
                   h_same_methods(allow, "POST, OPTIONS"),
         "status %ld Allow %s", r.status, allow ? allow : "(none)");
    hc_clear(&r);
    hc_get(D, "/v1/compare", &r);
    STEP(f, 1, r.status == 405, "GET: status %ld", r.status);
    hc_clear(&r);
    return f;
}

static const struct h_scenario scenarios[] = {
    {"document", scenario_document, false},
    {"field_errors", scenario_field_errors, false},
    {"other_errors", scenario_other_errors, false},
    {"preflight", scenario_preflight, false},
};

static void
run_round(int workers)
{
    char wbuf[16];
    snprintf(wbuf, sizeof wbuf, "%d", workers);
    const char *flags[] = {"--workers", wbuf, NULL};
    D = hd_start(flags);
    CHECK(D != NULL, "workers %d: the daemon starts", workers);
    if (!D)
        return;
    h_run_scenarios(D, workers, scenarios,
                    sizeof scenarios / sizeof scenarios[0], true);
    struct h_round_end e = h_end_round(D);
    D = NULL;
    CHECK(e.alive, "workers %d: the daemon is still running", workers);
    CHECK(e.exit_status == 0, "workers %d: SIGTERM exit status %d", workers,
          e.exit_status);
    CHECK(e.reports == 0, "workers %d: sanitizer reports", workers);
}

/* Copies this program's records of CFACS_RECORD_DIR into a fresh folder
 * and validates them with scripts/check-openapi.sh (lint and schemas, no
 * coverage: the other programs cover the other routes). */
static void
validate_records(void)
{
    const char *dir = getenv("CFACS_RECORD_DIR");
    if (!dir || !*dir) {
        printf("test_http_compare: CFACS_RECORD_DIR unset; records not "
               "validated here (scripts/run-tests.sh sets it)\n");
        return;
    }
    char tmp[] = "/tmp/cfacs_cmp_records_XXXXXX", prefix[128];
    CHECK(mkdtemp(tmp) != NULL, "%s", "mkdtemp for the records");
    snprintf(prefix, sizeof prefix, "%s-%d-", harness_program(),
             (int)getpid());
    DIR *d = opendir(dir);
    int copied = 0;
    for (struct dirent *e = d ? readdir(d) : NULL; e; e = readdir(d)) {
        if (strncmp(e->d_name, prefix, strlen(prefix)) != 0)
            continue;
        char *src = h_fmt("%s/%s", dir, e->d_name);
        char *dst = h_fmt("%s/%s", tmp, e->d_name);
        size_t len = 0;
        char *text = h_read_file(src, &len);
        FILE *f = text ? fopen(dst, "wb") : NULL;
        if (f && fwrite(text, 1, len, f) == len)
            copied++;
        if (f)
            fclose(f);
        free(text);
        free(src);
        free(dst);
    }
    if (d)
        closedir(d);
    CHECK(copied >= 10, "%d records of this program", copied);
    char *cmd = h_fmt("bash scripts/check-openapi.sh '%s' > '%s/out.txt' "
                      "2>&1",
                      tmp, tmp);
    int st = system(cmd);
    char *out = h_fmt("%s/out.txt", tmp);
    char *text = h_read_file(out, NULL);
    bool ok = st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0;
    CHECK(ok, "check-openapi on %d records: %s", copied,
          text ? text : "(no output)");
    char *rm = h_fmt("rm -rf '%s'", tmp);
    if (system(rm) != 0)
        fprintf(stderr, "test_http_compare: could not remove %s\n", tmp);
    free(rm);
    free(text);
    free(out);
    free(cmd);
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    sc_text = h_airfoil_file("sc20714.dat");
    CHECK(sc_text != NULL, "tests/data/airfoils/sc20714.dat readable");
    if (!sc_text)
        return check_summary("test_http_compare");
    sc_quoted = h_json_string(sc_text);
    run_round(1);
    run_round(3);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0, "%d responses without X-Request-Id or "
          "Cache-Control: no-store; last: %s", missing, last);
    validate_records();
    free(sc_quoted);
    free(sc_text);
    printf("test_http_compare: %.1f s\n", h_now() - t0);
    return check_summary("test_http_compare");
}
