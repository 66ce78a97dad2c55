/*
 * test_http_jobs.c - durable jobs of docs/http-api.md against a running
 * build/cfacsd: a 6-variant sweep and a "variants" study on real airfoils
 * (progress, result table in parameter order, each variant document equal
 * to what /v1/smooth answers for its recipe), variants that fail at run
 * time, Idempotency-Key under 20 concurrent POSTs, cancel, pagination and
 * the state filter (all with --workers 1 and --workers 4), then a SIGTERM
 * with jobs queued and a kill -9 in the middle of studies, each followed
 * by a restart on the same database: every accepted job completes, each
 * variant once, with the results of an undisturbed run.
 *
 * Scenarios return bit-coded failures (bit k = step k); comments cite the
 * x-req ids of openapi.yaml.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define RETENTION_MS (7LL * 86400 * 1000) /* the default --retention */

static struct hdaemon *D; /* the daemon of the current round */
static int W;             /* its --workers */
static char *sc_af;       /* {"text": sc20714.dat} */
static char *rae_af;      /* {"text": rae2822.dat} */
static char *slow_af;     /* synthetic 3000-point airfoil (~0.1 s a run) */
static char *mid_af;      /* synthetic 1500-point airfoil */

static const char small_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0.001]],"
    "\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],[1,-0.001]]}";
static const char crossed_af[] =
    "{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],[1,0]],"
    "\"lower\":[[0,0],[0.25,0.07],[0.5,0.08],[0.75,0.05],[1,0]]}";

/* v as compact JSON in a static buffer (main thread only). */
static const char *
js(const cJSON *v)
{
    static char buf[600];
    char *t = v ? cJSON_PrintUnformatted(v) : NULL;
    snprintf(buf, sizeof buf, "%s", t ? t : "(none)");
    free(t);
    return buf;
}

static bool
is(const char *a, const char *b)
{
    return a && b && !strcmp(a, b);
}

/* The answer to a POST /v1/jobs. */
struct posted {
    long status;
    char id[64];
    char location[128];
    char retry_after[16];
    bool replayed;
    cJSON *job; /* the body (owned) */
};

static void
post_job(const char *body, const char *key, struct posted *p)
{
    char kh[200];
    snprintf(kh, sizeof kh, "Idempotency-Key: %s", h_sv(key));
    struct hreq rq = {.path = "/v1/jobs", .body = body};
    if (key)
        rq.headers[0] = kh;
    struct hresp r;
    hc_do(D, &rq, &r);
    memset(p, 0, sizeof *p);
    p->status = r.status;
    p->job = r.status == 202 ? hc_json(&r) : NULL;
    snprintf(p->id, sizeof p->id, "%s", h_sv(hj_str(p->job, "id")));
    snprintf(p->location, sizeof p->location, "%s",
             h_sv(hc_header(&r, "location")));
    snprintf(p->retry_after, sizeof p->retry_after, "%s",
             h_sv(hc_header(&r, "retry-after")));
    p->replayed = is(hc_header(&r, "idempotent-replayed"), "true");
    if (r.status != 202)
        fprintf(stderr, "  POST /v1/jobs: %ld %s %.300s\n", r.status,
                r.error, r.body);
    hc_clear(&r);
}

/* GET /v1/jobs/<id><tail> as JSON (R-JOB-010 with no tail: every answer
 * is validated against the spec by tests/openapi). */
static cJSON *
get_json(const char *id, const char *tail, long *status)
{
    char path[256];
    snprintf(path, sizeof path, "/v1/jobs/%s%s", id, tail);
    return h_get_json(D, path, status);
}

/* The masked /v1/smooth document for airfoil + recipe (NULL on error). */
static char *
smooth_doc(const char *airfoil, const char *recipe)
{
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", airfoil, recipe);
    struct hresp r;
    hc_post(D, "/v1/smooth", body, &r);
    char *m = r.status == 200 ? h_masked(r.body) : NULL;
    if (r.status != 200)
        fprintf(stderr, "  /v1/smooth: %ld %.200s\n", r.status, r.body);
    hc_clear(&r);
    free(body);
    return m;
}

/* The masked document of variant k (NULL unless 200). */
static char *
variant_doc(const char *id, int k)
{
    char path[160];
    snprintf(path, sizeof path, "/v1/jobs/%s/variants/%d", id, k);
    struct hresp r;
    hc_get(D, path, &r);
    char *m = r.status == 200 ? h_masked(r.body) : NULL;
    hc_clear(&r);
    return m;
}

/* Counts of the progress object, checked for consistency. */
static bool
progress_is(const cJSON *job, int total, int done, int ok, int failed)
{
    return hj_int(job, "progress/total") == total &&
           hj_int(job, "progress/done") == done &&
           hj_int(job, "progress/succeeded") == ok &&
           hj_int(job, "progress/failed") == failed;
}

/* Waits until no worker is busy (metrics), up to timeout_ms. */
static bool
workers_idle(int timeout_ms)
{
    double end = h_now() + timeout_ms / 1000.0;
    while (h_now() < end) {
        if (h_metric_now(D, "cfacs_workers_busy") == 0)
            return true;
        h_sleep_ms(30);
    }
    return false;
}

/* ------------------------------------------------------------- sweep */

static const double sweep0[3] = {0.001, 0.002, 0.004};
static const double sweep1[2] = {0.005, 0.01};

static char *
sweep_recipe(int k)
{
    return h_fmt("{\"steps\":[{\"surface\":\"upper\",\"epsilon\":%g},"
                 "{\"surface\":\"lower\",\"epsilon\":%g},"
                 "{\"surface\":\"le\",\"epsilon\":0.001}]}",
                 sweep0[k / 2], sweep1[k % 2]);
}

