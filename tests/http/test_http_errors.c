/*
 * test_http_errors.c - every problem type of docs/http-api.md's Errors
 * table that a client can provoke, against a running build/cfacsd, once
 * with --workers 1 and once with --workers 4: invalid-json, too-deep,
 * unsupported-media-type, body-too-large (Content-Length and chunked),
 * invalid-field (every error with its pointer), unusable-geometry,
 * numerical-failure, limit-exceeded, not-found, method-not-allowed (with
 * Allow), invalid-parameter, conflict, idempotency-key-reuse and
 * overloaded (a full job queue). Each answer is checked as a problem
 * document (type, title, status, detail, instance, request_id equal to
 * X-Request-Id). not-acceptable is in test_http_api.c; deadline-exceeded
 * and unavailable in test_http_load.c.
 *
 * Each scenario returns a bit-coded failure value (bit k = step k red);
 * the x-req ids of openapi.yaml that a step covers are cited in its
 * comment.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define BODY_MAX (4L << 20)   /* --body-max of the daemon */
#define JOB_QUEUE_MAX 100     /* --job-queue-max of the daemon */
#define SLOW_MS 120000        /* client timeout, --deadline-ms: slow runs */
#define SLOW_MS_STR "120000"
#define ORIGIN_A "https://a.example"
#define ORIGIN_B "https://b.example"
#define CLEANUP "{\"preset\":\"cleanup\"}"

static struct hdaemon *D; /* the daemon of the current round */
static int W;             /* its --workers */
static char job_id[64];   /* a finished one-variant job */
static char why[512];     /* h_problem's explanation */

/* 5 points per surface; crossed = lower above upper. */
static const char small_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0.001]],"
    "\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],[1,-0.001]]}";
static const char small_body[] =
    "{\"airfoil\":{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],"
    "[1,0.001]],\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
    "[1,-0.001]]}}";
static const char crossed_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0]],"
    "\"lower\":[[0,0],[0.25,0.07],[0.5,0.08],[0.75,0.05],[1,0]]}";
static const char backwards_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.2,0.06],[0.75,0.04],[1,0]],"
    "\"lower\":[[0,0],[0.25,-0.07],[0.5,-0.08],[0.75,-0.05],[1,0]]}";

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
    /* --deadline-ms: scenario_numerical's request runs far longer on a
     * busy machine than the default 30 s allow */
    const char *flags[] = {"--workers", wbuf, "--body-max", bbuf,
                           "--job-queue-max", qbuf, "--cors-origins",
                           ORIGIN_A "," ORIGIN_B, "--deadline-ms",
                           SLOW_MS_STR, NULL};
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

/* R-BODY-004, R-BODY-005, R-BODY-001: bodies that are not one JSON value,
 * too deep, or not JSON at all. */
static unsigned
scenario_bad_bodies(void)
{
    unsigned f = 0;
    struct hresp r;
    static const char *const broken[] = {"{\"airfoil\":", "", "{} {}",
                                         "nul"};
    for (size_t k = 0; k < sizeof broken / sizeof broken[0]; k++) {
        hc_do(D, &(struct hreq){.method = "POST", .path = "/v1/smooth",
                                .body = broken[k], .len = strlen(broken[k]),
                                .content_type = "application/json"},
              &r);
        STEP(f, 0, prob(&r, 400, "invalid-json", "/v1/smooth"),
             "body '%s': %s", broken[k], why);
        hc_clear(&r);
    }
    char deep[2001];
    memset(deep, '[', 1000);
    memset(deep + 1000, ']', 1000);
    deep[2000] = '\0';
    static const char *const routes[] = {"/v1/smooth", "/v1/curvature",
                                         "/v1/jobs"};
    for (int k = 0; k < 3; k++) {
        hc_post(D, routes[k], deep, &r);
        STEP(f, 1, prob(&r, 400, "too-deep", routes[k]), "%s: %s", routes[k],
             why);
        hc_clear(&r);
    }
    /* 32 levels are allowed: not too-deep (the body is then wrong) */
    char ok32[80];
    memset(ok32, '[', 32);
    memset(ok32 + 32, ']', 32);
    ok32[64] = '\0';
    hc_post(D, "/v1/smooth", ok32, &r);
    STEP(f, 2, r.status == 422, "32 levels: status %ld %.200s", r.status,
         r.body);
    hc_clear(&r);
    static const char *const types[] = {"text/plain", "", "application/jsonx",
                                        "application/x-www-form-urlencoded"};
    for (int k = 0; k < 4; k++)
        for (int t = 0; t < 3; t++) {
            hc_do(D, &(struct hreq){.path = routes[t], .body = small_body,
                                    .content_type = types[k]},
                  &r);
            STEP(f, 3, prob(&r, 415, "unsupported-media-type", routes[t]),
                 "%s with '%s': %s", routes[t], types[k], why);
            hc_clear(&r);
        }
    return f;
}

