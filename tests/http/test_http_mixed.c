/*
 * test_http_mixed.c - a mixed load on one daemon for a set time: clients
 * that smooth synchronously, clients that submit jobs and cancel half of
 * them at once, clients that give up on a request while it runs (closing
 * the connection), and readers of health, metrics and job lists. It is
 * the load of `make tsan` (60 s there, CFACS_MIXED_SECONDS; 4 s in make
 * test): every answer must be one the contract allows (200/202 and the
 * documented 503s with Retry-After, 200/409 for a cancel), no transfer may
 * fail except the ones the test itself cut short, every job must end,
 * and the daemon must stop with exit 0 and no sanitizer report
 * (ThreadSanitizer included) in its log.
 */
#include "../check.h"
#include "tests/http/harness.h"

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_JOBS 4096

static struct hdaemon *D;
static double stop_at;        /* h_now() when the clients stop */
static char *slow_body;       /* a /v1/smooth body of a few hundred ms */
static atomic_int bad;        /* answers the contract does not allow */
static atomic_int sync_ok, sync_503, jobs_posted, cancels, aborted;
static char job_ids[MAX_JOBS][64];
static atomic_int n_job_ids;
static pthread_mutex_t print_lock = PTHREAD_MUTEX_INITIALIZER;

static const char small_body[] =
    "{\"airfoil\":{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],"
    "[1,0.001]],\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
    "[1,-0.001]]},\"recipe\":{\"steps\":[{\"surface\":\"upper\","
    "\"epsilon\":0.01}]}}";

static const char job_body[] =
    "{\"airfoil\":{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],"
    "[1,0.001]],\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
    "[1,-0.001]]},\"recipe\":{\"steps\":[{\"surface\":\"upper\","
    "\"epsilon\":0.01}]},\"sweep\":{\"/steps/0/epsilon\":"
    "[0.001,0.002,0.003,0.004]}}";

static void
report_bad(const char *what, const struct hresp *r)
{
    atomic_fetch_add(&bad, 1);
    pthread_mutex_lock(&print_lock);
    fprintf(stderr, "  %s: status %ld curl %d %s %.200s\n", what, r->status,
            r->curl_code, r->error, r->body ? r->body : "");
    pthread_mutex_unlock(&print_lock);
}

/* A 503 with Retry-After: overloaded or deadline-exceeded. */
static bool
allowed_503(const struct hresp *r)
{
    return r->status == 503 && hc_header(r, "retry-after") &&
           (strstr(r->body, "overloaded") ||
            strstr(r->body, "deadline-exceeded"));
}

static void *
sync_client(void *arg)
{
    (void)arg;
    while (h_now() < stop_at) {
        struct hreq rq = {.path = "/v1/smooth", .body = small_body,
                          .no_record = true};
        struct hresp r;
        hc_do(D, &rq, &r);
        if (r.status == 200)
            atomic_fetch_add(&sync_ok, 1);
        else if (allowed_503(&r))
            atomic_fetch_add(&sync_503, 1);
        else
            report_bad("POST /v1/smooth", &r);
        hc_clear(&r);
    }
    return NULL;
}

static void *
job_client(void *arg)
{
    (void)arg;
    for (int k = 0; h_now() < stop_at; k++) {
        struct hreq rq = {.path = "/v1/jobs", .body = job_body,
                          .no_record = true};
        struct hresp r;
        hc_do(D, &rq, &r);
        cJSON *j = r.status == 202 ? hc_json(&r) : NULL;
        const char *id = hj_str(j, "id");
        if (r.status == 202 && id) {
            atomic_fetch_add(&jobs_posted, 1);
            int slot = atomic_fetch_add(&n_job_ids, 1);
            if (slot < MAX_JOBS)
                snprintf(job_ids[slot], sizeof job_ids[slot], "%s", id);
        } else if (!allowed_503(&r)) {
            report_bad("POST /v1/jobs", &r);
        }
        if (id && k % 2 == 0) {
            char path[128];
            snprintf(path, sizeof path, "/v1/jobs/%s", id);
            struct hreq del = {.method = "DELETE", .path = path,
                               .no_record = true};
            struct hresp dr;
            hc_do(D, &del, &dr);
            /* 409: it had ended already */
            if (dr.status == 200 || dr.status == 409)
                atomic_fetch_add(&cancels, 1);
            else
                report_bad("DELETE /v1/jobs/{id}", &dr);
            hc_clear(&dr);
        }
        cJSON_Delete(j);
        hc_clear(&r);
    }
    return NULL;
}