/* Row k of a sweep table: parameters in key order, numbers present. */
static bool
sweep_row_ok(const cJSON *row, int k, const char *id)
{
    char link[128];
    snprintf(link, sizeof link, "/v1/jobs/%s/variants/%d", id, k);
    const cJSON *p = cJSON_GetObjectItemCaseSensitive(row, "parameters");
    const cJSON *first = p ? p->child : NULL;
    return hj_int(row, "variant") == k && is(hj_str(row, "state"), "succeeded")
           && cJSON_GetArraySize(p) == 2 && first &&
           is(first->string, "/steps/0/epsilon") &&
           first->valuedouble == sweep0[k / 2] && first->next &&
           is(first->next->string, "/steps/1/epsilon") &&
           first->next->valuedouble == sweep1[k % 2] &&
           cJSON_IsBool(cJSON_GetObjectItem(row, "all_reached")) &&
           !isnan(hj_num(row, "max_change")) && hj_len(row, "steps") == 3 &&
           is(hj_str(row, "document"), link) &&
           cJSON_IsNull(cJSON_GetObjectItem(row, "error"));
}

/* The row's numbers are those of the document. */
static bool
row_matches_doc(const cJSON *row, const char *masked)
{
    cJSON *doc = masked ? cJSON_Parse(masked) : NULL;
    bool ok = doc && hj_num(row, "max_change") ==
                         hj_num(doc, "summary/max_abs_change");
    for (int s = 0; ok && s < hj_len(row, "steps"); s++) {
        char a[64], b[64];
        snprintf(a, sizeof a, "steps/%d/epsilon_achieved", s);
        snprintf(b, sizeof b, "steps/%d/outcome", s);
        ok = hj_num(row, a) == hj_num(doc, a) &&
             is(hj_str(row, b), hj_str(doc, b));
    }
    cJSON_Delete(doc);
    return ok;
}

/* R-JOB-001, R-JOB-003, R-JOB-012, R-RESULT-001..003, R-VARIANT-001: the
 * 6-variant sweep over two epsilons on sc20714. */
static unsigned
scenario_sweep(void)
{
    unsigned f = 0;
    char *base = sweep_recipe(0);
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"name\":\"sweep-6\","
                       "\"sweep\":{\"/steps/0/epsilon\":[0.001,0.002,0.004],"
                       "\"/steps/1/epsilon\":[0.005,0.01]}}", sc_af, base);
    struct posted p;
    post_job(body, NULL, &p);
    char loc[128];
    snprintf(loc, sizeof loc, "/v1/jobs/%s", p.id);
    STEP(f, 0, p.status == 202 && is(p.location, loc) &&
                   is(p.retry_after, "1") &&
                   is(hj_str(p.job, "links/self"), loc) &&
                   hj_int(p.job, "progress/total") == 6 &&
                   is(hj_str(p.job, "name"), "sweep-6") &&
                   (is(hj_str(p.job, "state"), "queued") ||
                    is(hj_str(p.job, "state"), "running")),
         "202 %ld, Location %s, Retry-After %s, state %s", p.status,
         p.location, p.retry_after, h_sv(hj_str(p.job, "state")));
    cJSON *job = h_wait_job(D, p.id, 30000);
    STEP(f, 1, is(hj_str(job, "state"), "succeeded"), "state %s",
         h_sv(hj_str(job, "state")));
    long long c = h_time_ms(hj_str(job, "created_at")),
              s = h_time_ms(hj_str(job, "started_at")),
              e = h_time_ms(hj_str(job, "finished_at")),
              x = h_time_ms(hj_str(job, "expires_at"));
    STEP(f, 2, progress_is(job, 6, 6, 6, 0) && c > 0 && c <= s && s <= e &&
                   x == e + RETENTION_MS,
         "progress %d/%d, times %lld %lld %lld %lld",
         hj_int(job, "progress/done"), hj_int(job, "progress/total"), c, s, e,
         x);
    long st = 0;
    cJSON *t = get_json(p.id, "/result", &st);
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(t, "rows");
    STEP(f, 3, st == 200 && cJSON_GetArraySize(rows) == 6 &&
                   is(hj_str(t, "job/id"), p.id) &&
                   is(hj_str(t, "job/state"), "succeeded"),
         "result table %ld with %d rows", st, cJSON_GetArraySize(rows));
    for (int k = 0; k < 6 && cJSON_GetArraySize(rows) == 6; k++) {
        const cJSON *row = cJSON_GetArrayItem(rows, k);
        STEP(f, 4, sweep_row_ok(row, k, p.id), "row %d: %.300s", k,
             js(row));
        char *recipe = sweep_recipe(k);
        char *want = smooth_doc(sc_af, recipe), *got = variant_doc(p.id, k);
        STEP(f, 5, want && got && !strcmp(want, got),
             "variant %d document differs from /v1/smooth (%zu vs %zu)", k,
             got ? strlen(got) : 0, want ? strlen(want) : 0);
        STEP(f, 6, row_matches_doc(row, got), "row %d numbers vs document",
             k);
        free(recipe);
        free(want);
        free(got);
    }
    char path[160];
    snprintf(path, sizeof path, "/v1/jobs/%s/variants/6", p.id);
    struct hresp r;
    hc_get(D, path, &r);
    char why[300];
    STEP(f, 7, h_problem(&r, 404, "not-found", path, why, sizeof why),
         "variant 6 of 6: %s", why);
    hc_clear(&r);
    cJSON_Delete(t);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    free(body);
    free(base);
    return f;
}

/* ------------------------------------------------------ target sweep */

static const int target_counts[3] = {4, 6, 10};

static char *
target_recipe(int k)
{
    return h_fmt("{\"steps\":[{\"surface\":\"upper\",\"target\":"
                 "{\"max_extrema\":%d},\"epsilon\":{\"min\":0.001,"
                 "\"max\":0.25}},{\"surface\":\"le\",\"epsilon\":"
                 "{\"max\":0.001}}]}",
                 target_counts[k]);
}

/* R-RECIPE-011: a sweep over a target's count on sc20714. Each variant's
 * document is the /v1/smooth one and the in-process one (so the same
 * answer as the CLI, which runs the same api/), its row names the
 * target's outcome and the epsilon the search chose, and a smaller
 * count never chooses a smaller epsilon here. */
