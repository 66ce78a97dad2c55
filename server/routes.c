/*
 * routes.c - the route table and the handlers that answer on the
 * libmicrohttpd thread: job store reads and cancels (short indexed
 * queries), health, metrics, presets and the spec. Everything that parses
 * a body or smooths is deferred to the pool (work.c).
 *
 * The table is the one list of operations; `cfacsd --routes` prints it so
 * tests/http can compare it with openapi.yaml in both directions.
 */
#include "server/routes.h"

#include "server/http.h"
#include "server/jobview.h"
#include "server/spec.h"
#include "server/static_files.h"
#include "server/work.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum { M_GET = 1, M_POST = 2, M_DELETE = 4 };

/* What each method of a route needs (auth.h): AUTH_OPEN (no token),
 * AUTH_ANY (any valid token) or scope bits. A route added without them
 * needs a valid token (0 = AUTH_ANY): closed unless marked open. */
struct route {
    const char *path;  /* OpenAPI path template */
    unsigned methods;  /* M_* bits */
    const char *allow; /* Allow header */
    unsigned get;      /* need of GET (and HEAD) */
    unsigned post;     /* need of POST */
    unsigned del;      /* need of DELETE */
};

static const struct route table[ROUTE_COUNT] = {
    [ROUTE_SMOOTH] = {"/v1/smooth", M_POST, "POST, OPTIONS",
                      .post = SCOPE_SMOOTH},
    [ROUTE_CURVATURE] = {"/v1/curvature", M_POST, "POST, OPTIONS",
                         .post = SCOPE_SMOOTH},
    [ROUTE_JOBS] = {"/v1/jobs", M_GET | M_POST, "GET, POST, OPTIONS",
                    .get = SCOPE_JOBS_READ, .post = SCOPE_JOBS_SUBMIT},
    [ROUTE_JOB] = {"/v1/jobs/{id}", M_GET | M_DELETE, "GET, DELETE, OPTIONS",
                   .get = SCOPE_JOBS_READ, .del = SCOPE_JOBS_SUBMIT},
    [ROUTE_JOB_RESULT] = {"/v1/jobs/{id}/result", M_GET, "GET, OPTIONS",
                          .get = SCOPE_JOBS_READ},
    [ROUTE_JOB_VARIANT] = {"/v1/jobs/{id}/variants/{k}", M_GET,
                           "GET, OPTIONS", .get = SCOPE_JOBS_READ},
    [ROUTE_PRESETS] = {"/v1/presets", M_GET, "GET, OPTIONS",
                       .get = AUTH_ANY},
    [ROUTE_OPENAPI] = {"/openapi.yaml", M_GET, "GET, OPTIONS",
                       .get = AUTH_ANY},
    [ROUTE_LIVEZ] = {"/livez", M_GET, "GET, OPTIONS", .get = AUTH_OPEN},
    [ROUTE_READYZ] = {"/readyz", M_GET, "GET, OPTIONS", .get = AUTH_OPEN},
    [ROUTE_METRICS] = {"/metrics", M_GET, "GET, OPTIONS",
                       .get = SCOPE_METRICS},
    [ROUTE_COMPARE] = {"/v1/compare", M_POST, "POST, OPTIONS",
                       .post = SCOPE_SMOOTH},
    [ROUTE_DASHBOARD] = {"/", M_GET, "GET, OPTIONS", .get = AUTH_OPEN},
    [ROUTE_ASSET] = {"/assets/{name}", M_GET, "GET, OPTIONS",
                     .get = AUTH_OPEN},
    [ROUTE_UNKNOWN] = {"other", 0, ""},
};

static const char *const names[ROUTE_COUNT] = {
    "/v1/smooth",    "/v1/curvature",
    "/v1/jobs",      "/v1/jobs/{id}",
    "/v1/jobs/{id}/result", "/v1/jobs/{id}/variants/{k}",
    "/v1/presets",   "/openapi.yaml",
    "/livez",        "/readyz",
    "/metrics",      "/v1/compare",
    "/",             "/assets/{name}",
    "other"};