static double
metric_now(const char *series)
{
    struct hresp r;
    hc_get(D, "/metrics", &r);
    double v = h_metric(r.body, series);
    hc_clear(&r);
    return isnan(v) ? 0 : v;
}

/* R-BODY-002, R-BODY-003: a Content-Length above --body-max is refused
 * before the body is read; a chunked body is cut off with 413. */
static unsigned
scenario_body_limit(void)
{
    unsigned f = 0;
    static const char rejected[] = "cfacs_rejected_total{reason=\""
                                   "body_too_large\"}";
    double before = metric_now(rejected);
    size_t n = (size_t)BODY_MAX * 6;
    char *big = malloc(n + 1);
    memset(big, ' ', n);
    big[0] = '{';
    big[n - 1] = '}';
    big[n] = '\0';
    struct hresp r;
    hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = big,
                            .len = (size_t)BODY_MAX + 1,
                            .expect_continue = true},
          &r);
    STEP(f, 0, prob(&r, 413, "body-too-large", "/v1/smooth"),
         "Content-Length limit + 1: %s", why);
    hc_clear(&r);
    hc_do(D, &(struct hreq){.path = "/v1/jobs", .body = big,
                            .len = (size_t)BODY_MAX * 3 / 2,
                            .chunked = true},
          &r);
    STEP(f, 1, prob(&r, 413, "body-too-large", "/v1/jobs"),
         "chunked 1.5 x limit: %s", why);
    hc_clear(&r);
    hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = big, .len = n,
                            .chunked = true},
          &r);
    /* past 4 x the limit the daemon stops reading: the connection closes
     * without an answer (docs/http-api.md, Body limits) */
    STEP(f, 2, r.status == 0, "chunked 6 x limit: cut off, got status %ld",
         r.status);
    hc_clear(&r);
    hc_get(D, "/livez", &r);
    STEP(f, 2, r.status == 200, "serving after the cut-off: %ld", r.status);
    hc_clear(&r);
    free(big);
    /* exactly at the limit is read (and then judged as JSON) */
    big = malloc((size_t)BODY_MAX + 1);
    memset(big, ' ', (size_t)BODY_MAX);
    big[0] = '{';
    big[BODY_MAX - 1] = '}';
    big[BODY_MAX] = '\0';
    hc_post(D, "/v1/curvature", big, &r);
    STEP(f, 3, prob(&r, 422, "invalid-field", "/v1/curvature"),
         "a body of exactly the limit: %s", why);
    hc_clear(&r);
    free(big);
    STEP(f, 4, metric_now(rejected) >= before + 2,
         "cfacs_rejected_total body_too_large %g -> %g", before,
         metric_now(rejected));
    return f;
}

/* R-BODY-003 seen from the socket: a chunked body that passed the limit
 * is read to its end and answered 413. */
static unsigned
scenario_chunked_cutoff(void)
{
    unsigned f = 0;
    int fd = raw_connect(D);
    STEP(f, 0, fd >= 0, "connect");
    if (fd < 0)
        return f;
    char head[256];
    snprintf(head, sizeof head,
             "POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\n"
             "Content-Type: application/json\r\n"
             "Transfer-Encoding: chunked\r\n\r\n");
    size_t chunk = (size_t)BODY_MAX + 65536;
    char *data = malloc(chunk + 64);
    int hl = snprintf(data, 64, "%zx\r\n", chunk);
    memset(data + hl, ' ', chunk);
    memcpy(data + hl + chunk, "\r\n", 2);
    bool sent = raw_send(fd, head, strlen(head)) == 0 &&
                raw_send(fd, data, (size_t)hl + chunk + 2) == 0 &&
                raw_send(fd, "0\r\n\r\n", 5) == 0;
    char buf[4096];
    bool closed = false;
    double secs = 0;
    raw_read(fd, buf, sizeof buf, 1000, &closed, &secs);
    STEP(f, 1, sent && !strncmp(buf, "HTTP/1.1 413", 12),
         "answer at the end of a body past the limit: '%.60s' "
         "(closed %d after %.2f s)", buf, closed, secs);
    free(data);
    close(fd);
    return f;
}