static unsigned
scenario_target_sweep(void)
{
    unsigned f = 0;
    char *base = target_recipe(0);
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"sweep\":"
                       "{\"/steps/0/target/max_extrema\":[4,6,10]}}",
                       sc_af, base);
    struct posted p;
    post_job(body, NULL, &p);
    STEP(f, 0, p.status == 202 && hj_int(p.job, "progress/total") == 3,
         "POST %ld", p.status);
    cJSON *job = h_wait_job(D, p.id, 60000);
    STEP(f, 1, is(hj_str(job, "state"), "succeeded"), "state %s",
         h_sv(hj_str(job, "state")));
    long st = 0;
    cJSON *t = get_json(p.id, "/result", &st);
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(t, "rows");
    double last_eps = HUGE_VAL;
    for (int k = 0; k < 3 && cJSON_GetArraySize(rows) == 3; k++) {
        const cJSON *row = cJSON_GetArrayItem(rows, k);
        char *recipe = target_recipe(k);
        char *want = smooth_doc(sc_af, recipe), *got = variant_doc(p.id, k);
        char *sbody = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", sc_af, recipe);
        char err[256] = "";
        char *in = h_inproc_smooth(sbody, err);
        char *min = in ? h_masked(in) : NULL;
        STEP(f, 2, want && got && min && !strcmp(want, got) &&
                       !strcmp(want, min),
             "variant %d: job, /v1/smooth and in-process documents differ "
             "(%s)", k, err);
        cJSON *doc = got ? cJSON_Parse(got) : NULL;
        double eps = hj_num(doc, "steps/0/target/epsilon");
        STEP(f, 3, is(hj_str(row, "steps/0/target_outcome"), "target_met") &&
                       is(hj_str(doc, "steps/0/target/outcome"),
                          "target_met") &&
                       hj_num(row, "steps/0/epsilon_target") == eps &&
                       cJSON_IsTrue(cJSON_GetObjectItem(row, "all_met")) &&
                       hj_int(doc, "steps/0/curvature_extrema_after") <=
                           target_counts[k],
             "variant %d row %.300s", k, js(row));
        STEP(f, 4, eps <= last_eps, "variant %d: epsilon %g after %g", k, eps,
             last_eps);
        last_eps = eps;
        cJSON_Delete(doc);
        free(recipe);
        free(want);
        free(got);
        free(sbody);
        free(in);
        free(min);
    }
    STEP(f, 5, st == 200 && cJSON_GetArraySize(rows) == 3, "result %ld, %d rows",
         st, cJSON_GetArraySize(rows));
    cJSON_Delete(t);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    free(body);
    free(base);
    return f;
}

/* R-JOB-002, R-RESULT-003: a "variants" study on rae2822 with a name. */
static unsigned
scenario_variants(void)
{
    unsigned f = 0;
    static const char *const recipes[3] = {
        "{\"preset\":\"cleanup\"}",
        "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.002,"
        "\"segment\":[0.1,0.9]}]}",
        "{\"steps\":[{\"surface\":\"lower\",\"epsilon\":0.005,"
        "\"tau\":\"uniform\"}]}"};
    char *body = h_fmt("{\"name\":\"trade study\",\"airfoil\":%s,"
                       "\"variants\":[%s,%s,%s]}", rae_af, recipes[0],
                       recipes[1], recipes[2]);
    struct posted p;
    post_job(body, NULL, &p);
    STEP(f, 0, p.status == 202 && is(hj_str(p.job, "name"), "trade study") &&
                   hj_int(p.job, "progress/total") == 3,
         "POST %ld", p.status);
    cJSON *job = h_wait_job(D, p.id, 30000);
    STEP(f, 1, is(hj_str(job, "state"), "succeeded") &&
                   progress_is(job, 3, 3, 3, 0),
         "state %s", h_sv(hj_str(job, "state")));
    long st = 0;
    cJSON *t = get_json(p.id, "/result", &st);
    for (int k = 0; k < 3; k++) {
        char rp[64];
        snprintf(rp, sizeof rp, "rows/%d/parameters", k);
        const cJSON *row = cJSON_GetArrayItem(cJSON_GetObjectItem(t, "rows"),
                                              k);
        STEP(f, 2, hj_int(row, "variant") == k &&
                       is(hj_str(row, "state"), "succeeded") &&
                       cJSON_IsObject(cJSON_GetObjectItem(row, "parameters"))
                       && cJSON_GetArraySize(cJSON_GetObjectItem(
                              row, "parameters")) == 0,
             "row %d", k);
        char *want = smooth_doc(rae_af, recipes[k]),
             *got = variant_doc(p.id, k);
        STEP(f, 3, want && got && !strcmp(want, got),
             "variant %d differs from /v1/smooth", k);
        STEP(f, 4, row_matches_doc(row, got), "row %d numbers", k);
        free(want);
        free(got);
    }
    cJSON_Delete(t);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    free(body);
    return f;
}

/* R-RESULT-003, R-VARIANT-002, R-JOB-011: a variant that fails at run
 * time (n0 past the data) among good ones; a job whose every variant
 * fails (crossed surfaces are only seen when the variants run). */