const char *const *
routes_names(void)
{
    return names;
}

void
routes_print(void *out)
{
    static const char *const mnames[] = {"GET", "POST", "DELETE"};
    for (int r = 0; r < ROUTE_UNKNOWN; r++) {
        for (int m = 0; m < 3; m++)
            if (table[r].methods & (1u << m))
                fprintf((FILE *)out, "%s %s\n", mnames[m], table[r].path);
        fprintf((FILE *)out, "OPTIONS %s\n", table[r].path);
    }
}

/* The need of one method as printed by routes_print_scopes. */
static void
need_name(unsigned need, char *buf, size_t size)
{
    if (need == AUTH_OPEN)
        snprintf(buf, size, "open");
    else if (need == AUTH_ANY)
        snprintf(buf, size, "any");
    else
        auth_scope_names(need, buf, size);
}

void
routes_print_scopes(void *out)
{
    static const char *const mnames[] = {"GET", "POST", "DELETE"};
    for (int r = 0; r < ROUTE_UNKNOWN; r++) {
        for (int m = 0; m < 3; m++) {
            if (!(table[r].methods & (1u << m)))
                continue;
            char buf[96];
            need_name(routes_need(r, mnames[m]), buf, sizeof buf);
            fprintf((FILE *)out, "%s %s %s\n", mnames[m], table[r].path, buf);
        }
        fprintf((FILE *)out, "OPTIONS %s open\n", table[r].path);
    }
}

/* Copies the path segment at *p (up to '/' or the end) into buf. */
static bool
take_segment(const char **p, char *buf, size_t size)
{
    const char *s = *p, *e = strchr(s, '/');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    if (n == 0 || n >= size)
        return false;
    memcpy(buf, s, n);
    buf[n] = '\0';
    *p = s + n;
    return true;
}

/* /v1/jobs/{id}[/result | /variants/{k}] */
static int
match_job(struct request *rq, const char *rest)
{
    if (!take_segment(&rest, rq->job_id, sizeof rq->job_id)) {
        /* too long to be an id: the route, with an id that never exists */
        rq->job_id[0] = '\0';
        rest = strchr(rest, '/') ? strchr(rest, '/') : rest + strlen(rest);
    }
    if (!*rest)
        return ROUTE_JOB;
    if (!strcmp(rest, "/result"))
        return ROUTE_JOB_RESULT;
    static const char pre[] = "/variants/";
    if (strncmp(rest, pre, sizeof pre - 1) != 0)
        return ROUTE_UNKNOWN;
    const char *k = rest + sizeof pre - 1;
    size_t n = strlen(k);
    if (n == 0 || n > 7 || strspn(k, "0123456789") != n)
        return ROUTE_UNKNOWN;
    rq->variant = (int)strtol(k, NULL, 10); /* 1-7 digits, checked above */
    return ROUTE_JOB_VARIANT;
}

int
routes_match(struct request *rq, const char *url)
{
    for (int r = 0; r < ROUTE_UNKNOWN; r++)
        if (!strchr(table[r].path, '{') && !strcmp(url, table[r].path))
            return r;
    static const char jobs[] = "/v1/jobs/";
    if (!strncmp(url, jobs, sizeof jobs - 1) && url[sizeof jobs - 1])
        return match_job(rq, url + sizeof jobs - 1);
    if (!strncmp(url, "/assets/", 8) && url[8])
        return ROUTE_ASSET;
    return ROUTE_UNKNOWN;
}

static unsigned
method_bit(const char *method)
{
    if (!strcmp(method, "GET") || !strcmp(method, "HEAD"))
        return M_GET;
    if (!strcmp(method, "POST"))
        return M_POST;
    if (!strcmp(method, "DELETE"))
        return M_DELETE;
    return 0;
}

