/*
 * test_http_api.c - the endpoints of docs/http-api.md against a running
 * build/cfacsd, once with --workers 1 and once with --workers 4
 * (style.md rule 15): POST /v1/smooth (result document bit-identical to
 * the in-process run of api/, and the Selig text that api/'s reader
 * reads back), POST /v1/curvature, request ids, CORS and preflights,
 * presets, the spec, health, metrics, the route table of `cfacsd
 * --routes` against openapi.yaml in both directions, and 16 concurrent
 * identical requests. The error classes are in test_http_errors.c.
 *
 * Each scenario returns a bit-coded failure value (bit k = step k red);
 * the x-req ids of openapi.yaml that a step covers are cited in its
 * comment.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include "api/airfoil_io.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define BODY_MAX (4L << 20)   /* --body-max of the daemon */
#define JOB_QUEUE_MAX 100     /* --job-queue-max of the daemon */
#define ORIGIN_A "https://a.example"
#define ORIGIN_B "https://b.example"
#define CLEANUP "{\"preset\":\"cleanup\"}"

static struct hdaemon *D; /* the daemon of the current round */
static int W;             /* its --workers */
static char *sc_text;     /* tests/data/airfoils/sc20714.dat */
static char *sc_body;     /* /v1/smooth body: sc20714 + cleanup */
static char *sc_doc;      /* the daemon's masked answer to sc_body */
static size_t sc_nu, sc_nl; /* the file's points per surface */
static char job_id[64];   /* a finished one-variant job */
static char why[512];     /* h_problem's explanation */

/* 5 points per surface. */
static const char small_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0.001]],"
    "\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],[1,-0.001]]}";

static bool
prob(const struct hresp *r, int status, const char *slug, const char *inst)
{
    return h_problem(r, status, slug, inst, why, sizeof why);
}

static cJSON *
get_json(const char *path, long *status)
{
    return h_get_json(D, path, status);
}

/* Starts the round's daemon, runs the scenarios, stops it (exit 0, no
 * sanitizer report). */
static void
run_round(int workers, const struct h_scenario *list, size_t n)
{
    char wbuf[16], bbuf[32], qbuf[16];
    snprintf(wbuf, sizeof wbuf, "%d", workers);
    snprintf(bbuf, sizeof bbuf, "%ld", BODY_MAX);
    snprintf(qbuf, sizeof qbuf, "%d", JOB_QUEUE_MAX);
    const char *flags[] = {"--workers", wbuf, "--body-max", bbuf,
                           "--job-queue-max", qbuf, "--cors-origins",
                           ORIGIN_A "," ORIGIN_B, NULL};
    W = workers;
    D = hd_start(flags);
    CHECK(D != NULL, "workers %d: the daemon starts", workers);
    if (!D)
        return;
    CHECK(h_finished_job(D, small_af, CLEANUP, job_id) == 0,
          "workers %d: a first job succeeds", workers);
    h_run_scenarios(D, workers, list, n, workers == 1);
    struct h_round_end e = h_end_round(D);
    D = NULL;
    CHECK(e.alive, "workers %d: the daemon is still running", workers);
    CHECK(e.exit_status == 0, "workers %d: SIGTERM exit status %d", workers,
          e.exit_status);
    CHECK(e.reports == 0, "workers %d: sanitizer reports", workers);
}

/* ------------------------------------------------------------ smoothing */

/* R-SMOOTH-001, R-SMOOTH-002, R-HTTP-001, R-HTTP-002: the result document
 * of sc20714 with the cleanup preset, equal to the in-process run. */
