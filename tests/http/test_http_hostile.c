/*
 * test_http_hostile.c - the daemon's bounds under clients that ask for
 * too much or go away (issue 15): one deadline for the whole of a
 * many-step request (not one per step), a queued request expired by the
 * pool's timer while the only worker runs a long job variant, a worker
 * kept free for synchronous work while jobs run (the default of
 * --job-workers), and work stopped when its client hangs up.
 *
 * The slow work is a synthetic 8000-point noisy airfoil smoothed in 24
 * steps, each on a fresh segment (so every step really searches); its
 * time T alone is measured first and the checks compare with it (how
 * long an answer took relative to T, or what had happened by then),
 * never with fixed wall-clock figures. Scenarios return bit-coded
 * failures (bit k = step k).
 */
#include "../check.h"
#include "tests/http/harness.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *slow_af;   /* the airfoil object */
static char *slow_rec;  /* the 24-step recipe */
static char *slow_body; /* {"airfoil":..,"recipe":..} */
static double slow_s;   /* its time alone */
static char why[300];

static const char small_body[] =
    "{\"airfoil\":{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],"
    "[1,0.001]],\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
    "[1,-0.001]]},\"recipe\":{\"steps\":[{\"surface\":\"upper\","
    "\"epsilon\":0.01}]}}";

static struct hdaemon *
start(const char *const *flags)
{
    struct hdaemon *d = hd_start(flags);
    CHECK(d != NULL, "the daemon starts (%s %s)", flags[0], flags[1]);
    return d;
}

static void
finish(struct hdaemon *d, const char *name, unsigned fails, double t0)
{
    if (fails) {
        fprintf(stderr, "scenario %s: failed steps 0x%x (%.2f s)\n", name,
                fails, h_now() - t0);
        hd_log_tail(d, 15);
    }
    CHECK(fails == 0, "scenario %s: failed steps 0x%x", name, fails);
    if (hd_alive(d)) {
        int rc = hd_stop(d, SIGTERM, 60000);
        CHECK(rc == 0, "%s: SIGTERM exit status %d", name, rc);
    }
    CHECK(hd_sanitizer_reports(d) == 0, "%s: sanitizer reports", name);
    hd_destroy(d);
}

static void
make_slow(void)
{
    slow_af = h_synthetic_airfoil(8000, 1e-5, 3);
    char steps[8192] = "";
    size_t at = 0;
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 12; k++)
            at += (size_t)snprintf(
                steps + at, sizeof steps - at,
                "%s{\"surface\":\"%s\",\"epsilon\":0.01,\"knot_reduction\":"
                "\"off\",\"segment\":[%.4f,%.4f]}",
                at ? "," : "", s ? "lower" : "upper", 0.05 + 0.075 * k,
                0.05 + 0.075 * (k + 1));
    slow_rec = h_fmt("{\"steps\":[%s]}", steps);
    slow_body = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", slow_af, slow_rec);
}

/* Posts a job of body; its id into id. */
static bool
post_job(struct hdaemon *d, const char *body, char *id)
{
    long st = h_post_job(d, body, NULL, id);
    if (st != 202)
        snprintf(why, sizeof why, "POST /v1/jobs: %ld", st);
    return st == 202;
}

/* Waits (20 s) until job id is running. */
static bool
wait_running(struct hdaemon *d, const char *id)
{
    char path[128];
    snprintf(path, sizeof path, "/v1/jobs/%s", id);
    double end = h_now() + 20;
    while (h_now() < end) {
        long st = 0;
        cJSON *j = h_get_json(d, path, &st);
        bool run = j && hj_str(j, "state") &&
                   !strcmp(hj_str(j, "state"), "running");
        cJSON_Delete(j);
        if (run)
            return true;
        h_sleep_ms(10);
    }
    return false;
}

/* The job's progress.done (-1 unreadable). */
static int
job_done(struct hdaemon *d, const char *id)
{
    char path[128];
    snprintf(path, sizeof path, "/v1/jobs/%s", id);
    long st = 0;
    cJSON *j = h_get_json(d, path, &st);
    int n = hj_int(j, "progress/done");
    cJSON_Delete(j);
    return n;
}