bool
routes_is_allowed(int route, const char *method, const char **allow)
{
    if (route < 0 || route >= ROUTE_UNKNOWN)
        return false;
    *allow = table[route].allow;
    return (table[route].methods & method_bit(method)) != 0;
}

unsigned
routes_need(int route, const char *method)
{
    if (route < 0 || route >= ROUTE_UNKNOWN || !strcmp(method, "OPTIONS"))
        return AUTH_OPEN; /* 404 and CORS preflights carry no token */
    unsigned m = method_bit(method);
    return m == M_GET ? table[route].get
           : m == M_POST ? table[route].post
           : m == M_DELETE ? table[route].del
                           : AUTH_OPEN;
}

bool
routes_has_body(int route, const char *method)
{
    return route >= 0 && route < ROUTE_UNKNOWN && !strcmp(method, "POST");
}

static void
reply_store_error(struct request *rq, const struct cf_error *err)
{
    atomic_store(&rq->srv->store_failed, true);
    reply_problem(rq, PROBLEM_UNAVAILABLE, NULL, "job store: %s", err->msg);
}

/* Whether a finished job is past its retention (the janitor deletes it
 * within a second; until then it is already gone for readers). */
static bool
is_expired(const struct store_job *job)
{
    return job->expires_ms > 0 && job->expires_ms <= server_wall_ms();
}

/* Whether the caller may see job: its owner, or admin (every request is
 * admin without --tokens). Another principal's job is "not found", so a
 * job id tells nothing to whoever does not own it. */
static bool
is_visible(const struct request *rq, const struct store_job *job)
{
    return (rq->who.scopes & SCOPE_ADMIN) ||
           !strcmp(job->principal, rq->who.principal);
}

/* The principal whose jobs a list shows: NULL (all) for admin. */
static const char *
list_principal(const struct request *rq)
{
    return (rq->who.scopes & SCOPE_ADMIN) ? NULL : rq->who.principal;
}

/* Looks the path's job up; replies 404 / 503 itself when it cannot. */
static bool
load_job(struct request *rq, struct store_job *job)
{
    struct server *srv = rq->srv;
    struct cf_error err;
    cf_error_init(&err);
    bool found = false;
    if (rq->job_id[0] &&
        srv->ops->get_job(srv->store, rq->job_id, job, &found, &err) !=
            CF_OK) {
        reply_store_error(rq, &err);
        return false;
    }
    if (!found || is_expired(job) || !is_visible(rq, job)) {
        reply_problem(rq, PROBLEM_NOT_FOUND, NULL, "no job %s", rq->job_id);
        return false;
    }
    return true;
}

static void
reply_doc(struct request *rq, int status, enum cf_status st, char *doc,
          size_t len, const struct cf_error *err)
{
    if (st != CF_OK)
        reply_problem(rq, PROBLEM_OUT_OF_MEMORY, NULL, "%s", err->msg);
    else
        reply_owned(rq, status, "application/json", doc, len);
}

static void
get_job(struct request *rq)
{
    struct store_job job;
    if (!load_job(rq, &job))
        return;
    char *doc = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = jobview_job_doc(&job, &doc, &len, &err);
    reply_doc(rq, 200, st, doc, len, &err);
}

static void
cancel_job(struct request *rq)
{
    struct server *srv = rq->srv;
    struct store_job job;
    bool found = false, finished = false;
    struct cf_error err;
    cf_error_init(&err);
    /* ownership first (a job's principal never changes, so the check
     * holds for the cancel that follows) */
    if (!load_job(rq, &job))
        return;
    if (srv->ops->cancel_job(srv->store, rq->job_id, server_wall_ms(), &job,
                             &found, &finished, &err) != CF_OK) {
        reply_store_error(rq, &err);
        return;
    }
    if (!found) {
        reply_problem(rq, PROBLEM_NOT_FOUND, NULL, "no job %s", rq->job_id);
        return;
    }
    if (finished) {
        reply_problem(rq, PROBLEM_CONFLICT, NULL, "job %s has already "
                      "ended (%s)", job.id, store_job_state_name(job.state));
        return;
    }
    char *doc = NULL;
    size_t len = 0;
    enum cf_status st = jobview_job_doc(&job, &doc, &len, &err);
    reply_doc(rq, 200, st, doc, len, &err);
}