static unsigned
scenario_smooth_json(void)
{
    unsigned f = 0;
    struct hresp r;
    hc_post(D, "/v1/smooth", sc_body, &r);
    STEP(f, 0, r.status == 200, "status %ld %.300s", r.status, r.body);
    STEP(f, 1, h_header_is(&r, "content-type", "application/json") &&
                   h_header_is(&r, "cache-control", "no-store") &&
                   h_is_hex32(hc_header(&r, "x-request-id")),
         "headers: content-type %s, x-request-id %s",
         hc_header(&r, "content-type"), hc_header(&r, "x-request-id"));
    cJSON *doc = hc_json(&r);
    STEP(f, 2, hj_len(doc, "airfoil/upper") == (int)sc_nu &&
                   hj_len(doc, "airfoil/lower") == (int)sc_nl &&
                   hj_len(doc, "airfoil/coordinates") ==
                       (int)(sc_nu + sc_nl - 1),
         "points %d/%d/%d, input %zu/%zu", hj_len(doc, "airfoil/upper"),
         hj_len(doc, "airfoil/lower"), hj_len(doc, "airfoil/coordinates"),
         sc_nu, sc_nl);
    /* the surface steps reach their epsilon; the LE step cannot move the
     * SC(2) nose at 0.001 (epsilon_too_large, as in-process: step 4) */
    const cJSON *steps = cJSON_GetObjectItemCaseSensitive(doc, "steps"), *s;
    int reached = 0, consistent = 0;
    cJSON_ArrayForEach(s, steps)
    {
        bool r_out = !strcmp(h_sv(hj_str(s, "outcome")), "reached");
        bool r_flag = cJSON_IsTrue(cJSON_GetObjectItem(s, "reached"));
        reached += r_out && strcmp(h_sv(hj_str(s, "surface")), "le") != 0;
        consistent += r_out == r_flag;
    }
    STEP(f, 3, cJSON_GetArraySize(steps) == 3 && reached == 2 &&
                   consistent == 3,
         "%d steps, %d surface steps reached, %d consistent",
         cJSON_GetArraySize(steps), reached, consistent);
    cJSON_Delete(doc);
    char err[256];
    char *ref = h_inproc_smooth(sc_body, err);
    char *mref = ref ? h_masked(ref) : NULL, *mgot = h_masked(r.body);
    STEP(f, 4, mref && !strcmp(mref, mgot),
         "daemon and in-process documents differ (%s; %zu vs %zu bytes)",
         err, mref ? strlen(mref) : 0, strlen(mgot));
    if (!sc_doc && r.status == 200)
        sc_doc = strdup(mgot);
    free(ref);
    free(mref);
    free(mgot);
    hc_clear(&r);
    /* the recipe left out is the cleanup preset (docs: Request bodies) */
    char *bare = h_body_text(sc_text, NULL);
    hc_post(D, "/v1/smooth", bare, &r);
    char *m = h_masked(r.body);
    STEP(f, 5, r.status == 200 && sc_doc && !strcmp(m, sc_doc),
         "no recipe: status %ld, same document %d", r.status,
         sc_doc && !strcmp(m, sc_doc));
    free(m);
    free(bare);
    hc_clear(&r);
    /* parameters on the media type are allowed (R-BODY-001) */
    hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = sc_body,
                            .content_type = "application/json; "
                                            "charset=utf-8"},
          &r);
    STEP(f, 6, r.status == 200, "charset parameter: status %ld", r.status);
    hc_clear(&r);
    return f;
}

/* Compares the Selig text's points with the document's surfaces. */
static bool
selig_matches(const struct airfoil_io_data *a, const cJSON *doc)
{
    const struct airfoil_io_surface *s[2] = {&a->upper, &a->lower};
    const char *name[2] = {"airfoil/upper", "airfoil/lower"};
    for (int k = 0; k < 2; k++) {
        if ((int)s[k]->n != hj_len(doc, name[k]))
            return false;
        for (size_t i = 0; i < s[k]->n; i++) {
            char px[64], py[64];
            snprintf(px, sizeof px, "%s/%zu/0", name[k], i);
            snprintf(py, sizeof py, "%s/%zu/1", name[k], i);
            if (s[k]->x[i] != hj_num(doc, px) || s[k]->y[i] != hj_num(doc, py))
                return false;
        }
    }
    return true;
}