/* Sends the slow request and hangs up after a short while. */
static void *
quitter(void *arg)
{
    (void)arg;
    while (h_now() < stop_at) {
        struct hreq rq = {.path = "/v1/smooth", .body = slow_body,
                          .timeout_ms = 40, .no_record = true};
        struct hresp r;
        hc_do(D, &rq, &r);
        if (r.status == 0)
            atomic_fetch_add(&aborted, 1);
        else if (r.status != 200 && !allowed_503(&r))
            report_bad("POST /v1/smooth (quitter)", &r);
        hc_clear(&r);
    }
    return NULL;
}

static void *
reader(void *arg)
{
    (void)arg;
    static const char *const paths[] = {"/livez", "/readyz", "/metrics",
                                        "/v1/jobs?limit=20"};
    for (int k = 0; h_now() < stop_at; k++) {
        struct hreq rq = {.method = "GET", .path = paths[k % 4],
                          .no_record = true};
        struct hresp r;
        hc_do(D, &rq, &r);
        if (r.status != 200)
            report_bad(paths[k % 4], &r);
        hc_clear(&r);
        h_sleep_ms(5);
    }
    return NULL;
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    const char *env = getenv("CFACS_MIXED_SECONDS");
    double secs = env ? strtod(env, NULL) : 4.0;
    if (!(secs > 0.0 && secs <= 3600.0))
        secs = 4.0;
    char *af = h_synthetic_airfoil(3000, 1e-5, 7);
    slow_body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                      "\"upper\",\"epsilon\":0.01,\"knot_reduction\":"
                      "\"off\"}]}}", af);
    free(af);
    const char *flags[] = {"--workers", "3", "--job-workers", "2",
                           "--queue-max", "4", "--job-queue-max", "100000",
                           NULL};
    D = hd_start(flags);
    CHECK(D != NULL, "the daemon starts");
    if (!D)
        return check_summary("test_http_mixed");
    stop_at = h_now() + secs;
    void *(*fns[])(void *) = {sync_client, sync_client, sync_client,
                              job_client, job_client, quitter, reader};
    enum { N = sizeof fns / sizeof fns[0] };
    pthread_t th[N];
    for (int k = 0; k < N; k++)
        pthread_create(&th[k], NULL, fns[k], NULL);
    for (int k = 0; k < N; k++)
        pthread_join(th[k], NULL);
    int n = atomic_load(&n_job_ids);
    if (n > MAX_JOBS)
        n = MAX_JOBS;
    int unfinished = 0;
    for (int k = 0; k < n; k++) {
        cJSON *j = h_wait_job(D, job_ids[k], 60000);
        if (!h_job_finished(j))
            unfinished++;
        cJSON_Delete(j);
    }
    printf("test_http_mixed: %.0f s: %d sync 200, %d sync 503, %d jobs "
           "(%d cancels), %d requests given up by the client\n",
           secs, atomic_load(&sync_ok), atomic_load(&sync_503),
           atomic_load(&jobs_posted), atomic_load(&cancels),
           atomic_load(&aborted));
    CHECK(atomic_load(&bad) == 0, "%d answers outside the contract",
          atomic_load(&bad));
    CHECK(atomic_load(&sync_ok) > 0 && atomic_load(&jobs_posted) > 0,
          "work was done: %d sync, %d jobs", atomic_load(&sync_ok),
          atomic_load(&jobs_posted));
    CHECK(unfinished == 0, "%d of %d jobs did not end", unfinished, n);
    struct hresp r;
    hc_get(D, "/livez", &r);
    CHECK(r.status == 200, "alive after the load: %ld", r.status);
    hc_clear(&r);
    /* every connection of the load is gone from the guard's table (the
     * one asking counts), and none was refused or closed to make room */
    double open = 1e9;
    for (int k = 0; k < 600 && open > 1; k++) {
        open = h_metric_now(D, "cfacs_connections_open");
        if (open > 1)
            h_sleep_ms(50);
    }
    double refused = h_metric_now(
        D, "cfacs_connections_closed_total{reason=\"refused\"}");
    double room = h_metric_now(
        D, "cfacs_connections_closed_total{reason=\"made_room\"}");
    printf("test_http_mixed: after the load: %g connections open, %g "
           "refused, %g closed to make room\n", open, refused, room);
    CHECK(open <= 1, "%g connections still tracked after the load", open);
    CHECK(refused == 0 && room == 0, "refused %g, made room %g", refused,
          room);
    int rc = hd_stop(D, SIGTERM, 60000);
    CHECK(rc == 0, "SIGTERM exit status %d", rc);
    int reports = hd_sanitizer_reports(D);
    CHECK(reports == 0, "%d sanitizer reports", reports);
    if (rc != 0 || reports)
        hd_log_tail(D, 30);
    hd_destroy(D);
    free(slow_body);
    return check_summary("test_http_mixed");
}