static void
get_result(struct request *rq)
{
    struct store_job job;
    if (!load_job(rq, &job))
        return;
    char *doc = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = jobview_result_doc(rq->srv->ops, rq->srv->store,
                                           &job, &doc, &len, &err);
    if (st == CF_EIO)
        reply_store_error(rq, &err);
    else
        reply_doc(rq, 200, st, doc, len, &err);
}

static void
get_variant(struct request *rq)
{
    struct server *srv = rq->srv;
    struct store_job job;
    if (!load_job(rq, &job))
        return;
    struct store_variant v;
    store_variant_init(&v);
    bool found = false;
    struct cf_error err;
    cf_error_init(&err);
    if (rq->job_id[0] &&
        srv->ops->get_variant(srv->store, rq->job_id, rq->variant, true, &v,
                              &found, &err) != CF_OK) {
        reply_store_error(rq, &err);
        return;
    }
    if (!found) {
        reply_problem(rq, PROBLEM_NOT_FOUND, NULL, "no variant %d of job %s",
                      rq->variant, rq->job_id);
    } else if (v.state == STORE_VARIANT_SUCCEEDED && v.document) {
        reply_owned(rq, 200, "application/json", v.document,
                    strlen(v.document));
        v.document = NULL;
    } else {
        reply_problem(rq, PROBLEM_CONFLICT, NULL, "variant %d is %s%s%s",
                      rq->variant, store_variant_state_name(v.state),
                      v.state == STORE_VARIANT_FAILED ? "; its error is in "
                                                        "the result table"
                                                      : "",
                      v.state < STORE_VARIANT_SUCCEEDED ? "; try again later"
                                                        : "");
        if (v.state < STORE_VARIANT_SUCCEEDED)
            rq->reply.retry_after = 1;
    }
    store_variant_clear(&v);
}

/* A query integer in lo..hi, or the default when absent. */
static bool
query_int(struct request *rq, const char *name, int lo, int hi, int dflt,
          int *out)
{
    const char *v = http_query(rq, name);
    *out = dflt;
    if (!v)
        return true;
    char *end = NULL;
    long x = strtol(v, &end, 10);
    if (end == v || *end || x < lo || x > hi) {
        reply_problem(rq, PROBLEM_INVALID_PARAMETER, NULL,
                      "%s must be an integer in %d..%d", name, lo, hi);
        return false;
    }
    *out = (int)x;
    return true;
}

static void
list_jobs(struct request *rq)
{
    struct server *srv = rq->srv;
    int limit;
    if (!query_int(rq, "limit", 1, STORE_LIST_MAX, 20, &limit))
        return;
    const char *sname = http_query(rq, "state");
    int state = sname ? store_job_state_parse(sname) : -1;
    if (sname && state < 0) {
        reply_problem(rq, PROBLEM_INVALID_PARAMETER, NULL,
                      "state must be queued, running, succeeded, failed or "
                      "cancelled");
        return;
    }
    const char *cursor = http_query(rq, "cursor");
    if (cursor && strlen(cursor) >= STORE_ID_SIZE) {
        reply_problem(rq, PROBLEM_INVALID_PARAMETER, NULL,
                      "cursor is not one this daemon made");
        return;
    }
    struct store_job *jobs = calloc((size_t)limit, sizeof *jobs);
    if (!jobs) {
        reply_problem(rq, PROBLEM_OUT_OF_MEMORY, NULL, "listing jobs");
        return;
    }
    int count = 0;
    bool more = false;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st =
        srv->ops->list_jobs(srv->store, list_principal(rq), cursor, state,
                            limit, jobs, &count, &more, &err);
    if (st == CF_EINVAL) {
        reply_problem(rq, PROBLEM_INVALID_PARAMETER, NULL,
                      "cursor is not one this daemon made (or its job was "
                      "purged)");
    } else if (st != CF_OK) {
        reply_store_error(rq, &err);
    } else {
        char *doc = NULL;
        size_t len = 0;
        int kept = 0; /* expired jobs are gone for readers */
        for (int k = 0; k < count; k++)
            if (!is_expired(&jobs[k]))
                jobs[kept++] = jobs[k];
        st = jobview_list_doc(jobs, kept, more, &doc, &len, &err);
        reply_doc(rq, 200, st, doc, len, &err);
    }
    free(jobs);
}