/* R-SMOOTH-003, R-SMOOTH-004: Accept picks the Selig text; it reads back
 * with the reader of api/ with the same points as the document. */
static unsigned
scenario_smooth_text(void)
{
    unsigned f = 0;
    struct hresp r;
    hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = sc_body,
                            .headers = {"Accept: text/plain"}},
          &r);
    STEP(f, 0, r.status == 200 &&
                   h_header_is(&r, "content-type", "text/plain; charset=utf-8"),
         "status %ld, content type %s", r.status,
         hc_header(&r, "content-type"));
    struct airfoil_io_data a;
    airfoil_io_init(&a);
    struct cf_error err;
    cf_error_init(&err);
    bool parsed = airfoil_io_parse(r.body, r.len, AIRFOIL_IO_AUTO, &a,
                                   &err) == CF_OK;
    STEP(f, 1, parsed && a.upper.n == sc_nu && a.lower.n == sc_nl,
         "read back: %s, %zu/%zu points, want %zu/%zu",
         parsed ? "ok" : err.msg, a.upper.n, a.lower.n, sc_nu, sc_nl);
    STEP(f, 2, parsed && !strcmp(a.name, "NASA SC(2)-0714 AIRFOIL"),
         "title line %s", a.name ? a.name : "(none)");
    cJSON *doc = sc_doc ? cJSON_Parse(sc_doc) : NULL;
    STEP(f, 3, parsed && doc && selig_matches(&a, doc),
         "the Selig points differ from the document's");
    cJSON_Delete(doc);
    airfoil_io_clear(&a);
    hc_clear(&r);
    static const struct {
        const char *accept;
        const char *type; /* NULL: 406 */
    } cases[] = {
        {"Accept: application/json, text/plain", "application/json"},
        {"Accept: text/*", "text/plain; charset=utf-8"},
        {"Accept: */*", "application/json"},
        {"Accept: application/*", "application/json"},
        {"Accept: image/png", NULL},
        {"Accept: text/html, application/xml", NULL},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = sc_body,
                                .headers = {cases[k].accept}},
              &r);
        if (cases[k].type)
            STEP(f, 4, r.status == 200 &&
                           h_header_is(&r, "content-type", cases[k].type),
                 "%s: status %ld, %s", cases[k].accept, r.status,
                 hc_header(&r, "content-type"));
        else
            STEP(f, 5, prob(&r, 406, "not-acceptable", "/v1/smooth"),
                 "%s: %s", cases[k].accept, why);
        hc_clear(&r);
    }
    return f;
}

/* R-CURV-001, R-CURV-002: the analysis document. */
static unsigned
scenario_curvature(void)
{
    unsigned f = 0;
    char *q = h_json_string(sc_text);
    char *body = h_fmt("{\"airfoil\":{\"text\":%s}}", q);
    struct hresp r;
    hc_post(D, "/v1/curvature", body, &r);
    cJSON *doc = hc_json(&r);
    STEP(f, 0, r.status == 200 && doc, "status %ld %.200s", r.status, r.body);
    STEP(f, 1, !cJSON_HasObjectItem(doc, "steps") &&
                   cJSON_HasObjectItem(doc, "airfoil") &&
                   cJSON_HasObjectItem(doc, "curvature") &&
                   cJSON_HasObjectItem(doc, "summary") &&
                   cJSON_HasObjectItem(doc, "warnings"),
         "members of the analysis document");
    const cJSON *cu = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(doc, "curvature"), "upper");
    const cJSON *sm = cJSON_GetObjectItemCaseSensitive(doc, "summary");
    STEP(f, 2, cJSON_Compare(cJSON_GetObjectItemCaseSensitive(cu, "before"),
                             cJSON_GetObjectItemCaseSensitive(cu, "after"),
                             true) &&
                   cJSON_Compare(cJSON_GetObjectItemCaseSensitive(sm,
                                                                  "before"),
                                 cJSON_GetObjectItemCaseSensitive(sm, "after"),
                                 true) &&
                   hj_len(doc, "airfoil/upper") == (int)sc_nu,
         "after differs from before, or points lost");
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);
    body = h_fmt("{\"airfoil\":{\"text\":%s},\"recipe\":%s}", q, CLEANUP);
    hc_post(D, "/v1/curvature", body, &r);
    STEP(f, 3, prob(&r, 422, "invalid-field", "/v1/curvature") &&
                   h_has_error_pointer(&r, "/recipe"),
         "recipe on /v1/curvature: %s %.300s", why, r.body);
    hc_clear(&r);
    free(body);
    free(q);
    return f;
}