static unsigned
scenario_failed_variants(void)
{
    unsigned f = 0;
    char *body = h_fmt(
        "{\"airfoil\":%s,\"variants\":[{\"preset\":\"cleanup\"},"
        "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":0.01,"
        "\"knot_reduction\":99000}]},{\"steps\":[{\"surface\":\"lower\","
        "\"epsilon\":0.01}]}]}", sc_af);
    struct posted p;
    post_job(body, NULL, &p);
    cJSON *job = h_wait_job(D, p.id, 30000);
    STEP(f, 0, p.status == 202 && is(hj_str(job, "state"), "succeeded") &&
                   progress_is(job, 3, 3, 2, 1),
         "state %s", h_sv(hj_str(job, "state")));
    long st = 0;
    cJSON *t = get_json(p.id, "/result", &st);
    const cJSON *row = cJSON_GetArrayItem(cJSON_GetObjectItem(t, "rows"), 1);
    char inst[128];
    snprintf(inst, sizeof inst, "/v1/jobs/%s/variants/1", p.id);
    STEP(f, 1, is(hj_str(row, "state"), "failed") &&
                   is(hj_str(row, "error/type"),
                      "urn:cfacs:problem:unusable-geometry") &&
                   hj_int(row, "error/status") == 422 &&
                   hj_str(row, "error/title") &&
                   is(hj_str(row, "error/instance"), inst),
         "failed row: %.300s", js(row));
    STEP(f, 2, row && !cJSON_HasObjectItem(row, "all_reached") &&
                   !cJSON_HasObjectItem(row, "max_change") &&
                   !cJSON_HasObjectItem(row, "steps"),
         "a failed row has no numbers");
    STEP(f, 3, is(hj_str(t, "rows/0/state"), "succeeded") &&
                   is(hj_str(t, "rows/2/state"), "succeeded"),
         "rows 0 and 2 succeeded");
    struct hresp r;
    hc_get(D, inst, &r);
    char why[300];
    STEP(f, 4, h_problem(&r, 409, "conflict", inst, why, sizeof why),
         "document of the failed variant: %s", why);
    hc_clear(&r);
    cJSON_Delete(t);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    free(body);
    body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                 "\"upper\",\"epsilon\":0.01}]},\"sweep\":{"
                 "\"/steps/0/epsilon\":[0.001,0.002]}}", crossed_af);
    post_job(body, NULL, &p);
    job = h_wait_job(D, p.id, 30000);
    STEP(f, 5, p.status == 202 && is(hj_str(job, "state"), "failed") &&
                   progress_is(job, 2, 2, 0, 2),
         "all variants fail: %ld, state %s", p.status,
         h_sv(hj_str(job, "state")));
    snprintf(inst, sizeof inst, "/v1/jobs/%s/variants/0", p.id);
    hc_get(D, inst, &r);
    STEP(f, 6, h_problem(&r, 409, "conflict", inst, why, sizeof why), "%s",
         why);
    hc_clear(&r);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    free(body);
    return f;
}

/* ------------------------------------------------------- idempotency */

/* Whether GET /v1/jobs lists id exactly once (all pages). */
static int
times_listed(const char *id, int *total)
{
    char cursor[128] = "";
    int seen = 0, n = 0;
    for (int page = 0; page < 100; page++) {
        char path[256];
        snprintf(path, sizeof path, "/v1/jobs?limit=200%s%s",
                 cursor[0] ? "&cursor=" : "", cursor);
        long st = 0;
        cJSON *l = h_get_json(D, path, &st);
        const cJSON *it;
        cJSON_ArrayForEach(it, cJSON_GetObjectItem(l, "jobs"))
        {
            n++;
            seen += is(hj_str(it, "id"), id);
        }
        const char *next = hj_str(l, "next_cursor");
        snprintf(cursor, sizeof cursor, "%s", h_sv(next));
        cJSON_Delete(l);
        if (!next || st != 200)
            break;
    }
    if (total)
        *total = n;
    return seen;
}

/* R-JOB-004: 20 concurrent identical POSTs with one key make one job. */
static unsigned
scenario_idempotency(void)
{
    unsigned f = 0;
    enum { N = 20 };
    char key[80], kh[120];
    snprintf(key, sizeof key, "idem-%d-%d-%.0f", W, (int)getpid(),
             h_now() * 1000);
    snprintf(kh, sizeof kh, "Idempotency-Key: %s", key);
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"preset\":\"cleanup\"},"
                       "\"name\":\"idem\"}", small_af);
    struct hreq rq[N];
    struct hresp rs[N];
    for (int k = 0; k < N; k++)
        rq[k] = (struct hreq){.path = "/v1/jobs", .body = body,
                              .headers = {kh}};
    hc_parallel(D, rq, rs, N);
    char id[64] = "";
    int ok = 0, same = 0, replayed = 0, loc = 0;
    for (int k = 0; k < N; k++) {
        cJSON *j = hc_json(&rs[k]);
        ok += rs[k].status == 202;
        if (!id[0] && hj_str(j, "id"))
            snprintf(id, sizeof id, "%s", hj_str(j, "id"));
        same += is(hj_str(j, "id"), id);
        replayed += is(hc_header(&rs[k], "idempotent-replayed"), "true");
        char want[100];
        snprintf(want, sizeof want, "/v1/jobs/%s", id);
        loc += is(hc_header(&rs[k], "location"), want);
        cJSON_Delete(j);
        hc_clear(&rs[k]);
    }
    STEP(f, 0, ok == N && same == N && loc == N,
         "%d of %d 202, %d with one id, %d with its Location", ok, N, same,
         loc);
    STEP(f, 1, replayed == N - 1, "%d answers replayed (want %d)", replayed,
         N - 1);
    STEP(f, 2, times_listed(id, NULL) == 1, "GET /v1/jobs lists %s %d times",
         id, times_listed(id, NULL));
    /* whitespace does not matter: bodies are compared after parsing */
    char *spaced = h_fmt("{ \"airfoil\" : %s ,\n \"recipe\": {\"preset\": "
                         "\"cleanup\"}, \"name\" :\"idem\" }", small_af);
    struct posted p;
    post_job(spaced, key, &p);
    STEP(f, 3, p.status == 202 && p.replayed && is(p.id, id),
         "the same body with other whitespace: %ld, replayed %d, id %s",
         p.status, p.replayed, p.id);
    cJSON_Delete(p.job);
    cJSON *job = h_wait_job(D, id, 20000);
    STEP(f, 4, is(hj_str(job, "state"), "succeeded") &&
                   progress_is(job, 1, 1, 1, 0),
         "the one job %s", h_sv(hj_str(job, "state")));
    cJSON_Delete(job);
    free(spaced);
    free(body);
    return f;
}