/* R-BODY-006, R-RUN-001, R-ERR-001, R-ERR-003, R-SMOOTH-005: field errors
 * (all of them, with pointers; unknown and repeated members) and
 * unusable geometry. */
static unsigned
scenario_field_errors(void)
{
    unsigned f = 0;
    struct hresp r;
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":["
                       "{\"surface\":\"upper\",\"epsilon\":-1},"
                       "{\"surface\":\"middle\",\"epsilon\":0.01}]},"
                       "\"extra\":1}", small_af);
    hc_post(D, "/v1/smooth", body, &r);
    STEP(f, 0, prob(&r, 422, "invalid-field", "/v1/smooth"), "%s", why);
    STEP(f, 1, h_has_error_pointer(&r, "/recipe/steps/0/epsilon") &&
                   h_has_error_pointer(&r, "/recipe/steps/1/surface") &&
                   h_has_error_pointer(&r, "/extra"),
         "errors[] pointers: %.400s", r.body);
    cJSON *doc = hc_json(&r);
    STEP(f, 2, hj_len(doc, "errors") == 3 && hj_int(doc, "errors_more") == 0,
         "3 errors and errors_more 0: %.300s", r.body);
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);
    body = h_fmt("{\"airfoil\":%s,\"airfoil\":%s}", small_af, small_af);
    hc_post(D, "/v1/smooth", body, &r);
    STEP(f, 3, prob(&r, 422, "invalid-field", "/v1/smooth") &&
                   h_has_error_pointer(&r, "/airfoil"),
         "repeated member: %s %.300s", why, r.body);
    hc_clear(&r);
    free(body);
    hc_post(D, "/v1/smooth", "{}", &r);
    STEP(f, 4, prob(&r, 422, "invalid-field", "/v1/smooth"),
         "no airfoil: %s", why);
    hc_clear(&r);
    const char *bad[2] = {crossed_af, backwards_af};
    for (int k = 0; k < 2; k++) {
        body = h_fmt("{\"airfoil\":%s}", bad[k]);
        hc_post(D, "/v1/smooth", body, &r);
        STEP(f, 5, prob(&r, 422, "unusable-geometry", "/v1/smooth"),
             "%s: %s", k ? "non-increasing x" : "crossed surfaces", why);
        hc_clear(&r);
        free(body);
    }
    return f;
}

/* R-JOB-002, R-JOB-003: field errors of job bodies (a name past 200
 * bytes, an empty study, a sweep pointer that names nothing). */
static unsigned
scenario_job_fields(void)
{
    unsigned f = 0;
    char name[202];
    memset(name, 'n', 201);
    name[201] = '\0';
    struct {
        char *body;
        const char *pointer;
    } cases[3] = {
        {h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"name\":\"%s\"}", small_af,
               CLEANUP, name), "/name"},
        {h_fmt("{\"airfoil\":%s,\"variants\":[]}", small_af), "/variants"},
        {h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
               "\"upper\",\"epsilon\":0.01}]},\"sweep\":{"
               "\"/steps/9/epsilon\":[0.01]}}", small_af),
         "/sweep/~1steps~19~1epsilon"},
    };
    for (int k = 0; k < 3; k++) {
        struct hresp r;
        hc_post(D, "/v1/jobs", cases[k].body, &r);
        STEP(f, (unsigned)k, prob(&r, 422, "invalid-field", "/v1/jobs") &&
                                 h_has_error_pointer(&r, cases[k].pointer),
             "want %s: %s %.300s", cases[k].pointer, why, r.body);
        hc_clear(&r);
        free(cases[k].body);
    }
    return f;
}