/* ------------------------------------------------------------ headers */

/* R-HTTP-001: a valid X-Request-Id is echoed, others are replaced;
 * R-ERR-002: a problem carries the path as "instance" and the same
 * request_id. */
static unsigned
scenario_request_id(void)
{
    unsigned f = 0;
    char h64[80] = "X-Request-Id: ";
    memset(h64 + 14, 'a', 64);
    h64[78] = '\0';
    char h65[81] = "X-Request-Id: ";
    memset(h65 + 14, 'b', 65);
    h65[79] = '\0';
    static const char *const paths[] = {"/livez", "/nope"};
    for (int k = 0; k < 2; k++) {
        struct hresp r;
        hc_do(D, &(struct hreq){.path = paths[k],
                                .headers = {"X-Request-Id: Ab.9_z-Q"}},
              &r);
        STEP(f, 0, h_header_is(&r, "x-request-id", "Ab.9_z-Q"),
             "%s: X-Request-Id %s", paths[k], hc_header(&r, "x-request-id"));
        if (k == 1)
            STEP(f, 1, prob(&r, 404, "not-found", "/nope"),
                 "request_id of the problem: %s", why);
        hc_clear(&r);
    }
    struct hresp r;
    hc_do(D, &(struct hreq){.path = "/livez", .headers = {h64}}, &r);
    STEP(f, 2, h_header_is(&r, "x-request-id", h64 + 14), "64 characters: %s",
         hc_header(&r, "x-request-id"));
    hc_clear(&r);
    const char *bad[] = {h65, "X-Request-Id: has space",
                         "X-Request-Id: semi;colon"};
    for (int k = 0; k < 3; k++) {
        hc_do(D, &(struct hreq){.path = "/livez", .headers = {bad[k]}}, &r);
        STEP(f, 3, h_is_hex32(hc_header(&r, "x-request-id")),
             "'%s' replaced: %s", bad[k], hc_header(&r, "x-request-id"));
        hc_clear(&r);
    }
    return f;
}

static bool
cors_set(const struct hresp *r, const char *origin)
{
    const char *vary = hc_header(r, "vary");
    return h_header_is(r, "access-control-allow-origin", origin) && vary &&
           strstr(vary, "Origin") &&
           h_same_methods(hc_header(r, "access-control-expose-headers"),
                          "Location, Retry-After, X-Request-Id, "
                          "Idempotent-Replayed");
}

/* R-CORS-001, R-CORS-002, R-HTTP-005: CORS on normal requests (with
 * Access-Control-Expose-Headers) and preflights; OPTIONS on every listed
 * path answers 204 with Allow. */