static void
get_metrics(struct request *rq)
{
    struct server *srv = rq->srv;
    struct pool_stats ps;
    pool_get_stats(srv->pool, &ps);
    struct store_counts sc;
    struct cf_error err;
    cf_error_init(&err);
    bool have = srv->ops->counts(srv->store, &sc, &err) == CF_OK;
    size_t len = 0;
    char *text = metrics_render(&srv->metrics, &ps, have ? &sc : NULL, &len);
    if (text && srv->guard) { /* the connection guard's counters */
        struct guard_stats gs;
        guard_get_stats(srv->guard, &gs);
        char more[640];
        int n = snprintf(
            more, sizeof more,
            "# HELP cfacs_connections_open Connections open now.\n"
            "# TYPE cfacs_connections_open gauge\n"
            "cfacs_connections_open %d\n"
            "# HELP cfacs_connections_closed_total Connections the guard "
            "closed or refused, by reason.\n"
            "# TYPE cfacs_connections_closed_total counter\n"
            "cfacs_connections_closed_total{reason=\"header_timeout\"} %lld\n"
            "cfacs_connections_closed_total{reason=\"body_timeout\"} %lld\n"
            "cfacs_connections_closed_total{reason=\"made_room\"} %lld\n"
            "cfacs_connections_closed_total{reason=\"refused\"} %lld\n",
            gs.open, gs.closed_headers, gs.closed_body, gs.made_room,
            gs.refused);
        char *grown = n > 0 ? realloc(text, len + (size_t)n + 1) : NULL;
        if (grown) {
            memcpy(grown + len, more, (size_t)n + 1);
            text = grown;
            len += (size_t)n;
        }
    }
    if (!text)
        reply_problem(rq, PROBLEM_OUT_OF_MEMORY, NULL, "rendering metrics");
    else
        reply_owned(rq, 200, "text/plain; version=0.0.4; charset=utf-8",
                    text, len);
}

static void
get_readyz(struct request *rq)
{
    struct server *srv = rq->srv;
    static const char ready[] = "{\"status\":\"ready\"}";
    static const char draining[] = "{\"status\":\"draining\"}";
    static const char failed[] = "{\"status\":\"store_unavailable\"}";
    if (atomic_load(&srv->draining)) {
        reply_copy(rq, 503, "application/json", draining,
                   sizeof draining - 1);
    } else if (atomic_load(&srv->store_failed)) {
        reply_copy(rq, 503, "application/json", failed, sizeof failed - 1);
    } else {
        reply_copy(rq, 200, "application/json", ready, sizeof ready - 1);
        return;
    }
    rq->reply.retry_after = 1;
}

/* Accept for /v1/smooth: the first listed type we can write wins. */
static bool
choose_text(struct request *rq, bool *text)
{
    const char *a = http_header(rq, "Accept");
    *text = false;
    if (!a || !*a)
        return true;
    while (*a) {
        while (*a == ' ' || *a == ',')
            a++;
        size_t n = strcspn(a, ",;");
        while (n > 0 && a[n - 1] == ' ')
            n--;
        if ((n == 16 && !strncasecmp(a, "application/json", n)) ||
            (n == 13 && !strncasecmp(a, "application/*", n)) ||
            (n == 3 && !strncmp(a, "*/*", n)))
            return true;
        if ((n == 10 && !strncasecmp(a, "text/plain", n)) ||
            (n == 6 && !strncasecmp(a, "text/*", n))) {
            *text = true;
            return true;
        }
        a += strcspn(a, ",");
    }
    return false;
}