/* R-RUN-001: a second full-chord upper step on a 2000-point section with
 * noise at 1e-5 made the solver's last resort give up (a Newton matrix
 * not positive definite, answered 422 numerical-failure). The core now
 * finishes such QPs by its interior-point stage: the request answers 200
 * with both steps. */
static unsigned
scenario_numerical(void)
{
    unsigned f = 0;
    char *af = h_synthetic_airfoil(2000, 1e-5, 5);
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{"
                       "\"surface\":\"upper\",\"epsilon\":0.01},{\"surface\":"
                       "\"upper\",\"epsilon\":0.02}]}}", af);
    struct hresp r;
    /* a few seconds at load on two cores: waits up to SLOW_MS (the
     * daemon's deadline is as long) */
    hc_do(D, &(struct hreq){.path = "/v1/smooth", .body = body,
                            .timeout_ms = SLOW_MS},
          &r);
    cJSON *doc = r.status == 200 ? cJSON_Parse(r.body) : NULL;
    cJSON *steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
    STEP(f, 0, r.status == 200 && cJSON_GetArraySize(steps) == 2,
         "the formerly failing recipe answers 200 with 2 steps: %ld (%.2f s)",
         r.status, r.seconds);
    cJSON_Delete(doc);
    hc_clear(&r);
    free(body);
    free(af);
    return f;
}

/* A sweep of n values of /steps/0/epsilon over the small airfoil. */
static char *
sweep_body(int n)
{
    size_t cap = (size_t)n * 24 + 512;
    char *vals = malloc(cap), *p = vals;
    for (int k = 0; k < n; k++)
        p += snprintf(p, cap - (size_t)(p - vals), "%s%.4f", k ? "," : "",
                      0.001 + 0.0001 * k);
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                       "\"upper\",\"epsilon\":0.01}]},\"sweep\":{"
                       "\"/steps/0/epsilon\":[%s]}}", small_af, vals);
    free(vals);
    return body;
}

/* R-JOB-002, R-JOB-003, R-BODY-002/003: count limits are 413
 * limit-exceeded: variants, steps, points. */
static unsigned
scenario_limits(void)
{
    unsigned f = 0;
    struct hresp r;
    char *body = sweep_body(1001);
    hc_post(D, "/v1/jobs", body, &r);
    STEP(f, 0, prob(&r, 413, "limit-exceeded", "/v1/jobs"),
         "1001 variants: %s", why);
    hc_clear(&r);
    free(body);
    size_t cap = 1001 * 40 + 256;
    char *steps = malloc(cap), *p = steps;
    for (int k = 0; k < 65; k++)
        p += snprintf(p, cap - (size_t)(p - steps),
                      "%s{\"surface\":\"upper\",\"epsilon\":0.01}",
                      k ? "," : "");
    body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[%s]}}", small_af,
                 steps);
    hc_post(D, "/v1/smooth", body, &r);
    STEP(f, 1, prob(&r, 413, "limit-exceeded", "/v1/smooth"),
         "65 steps (the docs' count limit on steps): %s", why);
    hc_clear(&r);
    free(body);
    free(steps);
    int n = 100001;
    size_t pcap = (size_t)n * 24 + 64;
    char *pts = malloc(pcap);
    p = pts;
    for (int k = 0; k < n; k++)
        p += snprintf(p, pcap - (size_t)(p - pts), "%s[%.6f,0]", k ? "," : "",
                      (double)k / (n - 1));
    body = h_fmt("{\"airfoil\":{\"upper\":[%s],\"lower\":[[0,0],[0.25,-0.04],"
                 "[0.5,-0.05],[0.75,-0.03],[1,0]]}}", pts);
    hc_post(D, "/v1/curvature", body, &r);
    STEP(f, 2, prob(&r, 413, "limit-exceeded", "/v1/curvature"),
         "100001 upper points: %s", why);
    hc_clear(&r);
    free(body);
    free(pts);
    return f;
}

/* R-HTTP-003, R-HTTP-004, R-JOB-013, R-VARIANT-003: unknown paths, jobs
 * and variants; other methods with Allow. */