static unsigned
scenario_cors(void)
{
    unsigned f = 0;
    struct hresp r;
    const char *origins[] = {"Origin: " ORIGIN_A, "Origin: " ORIGIN_B};
    for (int k = 0; k < 2; k++) {
        hc_do(D, &(struct hreq){.path = "/livez", .headers = {origins[k]}},
              &r);
        STEP(f, 0, cors_set(&r, origins[k] + 8), "GET /livez %s: ACAO %s",
             origins[k], hc_header(&r, "access-control-allow-origin"));
        hc_clear(&r);
    }
    hc_do(D, &(struct hreq){.path = "/nope", .headers = {origins[0]}}, &r);
    STEP(f, 1, r.status == 404 && cors_set(&r, ORIGIN_A),
         "a 404 carries CORS too");
    hc_clear(&r);
    hc_do(D, &(struct hreq){.path = "/livez",
                            .headers = {"Origin: https://c.example"}},
          &r);
    STEP(f, 2, !hc_header(&r, "access-control-allow-origin"),
         "other origin: ACAO %s", hc_header(&r,
                                             "access-control-allow-origin"));
    hc_clear(&r);
    struct oa_op ops[64];
    int n = oa_read("openapi.yaml", ops, 64);
    for (int k = 0; k < n; k++) {
        if (strcmp(ops[k].method, "OPTIONS"))
            continue;
        char path[160], methods[64];
        h_concrete_path(ops[k].path, job_id, path, sizeof path);
        oa_methods(ops[k].path, methods, sizeof methods);
        hc_do(D, &(struct hreq){.method = "OPTIONS", .path = path,
                                .headers = {origins[0],
                                            "Access-Control-Request-Method:"
                                            " POST"}},
              &r);
        STEP(f, 3, r.status == 204 && r.len == 0 && cors_set(&r, ORIGIN_A) &&
                       h_header_is(&r, "access-control-max-age", "600") &&
                       h_header_is(&r, "cache-control", "no-store") &&
                       hc_header(&r, "x-request-id"),
             "preflight %s: %ld", path, r.status);
        const char *ah = hc_header(&r, "access-control-allow-headers");
        STEP(f, 4, ah && strstr(ah, "Content-Type") &&
                       strstr(ah, "Idempotency-Key") &&
                       strstr(ah, "X-Request-Id"),
             "preflight %s: Allow-Headers %s", path, ah);
        STEP(f, 5, h_same_methods(hc_header(&r, "access-control-allow-methods"),
                                methods),
             "preflight %s: Allow-Methods '%s', the path has %s", path,
             hc_header(&r, "access-control-allow-methods"), methods);
        hc_clear(&r);
        hc_do(D, &(struct hreq){.method = "OPTIONS", .path = path}, &r);
        STEP(f, 6, r.status == 204 &&
                       !hc_header(&r, "access-control-allow-origin"),
             "OPTIONS %s without Origin: %ld", path, r.status);
        STEP(f, 7, h_same_methods(hc_header(&r, "allow"), methods),
             "OPTIONS %s: Allow '%s', the path has %s", path,
             hc_header(&r, "allow"), methods);
        hc_clear(&r);
    }
    hc_do(D, &(struct hreq){.method = "OPTIONS", .path = "/nope"}, &r);
    STEP(f, 8, prob(&r, 404, "not-found", "/nope"), "OPTIONS /nope: %s", why);
    hc_clear(&r);
    return f;
}

/* "*" allows any origin (a daemon of its own). */
static unsigned
scenario_cors_any(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--cors-origins", "*", NULL};
    struct hdaemon *d = hd_start(flags);
    STEP(f, 0, d != NULL, "start with --cors-origins *");
    if (!d)
        return f;
    struct hresp r;
    hc_do(d, &(struct hreq){.path = "/readyz",
                            .headers = {"Origin: https://any.example"}},
          &r);
    STEP(f, 1, cors_set(&r, "https://any.example"), "ACAO %s",
         hc_header(&r, "access-control-allow-origin"));
    hc_clear(&r);
    STEP(f, 2, hd_stop(d, SIGTERM, 10000) == 0, "exit status");
    hd_destroy(d);
    return f;
}

/* ------------------------------------------------------------ service */

/* R-PRESET-001, R-PRESET-002: the presets; the cleanup steps written out
 * (their epsilons upper limits, issue 12) give the same document as the
 * preset's name. */