/* ------------------------------------------------------------- cancel */

/* States of the rows, one letter each (q r s f c), into out. */
static void
row_states(const char *id, char *out, size_t size)
{
    long st = 0;
    cJSON *t = get_json(id, "/result", &st);
    size_t n = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, cJSON_GetObjectItem(t, "rows"))
    {
        const char *s = h_sv(hj_str(it, "state"));
        if (n + 1 < size)
            out[n++] = is(s, "cancelled") ? 'c' : s[0] ? s[0] : '?';
    }
    out[n] = '\0';
    cJSON_Delete(t);
}

static char *
slow_study(int n, double first_eps)
{
    size_t cap = (size_t)n * 16 + 64;
    char *vals = malloc(cap), *q = vals;
    for (int k = 0; k < n; k++)
        q += snprintf(q, cap - (size_t)(q - vals), "%s%g", k ? "," : "",
                      first_eps + 0.001 * k);
    /* knot reduction off: ~0.1 s a variant (with it, this noise-free
     * data's jump bounds at rounding level take the interior-point stage
     * and about 1.5 s) */
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                       "\"upper\",\"epsilon\":0.01,\"knot_reduction\":"
                       "\"off\"}]},\"sweep\":{\"/steps/0/epsilon\":[%s]}}",
                       slow_af, vals);
    free(vals);
    return body;
}

/* R-CANCEL-001, R-CANCEL-002, R-JOB-011: cancel a running and a queued
 * job; a second cancel is 409; cancelled variants are never run. */
static unsigned
scenario_cancel(void)
{
    unsigned f = 0;
    char *a_body = slow_study(3 * W + 6, 0.01);
    char *b_body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{"
                         "\"surface\":\"upper\",\"epsilon\":0.01}]},"
                         "\"sweep\":{\"/steps/0/epsilon\":"
                         "[0.001,0.002,0.003]}}", small_af);
    struct posted a, b;
    post_job(a_body, NULL, &a);
    double end = h_now() + 10;
    cJSON *j = NULL;
    do {
        cJSON_Delete(j);
        long st = 0;
        j = get_json(a.id, "", &st);
        if (is(hj_str(j, "state"), "running"))
            break;
        h_sleep_ms(20);
    } while (h_now() < end);
    STEP(f, 0, is(hj_str(j, "state"), "running"), "job A %s",
         h_sv(hj_str(j, "state")));
    cJSON_Delete(j);
    post_job(b_body, NULL, &b);
    char pa[96], pb[96];
    snprintf(pa, sizeof pa, "/v1/jobs/%s", a.id);
    snprintf(pb, sizeof pb, "/v1/jobs/%s", b.id);
    struct hresp r;
    hc_delete(D, pb, &r);
    cJSON *jb = hc_json(&r);
    STEP(f, 1, r.status == 200 && is(hj_str(jb, "state"), "cancelled") &&
                   cJSON_IsNull(cJSON_GetObjectItem(jb, "started_at")) &&
                   hj_str(jb, "finished_at") && hj_str(jb, "expires_at"),
         "cancel queued job B: %ld %.300s", r.status, r.body);
    STEP(f, 2, progress_is(jb, 3, 3, 0, 0),
         "B's progress.done counts its cancelled variants: %.200s",
         r.body);
    cJSON_Delete(jb);
    hc_clear(&r);
    hc_delete(D, pa, &r);
    cJSON *ja = hc_json(&r);
    int total = 3 * W + 6;
    STEP(f, 3, r.status == 200 && is(hj_str(ja, "state"), "cancelled") &&
                   hj_str(ja, "finished_at"),
         "cancel running job A: %ld %.200s", r.status, r.body);
    STEP(f, 4, hj_int(ja, "progress/done") == total,
         "A's progress.done %d after the cancel, total %d",
         hj_int(ja, "progress/done"), total);
    cJSON_Delete(ja);
    hc_clear(&r);
    char at_cancel[1100], later[1100], bstates[16];
    row_states(a.id, at_cancel, sizeof at_cancel);
    hc_delete(D, pa, &r);
    char why[300];
    STEP(f, 5, h_problem(&r, 409, "conflict", pa, why, sizeof why),
         "second DELETE: %s", why);
    hc_clear(&r);
    STEP(f, 6, workers_idle(15000), "the workers finish what ran");
    h_sleep_ms(100);
    row_states(a.id, later, sizeof later);
    row_states(b.id, bstates, sizeof bstates);
    int cancelled = 0, moved = 0, open = 0;
    for (size_t k = 0; at_cancel[k]; k++) {
        cancelled += at_cancel[k] == 'c';
        moved += at_cancel[k] == 'c' && later[k] != 'c';
        open += later[k] == 'q' || later[k] == 'r';
    }
    STEP(f, 7, strlen(later) == (size_t)total && cancelled > 0 &&
                   moved == 0 && open == 0 && !strcmp(bstates, "ccc"),
         "rows at the cancel %s, later %s, B %s", at_cancel, later, bstates);
    long st = 0;
    cJSON *jl = get_json(a.id, "", &st);
    int succ = 0;
    for (size_t k = 0; later[k]; k++)
        succ += later[k] == 's';
    STEP(f, 8, is(hj_str(jl, "state"), "cancelled") &&
                   hj_int(jl, "progress/succeeded") == succ,
         "A stays cancelled, succeeded %d = rows %d",
         hj_int(jl, "progress/succeeded"), succ);
    cJSON_Delete(jl);
    int k = (int)(strchr(later, 'c') ? strchr(later, 'c') - later : 0);
    char vp[160];
    snprintf(vp, sizeof vp, "/v1/jobs/%s/variants/%d", a.id, k);
    hc_get(D, vp, &r);
    STEP(f, 9, h_problem(&r, 409, "conflict", vp, why, sizeof why),
         "document of a cancelled variant: %s", why);
    hc_clear(&r);
    cJSON_Delete(a.job);
    cJSON_Delete(b.job);
    free(a_body);
    free(b_body);
    return f;
}