static unsigned
scenario_not_found(void)
{
    unsigned f = 0;
    struct hresp r;
    char p[160];
    const char *paths[] = {"/nope", "/v1", "/v1/jobs/", "/v1/smooth/x",
                           "/v1/jobs/j-0123456789abcdef0123456789abcdef",
                           "/v1/jobs/zzz/result", NULL, NULL, NULL, NULL};
    char v1[128], vx[128], vneg[128], deep[128];
    snprintf(v1, sizeof v1, "/v1/jobs/%s/variants/1", job_id);
    snprintf(vx, sizeof vx, "/v1/jobs/%s/variants/abc", job_id);
    snprintf(vneg, sizeof vneg, "/v1/jobs/%s/variants/-1", job_id);
    snprintf(deep, sizeof deep, "/v1/jobs/%s/result/x", job_id);
    paths[6] = v1;
    paths[7] = vx;
    paths[8] = vneg;
    paths[9] = deep;
    for (int k = 0; k < 10; k++) {
        hc_get(D, paths[k], &r);
        STEP(f, 0, prob(&r, 404, "not-found", paths[k]), "GET %s: %s",
             paths[k], why);
        hc_clear(&r);
    }
    hc_post(D, "/nope", "{}", &r);
    STEP(f, 1, prob(&r, 404, "not-found", "/nope"), "POST /nope: %s", why);
    hc_clear(&r);
    snprintf(p, sizeof p, "/v1/jobs/j-0123456789abcdef0123456789abcdef");
    hc_delete(D, p, &r);
    STEP(f, 2, prob(&r, 404, "not-found", p), "DELETE unknown job: %s", why);
    hc_clear(&r);
    return f;
}

/* R-HTTP-004: each listed path with a method it does not list is 405
 * with Allow naming exactly its methods. */
static unsigned
scenario_method_not_allowed(void)
{
    unsigned f = 0;
    struct oa_op ops[64];
    int n = oa_read("openapi.yaml", ops, 64);
    static const char *const tries[] = {"GET", "POST", "DELETE", "PUT",
                                        "PATCH"};
    for (int k = 0; k < n; k++) {
        if (k > 0 && !strcmp(ops[k].path, ops[k - 1].path))
            continue;
        char methods[64], path[160];
        oa_methods(ops[k].path, methods, sizeof methods);
        h_concrete_path(ops[k].path, job_id, path, sizeof path);
        for (int t = 0; t < 5; t++) {
            char m[16];
            snprintf(m, sizeof m, ",%s,", tries[t]);
            char list[80];
            snprintf(list, sizeof list, ",%s,", methods);
            if (strstr(list, m))
                continue;
            struct hresp r;
            bool post = !strcmp(tries[t], "POST");
            hc_do(D, &(struct hreq){.method = tries[t], .path = path,
                                    .body = post ? "{}" : NULL},
                  &r);
            STEP(f, 0, prob(&r, 405, "method-not-allowed", path),
                 "%s %s: %s", tries[t], path, why);
            STEP(f, 1, h_same_methods(hc_header(&r, "allow"), methods),
                 "%s %s: Allow '%s', openapi.yaml has %s", tries[t], path,
                 hc_header(&r, "allow"), methods);
            hc_clear(&r);
        }
    }
    return f;
}

/* R-LIST-003..006, R-JOB-005: bad query parameters and Idempotency-Key
 * values. */
static unsigned
scenario_bad_parameters(void)
{
    unsigned f = 0;
    static const char *const queries[] = {
        "limit=0", "limit=201", "limit=abc", "limit=5x", "limit=-1",
        "state=bogus", "state=", "cursor=bogus"};
    for (size_t k = 0; k < sizeof queries / sizeof queries[0]; k++) {
        char p[128];
        snprintf(p, sizeof p, "/v1/jobs?%s", queries[k]);
        struct hresp r;
        hc_get(D, p, &r);
        STEP(f, k < 6 ? 0 : k == 6 ? 1 : 2,
             prob(&r, 400, "invalid-parameter", "/v1/jobs"), "GET %s: %s", p,
             why);
        hc_clear(&r);
    }
    long st = 0;
    cJSON *ready = get_json("/readyz", &st);
    STEP(f, 3, st == 200, "readyz after the bad parameters: %ld %s", st,
         hj_str(ready, "status"));
    cJSON_Delete(ready);
    char long_key[200];
    memset(long_key, 'k', 129);
    long_key[129] = '\0';
    const char *keys[] = {long_key, "caf\xc3\xa9"};
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", small_af, CLEANUP);
    for (int k = 0; k < 2; k++) {
        char h[300];
        snprintf(h, sizeof h, "Idempotency-Key: %s", keys[k]);
        struct hresp r;
        hc_do(D, &(struct hreq){.path = "/v1/jobs", .body = body,
                                .headers = {h}},
              &r);
        STEP(f, 4, prob(&r, 400, "invalid-parameter", "/v1/jobs"),
             "Idempotency-Key %.20s...: %s", keys[k], why);
        hc_clear(&r);
    }
    free(body);
    return f;
}