static unsigned
scenario_presets(void)
{
    unsigned f = 0;
    long st = 0;
    cJSON *p = get_json("/v1/presets", &st);
    const cJSON *it, *cleanup = NULL;
    cJSON_ArrayForEach(it, cJSON_GetObjectItemCaseSensitive(p, "presets"))
    {
        if (hj_str(it, "name") && !strcmp(hj_str(it, "name"), "cleanup"))
            cleanup = it;
    }
    STEP(f, 0, st == 200 && cleanup && hj_str(cleanup, "description"),
         "status %ld, cleanup present %d", st, cleanup != NULL);
    STEP(f, 1, hj_len(cleanup, "steps") == 3 &&
                   !strcmp(h_sv(hj_str(cleanup, "steps/0/surface")), "upper") &&
                   hj_num(cleanup, "steps/0/epsilon/max") == 0.001 &&
                   !strcmp(h_sv(hj_str(cleanup, "steps/1/surface")), "lower") &&
                   hj_num(cleanup, "steps/1/epsilon/max") == 0.01 &&
                   !strcmp(h_sv(hj_str(cleanup, "steps/2/surface")), "le") &&
                   hj_num(cleanup, "steps/2/epsilon/max") == 0.001,
         "cleanup is upper, lower and le at most 0.001, 0.01, 0.001");
    char *steps = cleanup ? cJSON_PrintUnformatted(cJSON_GetObjectItem(
                                cleanup, "steps"))
                          : NULL;
    char *recipe = h_fmt("{\"steps\":%s}", steps ? steps : "[]");
    char *body = h_body_text(sc_text, recipe);
    struct hresp r;
    hc_post(D, "/v1/smooth", body, &r);
    char *m = h_masked(r.body);
    STEP(f, 2, r.status == 200 && sc_doc && !strcmp(m, sc_doc),
         "explicit cleanup steps: status %ld, same document %d", r.status,
         sc_doc && !strcmp(m, sc_doc));
    free(m);
    hc_clear(&r);
    free(body);
    free(recipe);
    free(steps);
    cJSON_Delete(p);
    return f;
}

/* R-SPEC-001, R-HEALTH-001, R-HEALTH-002. */
static unsigned
scenario_spec_health(void)
{
    unsigned f = 0;
    size_t len = 0;
    char *spec = h_read_file("openapi.yaml", &len);
    struct hresp r;
    hc_get(D, "/openapi.yaml", &r);
    STEP(f, 0, r.status == 200 && h_header_is(&r, "content-type",
                                            "application/yaml"),
         "status %ld, content type %s", r.status,
         hc_header(&r, "content-type"));
    STEP(f, 1, spec && r.len == len && !memcmp(r.body, spec, len),
         "the served spec (%zu bytes) differs from openapi.yaml (%zu)",
         r.len, len);
    hc_clear(&r);
    free(spec);
    long st = 0;
    cJSON *j = get_json("/livez", &st);
    STEP(f, 2, st == 200 && !strcmp(h_sv(hj_str(j, "status")), "ok") &&
                   cJSON_GetArraySize(j) == 1,
         "livez %ld", st);
    cJSON_Delete(j);
    j = get_json("/readyz", &st);
    STEP(f, 3, st == 200 && !strcmp(h_sv(hj_str(j, "status")), "ready"),
         "readyz %ld %s", st, hj_str(j, "status"));
    cJSON_Delete(j);
    return f;
}