/* --------------------------------------------------------- pagination */

/* Walks GET /v1/jobs with limit (and state) over every page. Returns the
 * number of jobs; ids into ids (cap), checks into *bad (bits: 1 page too
 * big, 2 order, 4 duplicate, 8 wrong state, 16 bad status). */
static int
walk_jobs(int limit, const char *state, char (*ids)[40], int cap, int *bad)
{
    char cursor[128] = "";
    int n = 0;
    long long prev = -1;
    *bad = 0;
    for (int page = 0; page < 500; page++) {
        char path[256];
        snprintf(path, sizeof path, "/v1/jobs?limit=%d%s%s%s%s", limit,
                 state ? "&state=" : "", h_sv(state),
                 cursor[0] ? "&cursor=" : "", cursor);
        long st = 0;
        cJSON *l = h_get_json(D, path, &st);
        const cJSON *jobs = cJSON_GetObjectItem(l, "jobs"), *it;
        if (st != 200 || cJSON_GetArraySize(jobs) > limit)
            *bad |= st != 200 ? 16 : 1;
        cJSON_ArrayForEach(it, jobs)
        {
            long long t = h_time_ms(hj_str(it, "created_at"));
            if (prev >= 0 && t > prev)
                *bad |= 2;
            prev = t;
            if (state && !is(hj_str(it, "state"), state))
                *bad |= 8;
            for (int k = 0; k < n && k < cap; k++)
                if (is(ids[k], hj_str(it, "id")))
                    *bad |= 4;
            if (n < cap)
                snprintf(ids[n], 40, "%s", h_sv(hj_str(it, "id")));
            n++;
        }
        const char *next = hj_str(l, "next_cursor");
        if (next && cJSON_GetArraySize(jobs) == 0)
            *bad |= 1;
        snprintf(cursor, sizeof cursor, "%s", h_sv(next));
        cJSON_Delete(l);
        if (!next || st != 200)
            break;
    }
    return n;
}

static bool
listed(char (*ids)[40], int n, const char *id)
{
    for (int k = 0; k < n; k++)
        if (!strcmp(ids[k], id))
            return true;
    return false;
}

/* R-LIST-001, R-LIST-002, R-LIST-005: more jobs than the limit, pages
 * joined by next_cursor, newest first; the state filter. */
static unsigned
scenario_pagination(void)
{
    unsigned f = 0;
    enum { NEW = 23, CAP = 400 };
    char made[NEW][64];
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                       "\"upper\",\"epsilon\":0.01}]}}", small_af);
    int accepted = 0;
    for (int k = 0; k < NEW; k++) {
        struct posted p;
        post_job(body, NULL, &p);
        accepted += p.status == 202;
        snprintf(made[k], sizeof made[k], "%s", p.id);
        cJSON_Delete(p.job);
    }
    free(body);
    STEP(f, 0, accepted == NEW, "%d of %d accepted", accepted, NEW);
    for (int k = 0; k < NEW; k++)
        cJSON_Delete(h_wait_job(D, made[k], 20000));
    static char ids[CAP][40], all[CAP][40];
    int bad = 0;
    int n_all = walk_jobs(200, NULL, all, CAP, &bad);
    STEP(f, 1, bad == 0 && n_all >= NEW, "limit 200: %d jobs, bad 0x%x",
         n_all, bad);
    int n = walk_jobs(7, NULL, ids, CAP, &bad);
    int found = 0;
    for (int k = 0; k < NEW; k++)
        found += listed(ids, n, made[k]);
    STEP(f, 2, bad == 0 && n == n_all && found == NEW,
         "limit 7: %d jobs (of %d), %d of ours, bad 0x%x", n, n_all, found,
         bad);
    STEP(f, 3, n > 0 && !strcmp(ids[0], made[NEW - 1]),
         "the newest first: %s, want %s", ids[0], made[NEW - 1]);
    double jobs_metric = 0;
    static const char *const states[] = {"queued", "running", "succeeded",
                                         "failed", "cancelled"};
    int by_state = 0;
    for (int s = 0; s < 5; s++) {
        char series[64];
        snprintf(series, sizeof series, "cfacs_jobs{state=\"%s\"}",
                 states[s]);
        jobs_metric += h_metric_now(D, series);
        int m = walk_jobs(s == 2 ? 4 : 50, states[s], ids, CAP, &bad);
        STEP(f, 4, bad == 0, "state=%s: bad 0x%x", states[s], bad);
        by_state += m;
        if (s == 2) {
            found = 0;
            for (int k = 0; k < NEW; k++)
                found += listed(ids, m, made[k]);
            STEP(f, 5, found == NEW, "state=succeeded lists %d of ours",
                 found);
        }
    }
    STEP(f, 6, by_state == n_all && jobs_metric == n_all,
         "per-state lists add to %d, cfacs_jobs to %g, all %d", by_state,
         jobs_metric, n_all);
    return f;
}

/* -------------------------------------------------- restart and crash */

/* Every job of ids finished as succeeded with each variant once, and the
 * documents of variants equal want[k % n_want] (masked; NULL skips). */
static unsigned
check_completed(char (*ids)[64], int n, int total, char **want, int n_want,
                unsigned f, int bit)
{
    for (int j = 0; j < n; j++) {
        cJSON *job = h_wait_job(D, ids[j], 40000);
        STEP(f, bit, is(hj_str(job, "state"), "succeeded") &&
                         progress_is(job, total, total, total, 0),
             "job %d: state %s, progress %d/%d/%d/%d", j,
             h_sv(hj_str(job, "state")), hj_int(job, "progress/total"),
             hj_int(job, "progress/done"), hj_int(job, "progress/succeeded"),
             hj_int(job, "progress/failed"));
        cJSON_Delete(job);
        char states[1100];
        row_states(ids[j], states, sizeof states);
        int s = 0;
        for (int k = 0; states[k]; k++)
            s += states[k] == 's';
        STEP(f, bit + 1, (int)strlen(states) == total && s == total,
             "job %d rows %s", j, states);
        for (int k = 0; k < total && want; k++) {
            char *got = variant_doc(ids[j], k);
            STEP(f, bit + 2, got && want[k % n_want] &&
                                 !strcmp(got, want[k % n_want]),
                 "job %d variant %d: document %s", j, k,
                 got ? "differs from the undisturbed run" : "missing");
            free(got);
        }
    }
    return f;
}