/* POST routes: checks shared by all, then the pool. True when rq went
 * to a worker (the caller must not touch it any more). */
static bool
defer_post(struct request *rq, request_work_fn fn)
{
    struct server *srv = rq->srv;
    if (atomic_load(&srv->draining)) {
        metrics_reject(&srv->metrics, METRICS_REJECT_DRAINING);
        reply_problem(rq, PROBLEM_UNAVAILABLE, NULL,
                      "the daemon is shutting down");
        return false;
    }
    return http_defer(rq, fn);
}

static bool
post_jobs(struct request *rq)
{
    const char *key = http_header(rq, "Idempotency-Key");
    if (key) {
        size_t n = strlen(key);
        bool ok = n >= 1 && n <= STORE_IDEM_KEY_MAX;
        for (size_t k = 0; ok && k < n; k++)
            ok = key[k] >= 0x20 && key[k] <= 0x7e;
        if (!ok) {
            reply_problem(rq, PROBLEM_INVALID_PARAMETER, NULL,
                          "Idempotency-Key must be 1-%d printable ASCII "
                          "characters", STORE_IDEM_KEY_MAX);
            return false;
        }
        memcpy(rq->idem_key, key, n + 1);
    }
    return defer_post(rq, work_submit_job);
}

static bool
post_smooth(struct request *rq)
{
    bool text = false;
    if (!choose_text(rq, &text)) {
        reply_problem(rq, PROBLEM_NOT_ACCEPTABLE, NULL,
                      "this route answers application/json or text/plain");
        return false;
    }
    rq->want_text = text;
    return defer_post(rq, work_smooth);
}

static void
dispatch_get(struct request *rq)
{
    static const char live[] = "{\"status\":\"ok\"}";
    struct server *srv = rq->srv;
    switch (rq->route) {
    case ROUTE_JOBS: list_jobs(rq); break;
    case ROUTE_JOB: get_job(rq); break;
    case ROUTE_JOB_RESULT: get_result(rq); break;
    case ROUTE_JOB_VARIANT: get_variant(rq); break;
    case ROUTE_PRESETS:
        reply_copy(rq, 200, "application/json", srv->presets,
                   srv->presets_len);
        break;
    case ROUTE_OPENAPI:
        reply_copy(rq, 200, "application/yaml", server_openapi_yaml,
                   server_openapi_yaml_len);
        break;
    case ROUTE_LIVEZ:
        reply_copy(rq, 200, "application/json", live, sizeof live - 1);
        break;
    case ROUTE_READYZ: get_readyz(rq); break;
    case ROUTE_METRICS: get_metrics(rq); break;
    case ROUTE_DASHBOARD:
    case ROUTE_ASSET: static_files_reply(rq); break;
    default:
        reply_problem(rq, PROBLEM_INTERNAL, NULL, "unrouted GET");
    }
}

bool
routes_dispatch(struct request *rq)
{
    if (!strcmp(rq->method, "OPTIONS")) {
        reply_owned(rq, 204, NULL, NULL, 0);
        rq->reply.allow = table[rq->route].allow;
        return false;
    }
    unsigned m = method_bit(rq->method);
    if (m == M_POST) {
        if (rq->route == ROUTE_SMOOTH)
            return post_smooth(rq);
        if (rq->route == ROUTE_CURVATURE)
            return defer_post(rq, work_curvature);
        if (rq->route == ROUTE_COMPARE)
            return defer_post(rq, work_compare);
        return post_jobs(rq);
    }
    if (m == M_DELETE)
        cancel_job(rq);
    else
        dispatch_get(rq);
    return false;
}