/* T: the slow body alone, on a daemon without a tight deadline. */
static int
calibrate(void)
{
    const char *flags[] = {"--workers", "1", "--deadline-ms", "600000",
                           NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return -1;
    struct hresp r;
    hc_post(d, "/v1/smooth", slow_body, &r);
    slow_s = r.seconds;
    CHECK(r.status == 200, "the slow request alone: %ld %.200s", r.status,
          r.body);
    printf("test_http_hostile: the 24-step request takes %.3f s\n", slow_s);
    bool ok = r.status == 200;
    hc_clear(&r);
    finish(d, "calibrate", 0, h_now());
    return ok ? 0 : -1;
}

/* Item 1: --deadline-ms bounds the request, not each step: with a
 * deadline of T/8 the answer is 503 deadline-exceeded long before the
 * 24 steps could have run (each step alone is far under the deadline, so
 * a per-step budget would let all of them run). */
static void
scenario_deadline_across_steps(void)
{
    unsigned f = 0;
    char dl[16];
    int ms = (int)(slow_s * 1000 / 8);
    snprintf(dl, sizeof dl, "%d", ms > 50 ? ms : 50);
    const char *flags[] = {"--workers", "1", "--deadline-ms", dl, NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    struct hresp r;
    hc_post(d, "/v1/smooth", slow_body, &r);
    STEP(f, 0, h_problem(&r, 503, "deadline-exceeded", NULL, why,
                         sizeof why),
         "24 steps past the deadline: %s", why);
    STEP(f, 1, r.seconds < 0.6 * slow_s,
         "answered after %.3f s with --deadline-ms %s; the run takes %.3f s",
         r.seconds, dl, slow_s);
    hc_clear(&r);
    finish(d, "deadline_across_steps", f, t0);
}

/* Item 1: a synchronous request queued behind a long job variant on the
 * only worker is answered 503 deadline-exceeded by the pool's timer,
 * while the variant still runs (before, it waited for the worker). */
static void
scenario_queue_timer(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--deadline-ms", "200", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    char id[64] = "";
    char *job = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", slow_af, slow_rec);
    STEP(f, 0, post_job(d, job, id) && wait_running(d, id), "job: %s", why);
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 1, h_problem(&r, 503, "deadline-exceeded", NULL, why,
                         sizeof why) && hc_header(&r, "retry-after"),
         "queued behind the variant: %s", why);
    int done = job_done(d, id);
    STEP(f, 2, done == 0,
         "the answer came while the variant ran (done %d, after %.3f s)",
         done, r.seconds);
    hc_clear(&r);
    free(job);
    finish(d, "queue_timer", f, t0);
}

/* Item 1: with --workers 2 and the default --job-workers, a job of two
 * long variants runs them one at a time and a synchronous request is
 * answered at once, before either variant ends. */
static void
scenario_worker_kept(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "2", "--deadline-ms", "600000",
                           NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    char id[64] = "";
    char *job = h_fmt("{\"airfoil\":%s,\"recipe\":%s,\"sweep\":"
                      "{\"/steps/0/epsilon\":[0.01,0.011]}}", slow_af,
                      slow_rec);
    STEP(f, 0, post_job(d, job, id) && wait_running(d, id), "job: %s", why);
    h_sleep_ms(50); /* both variants would have been taken by now */
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 1, r.status == 200, "sync while the job runs: %ld %.200s",
         r.status, r.body);
    int done = job_done(d, id);
    STEP(f, 2, done == 0, "answered before a variant ended (done %d)",
         done);
    hc_clear(&r);
    free(job);
    finish(d, "worker_kept", f, t0);
}

/* Item 1: a client that hangs up during a long request stops its work
 * (before the next step): cfacs_rejected_total{reason="client_gone"}
 * counts it, and the worker is free again long before the run would
 * have ended. */
static void
scenario_client_gone(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--deadline-ms", "600000",
                           NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    static const char series[] =
        "cfacs_rejected_total{reason=\"client_gone\"}";
    struct hreq rq = {.path = "/v1/smooth", .body = slow_body,
                      .timeout_ms = 150, .no_record = true};
    struct hresp r;
    hc_do(d, &rq, &r);
    STEP(f, 0, r.status == 0, "the client gave up: %ld", r.status);
    hc_clear(&r);
    double t1 = h_now();
    double gone = h_metric_wait(d, series, 1, 20000);
    STEP(f, 1, gone >= 1, "%s = %g", series, gone);
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 2, r.status == 200 && h_now() - t1 < 0.6 * slow_s,
         "the next request: %ld after %.3f s (the run takes %.3f s)",
         r.status, h_now() - t1, slow_s);
    hc_clear(&r);
    finish(d, "client_gone", f, t0);
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    make_slow();
    if (calibrate() == 0) {
        scenario_deadline_across_steps();
        scenario_queue_timer();
        scenario_worker_kept();
        scenario_client_gone();
    }
    free(slow_af);
    free(slow_rec);
    free(slow_body);
    printf("test_http_hostile: %.1f s\n", h_now() - t0);
    return check_summary("test_http_hostile");
}