static int
variants_in(const char *state)
{
    char series[64];
    snprintf(series, sizeof series, "cfacs_variants{state=\"%s\"}", state);
    double v = h_metric_now(D, series);
    return isnan(v) ? -1 : (int)v;
}

/* SIGTERM with a study queued: the drain ends the running variant and
 * exits 0; a restart on the same database runs the rest. */
static unsigned
scenario_restart(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--lease-ms", "1000", NULL};
    D = hd_start(flags);
    STEP(f, 0, D != NULL, "start");
    if (!D)
        return f;
    enum { NJ = 2, NV = 12 };
    char ids[NJ][64];
    for (int j = 0; j < NJ; j++) {
        char *body = slow_study(NV, 0.002 + 0.0005 * j);
        struct posted p;
        post_job(body, NULL, &p);
        snprintf(ids[j], sizeof ids[j], "%s", p.id);
        STEP(f, 1, p.status == 202, "study %d: %ld", j, p.status);
        cJSON_Delete(p.job);
        free(body);
    }
    double end = h_now() + 20;
    while (variants_in("succeeded") < 1 && hd_alive(D) && h_now() < end)
        h_sleep_ms(20);
    int left = variants_in("queued");
    int rc = hd_stop(D, SIGTERM, 20000);
    STEP(f, 2, rc == 0 && hd_log_contains(D, "drained"),
         "SIGTERM: exit %d with %d variants queued", rc, left);
    STEP(f, 3, left > 0, "variants were still queued at the SIGTERM (%d)",
         left);
    STEP(f, 4, hd_restart(D, NULL) == 0, "restart on the same database");
    f = check_completed(ids, NJ, NV, NULL, 0, f, 5);
    int s = variants_in("succeeded");
    STEP(f, 8, s == NJ * NV && variants_in("queued") == 0 &&
                   variants_in("running") == 0,
         "store: %d succeeded of %d", s, NJ * NV);
    rc = hd_stop(D, SIGTERM, 20000);
    STEP(f, 9, rc == 0 && hd_sanitizer_reports(D) == 0, "exit %d", rc);
    if (f)
        hd_log_tail(D, 25);
    hd_destroy(D);
    D = NULL;
    return f;
}

/* kill -9 while variants run; the restart (short leases) reclaims them:
 * every variant has one result, equal to an undisturbed run's, and a
 * result the store showed before the kill (group commit) survived it. */
static unsigned
scenario_kill9(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "2", "--lease-ms", "1000", NULL};
    D = hd_start(flags);
    STEP(f, 0, D != NULL, "start");
    if (!D)
        return f;
    enum { NJ = 3, NV = 8 };
    /* knot reduction off, as in slow_study */
    static const char recipe[] = "{\"steps\":[{\"surface\":\"upper\","
                                 "\"epsilon\":0.01,\"knot_reduction\":"
                                 "\"off\"},{\"surface\":\"lower\","
                                 "\"epsilon\":0.01,\"knot_reduction\":"
                                 "\"off\"}]}";
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"sweep\":{"
                       "\"/steps/0/epsilon\":[0.004,0.008,0.012,0.016],"
                       "\"/steps/1/epsilon\":[0.005,0.02]}}", mid_af, recipe);
    char ids[NJ][64];
    for (int j = 0; j < NJ; j++) {
        struct posted p;
        post_job(body, NULL, &p);
        snprintf(ids[j], sizeof ids[j], "%s", p.id);
        STEP(f, 1, p.status == 202, "study %d: %ld", j, p.status);
        cJSON_Delete(p.job);
    }
    free(body);
    double end = h_now() + 20;
    int running = 0, done = 0;
    while (h_now() < end && hd_alive(D)) {
        done = variants_in("succeeded");
        running = variants_in("running");
        if ((done >= 2 && running >= 1) || done >= NJ * NV)
            break;
        h_sleep_ms(10);
    }
    /* what the store acknowledged before the kill: rows read succeeded */
    char acked[NJ][NV + 1];
    for (int j = 0; j < NJ; j++)
        row_states(ids[j], acked[j], sizeof acked[j]);
    hd_signal(D, SIGKILL);
    int rc = hd_wait(D, 10000);
    STEP(f, 2, rc == 128 + SIGKILL && running >= 1 && done < NJ * NV,
         "kill -9 (exit %d) with %d running, %d done", rc, running, done);
    STEP(f, 3, hd_restart(D, NULL) == 0, "restart with --lease-ms 1000");
    double t_restart = h_now();
    char *want[NV];
    for (int k = 0; k < NV; k++) {
        char *r = h_fmt("{\"steps\":[{\"surface\":\"upper\",\"epsilon\":%g,"
                        "\"knot_reduction\":\"off\"},{\"surface\":"
                        "\"lower\",\"epsilon\":%g,\"knot_reduction\":"
                        "\"off\"}]}",
                        0.004 * (k / 2 + 1), k % 2 ? 0.02 : 0.005);
        want[k] = smooth_doc(mid_af, r);
        free(r);
    }
    f = check_completed(ids, NJ, NV, want, NV, f, 4);
    for (int k = 0; k < NV; k++)
        free(want[k]);
    STEP(f, 9, hd_log_contains(D, "reclaimed=") &&
                   hd_log_contains(D, "attempt=2"),
         "the restarted daemon reclaimed the dead leases and ran them again "
         "(%.1f s after the restart)", h_now() - t_restart);
    int s = variants_in("succeeded");
    STEP(f, 7, s == NJ * NV && variants_in("running") == 0 &&
                   variants_in("queued") == 0 && variants_in("failed") == 0,
         "store: %d succeeded of %d", s, NJ * NV);
    /* durable acknowledgement: a variant that read succeeded before the
     * kill -9 kept its result and was not run again after the restart */
    int n_acked = 0, rerun = 0;
    for (int j = 0; j < NJ; j++)
        for (int k = 0; acked[j][k]; k++) {
            if (acked[j][k] != 's')
                continue;
            n_acked++;
            char needle[256];
            snprintf(needle, sizeof needle, "variant job=%s variant=%d ",
                     ids[j], k);
            rerun += hd_log_contains(D, needle) ? 1 : 0;
        }
    STEP(f, 10, n_acked >= 2 && rerun == 0,
         "%d variants read succeeded before the kill; %d of them ran again",
         n_acked, rerun);
    rc = hd_stop(D, SIGTERM, 20000);
    STEP(f, 8, rc == 0 && hd_sanitizer_reports(D) == 0, "exit %d", rc);
    if (f)
        hd_log_tail(D, 25);
    hd_destroy(D);
    D = NULL;
    return f;
}