/* R-CANCEL-002, R-JOB-004, R-JOB-006, R-HTTP-007: conflict, key reuse,
 * and a job queue that is full. */
static unsigned
scenario_job_errors(void)
{
    unsigned f = 0;
    struct hresp r;
    char p[128];
    snprintf(p, sizeof p, "/v1/jobs/%s", job_id);
    hc_delete(D, p, &r);
    STEP(f, 0, prob(&r, 409, "conflict", p), "DELETE finished job: %s", why);
    hc_clear(&r);
    long st = 0;
    cJSON *j = get_json(p, &st);
    STEP(f, 1, st == 200 && hj_str(j, "state") &&
                   !strcmp(hj_str(j, "state"), "succeeded"),
         "the job after the refused cancel: %s", hj_str(j, "state"));
    cJSON_Delete(j);
    char key[64], id[64], id2[64];
    snprintf(key, sizeof key, "reuse-%d-%d", W, (int)getpid());
    char *b1 = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", small_af, CLEANUP);
    char *b2 = h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"name\":\"other\"}",
                     small_af, CLEANUP);
    st = h_post_job(D, b1, key, id);
    STEP(f, 2, st == 202 && id[0], "first POST with the key: %ld", st);
    char h[128];
    snprintf(h, sizeof h, "Idempotency-Key: %s", key);
    hc_do(D, &(struct hreq){.path = "/v1/jobs", .body = b2, .headers = {h}},
          &r);
    STEP(f, 3, prob(&r, 422, "idempotency-key-reuse", "/v1/jobs"),
         "same key, other body: %s", why);
    hc_clear(&r);
    /* the key allows the printable ASCII space (R-JOB-004's pattern) */
    st = h_post_job(D, b1, "key with spaces", id2);
    STEP(f, 4, st == 202, "Idempotency-Key 'key with spaces': status %ld",
         st);
    free(b1);
    free(b2);
    char *big = sweep_body(JOB_QUEUE_MAX + 1);
    hc_post(D, "/v1/jobs", big, &r);
    STEP(f, 5, prob(&r, 503, "overloaded", "/v1/jobs") &&
                   hc_header(&r, "retry-after"),
         "%d variants with --job-queue-max %d: %s", JOB_QUEUE_MAX + 1,
         JOB_QUEUE_MAX, why);
    hc_clear(&r);
    free(big);
    return f;
}

/* ------------------------------------------------------------- driver */

static const struct h_scenario scenarios[] = {
    {"bad_bodies", scenario_bad_bodies, false},
    {"body_limit", scenario_body_limit, false},
    {"chunked_cutoff", scenario_chunked_cutoff, false},
    {"field_errors", scenario_field_errors, false},
    {"job_fields", scenario_job_fields, false},
    {"numerical", scenario_numerical, true},
    {"limits", scenario_limits, false},
    {"not_found", scenario_not_found, false},
    {"method_not_allowed", scenario_method_not_allowed, false},
    {"bad_parameters", scenario_bad_parameters, false},
    {"job_errors", scenario_job_errors, false},
};

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    size_t n = sizeof scenarios / sizeof scenarios[0];
    run_round(1, scenarios, n);
    run_round(4, scenarios, n);
    printf("test_http_errors: %.1f s\n", h_now() - t0);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0, "%d responses without X-Request-Id or "
          "Cache-Control: no-store; last: %s", missing, last);
    return check_summary("test_http_errors");
}