/* R-METRICS-001: every family of the contract; counters that grow. */
static unsigned
scenario_metrics(void)
{
    unsigned f = 0;
    static const char *const families[][2] = {
        {"cfacs_http_requests_total", "counter"},
        {"cfacs_http_request_duration_seconds", "histogram"},
        {"cfacs_queue_depth", "gauge"},
        {"cfacs_queue_capacity", "gauge"},
        {"cfacs_jobs", "gauge"},
        {"cfacs_variants", "gauge"},
        {"cfacs_workers", "gauge"},
        {"cfacs_workers_busy", "gauge"},
        {"cfacs_requests_running", "gauge"},
        {"cfacs_rejected_total", "counter"},
        {"cfacs_variant_attempts_total", "counter"}};
    static const char live[] = "cfacs_http_requests_total{route=\"/livez\","
                               "method=\"GET\",status=\"200\"}";
    static const char count[] = "cfacs_http_request_duration_seconds_count{"
                                "route=\"/livez\"}";
    struct hresp r;
    hc_get(D, "/metrics", &r);
    const char *ct = hc_header(&r, "content-type");
    STEP(f, 0, r.status == 200 && ct &&
                   !strncmp(ct, "text/plain; version=0.0.4", 25),
         "status %ld, content type %s", r.status, ct);
    for (size_t k = 0; k < sizeof families / sizeof families[0]; k++) {
        char t[128];
        snprintf(t, sizeof t, "# TYPE %s %s\n", families[k][0],
                 families[k][1]);
        STEP(f, 1, strstr(r.body, t) != NULL, "missing '%s'", t);
    }
    static const char *const states[] = {"queued", "running", "succeeded",
                                         "failed", "cancelled"};
    for (int k = 0; k < 5; k++) {
        char s1[64], s2[64];
        snprintf(s1, sizeof s1, "cfacs_jobs{state=\"%s\"}", states[k]);
        snprintf(s2, sizeof s2, "cfacs_variants{state=\"%s\"}", states[k]);
        STEP(f, 2, !isnan(h_metric(r.body, s1)) &&
                       !isnan(h_metric(r.body, s2)),
             "%s / %s", s1, s2);
    }
    STEP(f, 3, h_metric(r.body, "cfacs_workers") == W &&
                   h_metric(r.body, "cfacs_jobs{state=\"succeeded\"}") >= 1,
         "cfacs_workers %g (want %d)", h_metric(r.body, "cfacs_workers"), W);
    STEP(f, 4, strstr(r.body, "cfacs_http_request_duration_seconds_bucket{"
                              "route=\"/v1/smooth\",le=\"0.0005\"}") &&
                   strstr(r.body, "le=\"10\"}") &&
                   strstr(r.body, "le=\"+Inf\"}"),
         "histogram buckets 0.5 ms .. 10 s, +Inf");
    double l0 = h_metric(r.body, live), c0 = h_metric(r.body, count);
    hc_clear(&r);
    for (int k = 0; k < 3; k++) {
        hc_get(D, "/livez", &r);
        hc_clear(&r);
    }
    /* the three are recorded once each has been sent (h_metric_wait) */
    double want_l = (isnan(l0) ? 0 : l0) + 3;
    double want_c = (isnan(c0) ? 0 : c0) + 3;
    double l1 = h_metric_wait(D, live, want_l, 5000);
    double c1 = h_metric_wait(D, count, want_c, 5000);
    STEP(f, 5, l1 >= want_l && c1 >= want_c,
         "livez counter %g -> %g, histogram count %g -> %g (5 s)", l0, l1, c0,
         c1);
    return f;
}

/* ------------------------------------------------------------ routes */

/* style.md rule 15: `cfacsd --routes` lists exactly openapi.yaml's
 * operations, in both directions, and the daemon serves each. */