static long long
wall_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/* R-JOB-012: with --retention 1 a finished job expires one second after
 * finished_at; after expires_at its routes answer 404. */
static unsigned
scenario_retention(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--retention", "1", NULL};
    D = hd_start(flags);
    STEP(f, 0, D != NULL, "start");
    if (!D)
        return f;
    char *body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                       "\"upper\",\"epsilon\":0.01}]}}", small_af);
    struct posted p;
    post_job(body, NULL, &p);
    free(body);
    cJSON *job = h_wait_job(D, p.id, 20000);
    long long fin = h_time_ms(hj_str(job, "finished_at"));
    long long exp = h_time_ms(hj_str(job, "expires_at"));
    STEP(f, 1, is(hj_str(job, "state"), "succeeded") && fin > 0 &&
                   exp == fin + 1000,
         "finished_at %lld, expires_at %lld", fin, exp);
    cJSON_Delete(job);
    cJSON_Delete(p.job);
    while (exp > 0 && wall_ms() < exp + 1500)
        h_sleep_ms(50);
    static const char *const tails[] = {"", "/result", "/variants/0"};
    for (int k = 0; k < 3; k++) {
        char path[160];
        snprintf(path, sizeof path, "/v1/jobs/%s%s", p.id, tails[k]);
        struct hresp r;
        hc_get(D, path, &r);
        char why[300];
        STEP(f, 2, h_problem(&r, 404, "not-found", path, why, sizeof why),
             "GET %s 1.5 s after expires_at: %s", path, why);
        hc_clear(&r);
    }
    int rc = hd_stop(D, SIGTERM, 20000);
    STEP(f, 3, rc == 0 && hd_sanitizer_reports(D) == 0, "exit %d", rc);
    hd_destroy(D);
    D = NULL;
    return f;
}

/* ------------------------------------------------------------- driver */

static const struct h_scenario scenarios[] = {
    {"sweep", scenario_sweep, false},
    {"target_sweep", scenario_target_sweep, false},
    {"variants", scenario_variants, false},
    {"failed_variants", scenario_failed_variants, false},
    {"idempotency", scenario_idempotency, false},
    {"cancel", scenario_cancel, false},
    {"pagination", scenario_pagination, false},
};

/* Prints a failed stand-alone scenario (outside a round). */
static void
report(const char *name, unsigned fails, double t0)
{
    if (fails)
        fprintf(stderr, "scenario %s (workers %d): failed steps 0x%x "
                "(%.2f s)\n", name, W, fails, h_now() - t0);
}

static void
run_round(int workers)
{
    char wbuf[16];
    snprintf(wbuf, sizeof wbuf, "%d", workers);
    const char *flags[] = {"--workers", wbuf, "--lease-ms", "1000", NULL};
    W = workers;
    D = hd_start(flags);
    CHECK(D != NULL, "workers %d: the daemon starts", workers);
    if (!D)
        return;
    h_run_scenarios(D, workers, scenarios,
                    sizeof scenarios / sizeof scenarios[0], true);
    struct h_round_end e = h_end_round(D);
    D = NULL;
    CHECK(e.exit_status == 0, "workers %d: SIGTERM exit status %d", workers,
          e.exit_status);
    CHECK(e.reports == 0, "workers %d: sanitizer reports", workers);
}

static char *
text_airfoil(const char *file)
{
    char *text = h_airfoil_file(file);
    char *q = text ? h_json_string(text) : NULL;
    char *af = q ? h_fmt("{\"text\":%s}", q) : NULL;
    free(q);
    free(text);
    return af;
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    sc_af = text_airfoil("sc20714.dat");
    rae_af = text_airfoil("rae2822.dat");
    slow_af = h_synthetic_airfoil(3000, 1e-5, 7);
    mid_af = h_synthetic_airfoil(1500, 5e-5, 11);
    CHECK(sc_af && rae_af && slow_af && mid_af, "test airfoils");
    if (!sc_af || !rae_af)
        return check_summary("test_http_jobs");
    run_round(1);
    run_round(4);
    W = 1;
    double t1 = h_now();
    report("restart", scenario_restart(), t1);
    W = 2;
    t1 = h_now();
    report("kill9", scenario_kill9(), t1);
    W = 1;
    t1 = h_now();
    report("retention", scenario_retention(), t1);
    free(sc_af);
    free(rae_af);
    free(slow_af);
    free(mid_af);
    printf("test_http_jobs: %.1f s\n", h_now() - t0);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0, "%d responses without X-Request-Id or "
          "Cache-Control: no-store; last: %s", missing, last);
    return check_summary("test_http_jobs");
}