static unsigned
scenario_routes(void)
{
    unsigned f = 0;
    struct oa_op spec[64], got[64];
    int ns = oa_read("openapi.yaml", spec, 64), ng = 0;
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "'%s/%s/cfacsd' --routes", harness_root(),
             harness_build());
    FILE *p = popen(cmd, "r");
    char line[256];
    while (p && fgets(line, sizeof line, p) && ng < 64) {
        line[strcspn(line, "\r\n")] = '\0';
        char *sp = strchr(line, ' ');
        if (!sp)
            continue;
        *sp = '\0';
        snprintf(got[ng].method, sizeof got[ng].method, "%.7s", line);
        snprintf(got[ng].path, sizeof got[ng].path, "%.127s", sp + 1);
        ng++;
    }
    STEP(f, 0, p && pclose(p) == 0 && ns > 0 && ng > 0,
         "--routes: %d lines; openapi.yaml: %d operations", ng, ns);
    for (int k = 0; k < ns; k++) {
        bool in = false;
        for (int j = 0; j < ng; j++)
            in |= !strcmp(spec[k].path, got[j].path) &&
                  !strcmp(spec[k].method, got[j].method);
        STEP(f, 1, in, "openapi.yaml has %s %s; --routes does not",
             spec[k].method, spec[k].path);
    }
    for (int j = 0; j < ng; j++) {
        bool in = false;
        for (int k = 0; k < ns; k++)
            in |= !strcmp(spec[k].path, got[j].path) &&
                  !strcmp(spec[k].method, got[j].method);
        STEP(f, 2, in, "--routes has %s %s; openapi.yaml does not",
             got[j].method, got[j].path);
    }
    for (int k = 0; k < ns; k++) {
        char path[160];
        h_concrete_path(spec[k].path, job_id, path, sizeof path);
        struct hresp r;
        bool post = !strcmp(spec[k].method, "POST");
        hc_do(D, &(struct hreq){.method = spec[k].method, .path = path,
                                .body = post ? "{}" : NULL},
              &r);
        bool unrouted = r.status == 405 || r.status == 0 ||
                        (r.status == 404 && strstr(r.body, "no route"));
        STEP(f, 3, !unrouted, "%s %s: %ld %.120s", spec[k].method, path,
             r.status, r.body);
        hc_clear(&r);
    }
    return f;
}

/* ------------------------------------------------------------- load */

/* 16 concurrent identical /v1/smooth requests: all 200 and identical. */
static unsigned
scenario_concurrent(void)
{
    unsigned f = 0;
    enum { N = 16 };
    struct hreq rq[N];
    struct hresp rs[N];
    for (int k = 0; k < N; k++)
        rq[k] = (struct hreq){.path = "/v1/smooth", .body = sc_body};
    hc_parallel(D, rq, rs, N);
    int ok = 0, same = 0;
    for (int k = 0; k < N; k++) {
        ok += rs[k].status == 200;
        char *m = h_masked(rs[k].body);
        same += sc_doc && !strcmp(m, sc_doc);
        free(m);
        if (rs[k].status != 200)
            fprintf(stderr, "  request %d: %ld %s %.200s\n", k, rs[k].status,
                    rs[k].error, rs[k].body);
        hc_clear(&rs[k]);
    }
    STEP(f, 0, ok == N, "%d of %d answered 200", ok, N);
    STEP(f, 1, same == N, "%d of %d equal to the first document", same, N);
    return f;
}

/* ------------------------------------------------------------- driver */

static const struct h_scenario scenarios[] = {
    {"smooth_json", scenario_smooth_json, false},
    {"smooth_text", scenario_smooth_text, false},
    {"curvature", scenario_curvature, false},
    {"request_id", scenario_request_id, false},
    {"cors", scenario_cors, false},
    {"cors_any", scenario_cors_any, true},
    {"presets", scenario_presets, false},
    {"spec_health", scenario_spec_health, false},
    {"metrics", scenario_metrics, false},
    {"routes", scenario_routes, true},
    {"concurrent", scenario_concurrent, false},
};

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
        return check_summary("test_http_api");
    struct airfoil_io_data a;
    airfoil_io_init(&a);
    struct cf_error err;
    cf_error_init(&err);
    CHECK(airfoil_io_parse(sc_text, strlen(sc_text), AIRFOIL_IO_AUTO, &a,
                           &err) == CF_OK,
          "sc20714 parses: %s", err.msg);
    sc_nu = a.upper.n;
    sc_nl = a.lower.n;
    airfoil_io_clear(&a);
    sc_body = h_body_text(sc_text, CLEANUP);
    size_t n = sizeof scenarios / sizeof scenarios[0];
    run_round(1, scenarios, n);
    run_round(4, scenarios, n);
    free(sc_doc);
    free(sc_body);
    free(sc_text);
    printf("test_http_api: %.1f s\n", h_now() - t0);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0, "%d responses without X-Request-Id or "
          "Cache-Control: no-store; last: %s", missing, last);
    return check_summary("test_http_api");
}
