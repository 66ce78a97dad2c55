/*
 * test_http_hostile.c - the daemon's bounds under clients that ask for
 * too much or go away (issue 15): one deadline for the whole of a
 * many-step request (not one per step), a queued request expired by the
 * pool's timer while the only worker runs a long job variant, a worker
 * kept free for synchronous work while jobs run (the default of
 * --job-workers), work stopped when its client hangs up, and SIGTERM
 * bounded by --drain-timeout-ms (a running variant stops and is released,
 * then completes after a restart).
 *
 * The slow work is a synthetic 8000-point noisy airfoil smoothed in 24
 * steps, each on a fresh segment (so every step really searches); its
 * time T alone is measured first and the checks compare with it (how
 * long an answer took relative to T, or what had happened by then),
 * never with fixed wall-clock figures. Scenarios return bit-coded
 * failures (bit k = step k).
 *
 * Slow clients (item 2): 100 connections that drip their headers one
 * byte at a time (and reconnect when closed) against --max-connections
 * 32, while a legitimate client asks /livez ten times: every answer must
 * come within 1 s (libmicrohttpd alone leaves it in the backlog). One
 * drip-fed connection and one with a slow body, on a daemon with room,
 * are closed at --header-timeout-ms / --body-timeout-ms although they
 * never go idle.
 *
 * Body memory (item 5): --body-memory bounds the bodies held at once
 * (503 overloaded at header time past it).
 *
 * HTTP framing (item 8): HTTP/1.1 without Host is 400 bad-request,
 * Content-Length headers that differ 400, a transfer coding other than
 * chunked 501 not-implemented at once, each with the connection closed.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <sys/socket.h>
#include <unistd.h>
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

static size_t raw_exchange(struct hdaemon *d, const char *req, char *buf,
                           size_t cap, bool *closed, double *secs);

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
    struct hreq rq = {.path = "/v1/smooth", .body = slow_body,
                      .timeout_ms = 600000}; /* sanitizer builds: slow */
    struct hresp r;
    hc_do(d, &rq, &r);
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
    /* a raw connection, closed once the daemon says the request runs */
    char *req = h_fmt("POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                      "Content-Type: application/json\r\nContent-Length: "
                      "%zu\r\n\r\n%s", strlen(slow_body), slow_body);
    int fd = raw_connect(d);
    STEP(f, 0, fd >= 0 && raw_send(fd, req, strlen(req)) == 0,
         "send the slow request");
    double running = h_metric_wait(d, "cfacs_requests_running", 1, 20000);
    STEP(f, 0, running >= 1, "it runs: cfacs_requests_running %g", running);
    if (fd >= 0)
        close(fd);
    free(req);
    double t1 = h_now();
    double gone = h_metric_wait(d, series, 1, 20000);
    printf("test_http_hostile: a hang-up %s seen after %.3f s (the run "
           "takes %.3f s)\n", gone >= 1 ? "was" : "was not", h_now() - t1,
           slow_s);
    STEP(f, 1, gone >= 1, "%s = %g", series, gone);
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 2, r.status == 200 && h_now() - t1 < 0.6 * slow_s,
         "the next request: %ld after %.3f s (the run takes %.3f s)",
         r.status, h_now() - t1, slow_s);
    hc_clear(&r);
    finish(d, "client_gone", f, t0);
}

/* The attackers: N sockets fed one header byte each per round. */
enum { DRIPS = 100 };
struct drip {
    struct hdaemon *d;
    atomic_bool stop;
    atomic_int reconnects;
    int fd[DRIPS];
};

static int
drip_open(struct hdaemon *d)
{
    int fd = raw_connect(d);
    static const char start[] = "GET /livez HTTP/1.1\r\nHost: 127.0.0.1\r\nX";
    if (fd >= 0 && send(fd, start, sizeof start - 1, MSG_NOSIGNAL) < 0) {
        close(fd);
        fd = -1;
    }
    return fd;
}

/* Whether fd was closed by the peer (readable with EOF, or an error). */
static bool
peer_closed(int fd)
{
    struct pollfd p = {fd, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0)
        return false;
    char c;
    ssize_t n = recv(fd, &c, 1, MSG_DONTWAIT);
    return n <= 0;
}

static void *
drip_main(void *arg)
{
    struct drip *dr = arg;
    while (!atomic_load(&dr->stop)) {
        for (int k = 0; k < DRIPS; k++) {
            if (dr->fd[k] >= 0 && peer_closed(dr->fd[k])) {
                close(dr->fd[k]);
                dr->fd[k] = -1;
            }
            if (dr->fd[k] < 0) {
                dr->fd[k] = drip_open(dr->d);
                atomic_fetch_add(&dr->reconnects, 1);
            } else {
                send(dr->fd[k], "a", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
            }
        }
        h_sleep_ms(200);
    }
    for (int k = 0; k < DRIPS; k++)
        if (dr->fd[k] >= 0)
            close(dr->fd[k]);
    return NULL;
}

static void
scenario_drip(void)
{
    unsigned f = 0;
    const char *flags[] = {"--max-connections", "32",
                           "--per-ip-connections", "1000",
                           "--header-timeout-ms", "3000", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    struct drip *dr = calloc(1, sizeof *dr);
    dr->d = d;
    for (int k = 0; k < DRIPS; k++)
        dr->fd[k] = -1;
    pthread_t th;
    pthread_create(&th, NULL, drip_main, dr);
    h_sleep_ms(500);
    int answered = 0;
    double worst = 0;
    for (int k = 0; k < 10; k++) {
        struct hreq rq = {.method = "GET", .path = "/livez",
                          .timeout_ms = 5000, .no_record = true};
        struct hresp r;
        hc_do(d, &rq, &r);
        if (r.status == 200 && r.seconds < 1.0)
            answered++;
        if (r.seconds > worst)
            worst = r.seconds;
        hc_clear(&r);
        h_sleep_ms(300);
    }
    atomic_store(&dr->stop, true);
    pthread_join(th, NULL);
    printf("test_http_hostile: drip: %d of 10 answered within 1 s (worst "
           "%.3f s), %d attacker (re)connections\n", answered, worst,
           atomic_load(&dr->reconnects));
    STEP(f, 0, answered == 10, "%d of 10 legit requests answered within "
         "1 s among %d drip-fed connections (worst %.3f s)", answered,
         DRIPS, worst);
    free(dr);
    /* no pressure now: one drip-fed connection and one slow body are
     * closed at their deadlines (3 s here, 2 s for the body) */
    finish(d, "drip", f, t0);
    f = 0;
    const char *flags2[] = {"--header-timeout-ms", "1500",
                            "--body-timeout-ms", "1500", NULL};
    d = start(flags2);
    if (!d)
        return;
    t0 = h_now();
    int hf = drip_open(d);
    int bf = raw_connect(d);
    static const char post[] =
        "POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
        "application/json\r\nContent-Length: 1000\r\n\r\n{";
    STEP(f, 1, hf >= 0 && bf >= 0 &&
                   send(bf, post, sizeof post - 1, MSG_NOSIGNAL) > 0,
         "connect");
    double hclosed = -1, bclosed = -1;
    while (h_now() - t0 < 10 && (hclosed < 0 || bclosed < 0)) {
        if (hclosed < 0 && peer_closed(hf))
            hclosed = h_now() - t0;
        if (bclosed < 0 && peer_closed(bf))
            bclosed = h_now() - t0;
        send(hf, "a", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
        send(bf, " ", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
        h_sleep_ms(100);
    }
    STEP(f, 2, hclosed >= 1.0 && hclosed < 4.0,
         "drip-fed headers closed after %.2f s (--header-timeout-ms 1500)",
         hclosed);
    STEP(f, 3, bclosed >= 1.0 && bclosed < 4.0,
         "slow body closed after %.2f s (--body-timeout-ms 1500)", bclosed);
    if (hf >= 0)
        close(hf);
    if (bf >= 0)
        close(bf);
    struct hresp r;
    hc_get(d, "/livez", &r);
    STEP(f, 4, r.status == 200, "livez afterwards: %ld", r.status);
    hc_clear(&r);
    finish(d, "deadlines", f, t0);
}

/* Item 4: SIGTERM with --drain-timeout-ms 300 while a long variant runs:
 * the variant's steps stop at the drain deadline and the daemon exits
 * soon after (before: when the variant ended); the variant is released,
 * not failed, and a restart runs it to success. */
static void
scenario_drain_bounded(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--drain-timeout-ms", "300",
                           "--deadline-ms", "600000", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    char id[64] = "";
    char *job = h_fmt("{\"airfoil\":%s,\"recipe\":%s}", slow_af, slow_rec);
    STEP(f, 0, post_job(d, job, id) && wait_running(d, id), "job: %s", why);
    double t1 = h_now();
    int rc = hd_stop(d, SIGTERM, 120000);
    double took = h_now() - t1;
    printf("test_http_hostile: SIGTERM with --drain-timeout-ms 300 during a "
           "%.3f s variant: exit after %.3f s\n", slow_s, took);
    STEP(f, 1, rc == 0, "SIGTERM exit status %d", rc);
    STEP(f, 2, took < 0.3 + 0.4 * slow_s,
         "exit %.3f s after SIGTERM with --drain-timeout-ms 300 (the "
         "variant alone takes %.3f s)", took, slow_s);
    STEP(f, 3, hd_restart(d, NULL) == 0, "restart");
    cJSON *j = h_wait_job(d, id, 600000);
    STEP(f, 4, j && hj_str(j, "state") &&
                   !strcmp(hj_str(j, "state"), "succeeded") &&
                   hj_int(j, "progress/failed") == 0,
         "after the restart the job %s (failed %d)", h_sv(hj_str(j, "state")),
         hj_int(j, "progress/failed"));
    cJSON_Delete(j);
    free(job);
    finish(d, "drain_bounded", f, t0);
}

/* Item 5: --body-memory bounds the bodies held at once: three clients
 * that each declare a 1 MB body and send only its start hold the 3 MiB
 * budget; a fourth such request is answered 503 overloaded at header
 * time, a small request still passes, and once the three are gone a
 * large declaration is taken again. */
static void
scenario_body_memory(void)
{
    unsigned f = 0;
    const char *flags[] = {"--body-max", "1M", "--body-memory", "3M",
                           "--workers", "1", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    static const char head[] =
        "POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
        "application/json\r\nContent-Length: 1000000\r\n\r\n";
    char part[1001];
    memset(part, ' ', 1000);
    part[1000] = '\0';
    int fd[3];
    for (int k = 0; k < 3; k++) {
        fd[k] = raw_connect(d);
        STEP(f, 0, fd[k] >= 0 && raw_send(fd[k], head, strlen(head)) == 0 &&
                       raw_send(fd[k], part, 1000) == 0,
             "holder %d", k);
    }
    h_sleep_ms(300);
    char buf[2048];
    bool closed = false;
    double secs = 0;
    raw_exchange(d, head, buf, sizeof buf, &closed, &secs);
    STEP(f, 1, !strncmp(buf, "HTTP/1.1 503", 12) &&
                   strstr(buf, "urn:cfacs:problem:overloaded") &&
                   strstr(buf, "Retry-After") && secs < 2.0,
         "a fourth 1 MB body: %.160s (after %.2f s)", buf, secs);
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 2, r.status == 200, "a small request meanwhile: %ld", r.status);
    hc_clear(&r);
    double n = h_metric_now(d, "cfacs_rejected_total{reason=\"body_memory\"}");
    STEP(f, 3, n == 1, "rejected body_memory = %g", n);
    for (int k = 0; k < 3; k++)
        if (fd[k] >= 0)
            close(fd[k]);
    h_sleep_ms(500);
    int g = raw_connect(d);
    size_t got = 0;
    if (g >= 0 && raw_send(g, head, strlen(head)) == 0)
        got = raw_read(g, buf, sizeof buf, 1000, &closed, &secs);
    STEP(f, 4, g >= 0 && got == 0 && !closed,
         "a 1 MB body is taken again once the holders left: %zu bytes "
         "answered: %.100s", got, got ? buf : "");
    if (g >= 0)
        close(g);
    finish(d, "body_memory", f, t0);
}

/* One raw request on a new connection: the answer (closed by the
 * daemon) into buf; *secs how long it took. */
static size_t
raw_exchange(struct hdaemon *d, const char *req, char *buf, size_t cap,
             bool *closed, double *secs)
{
    int fd = raw_connect(d);
    *closed = false;
    *secs = 0;
    buf[0] = '\0';
    if (fd < 0 || raw_send(fd, req, strlen(req)) != 0) {
        if (fd >= 0)
            close(fd);
        return 0;
    }
    size_t n = raw_read(fd, buf, cap, 5000, closed, secs);
    close(fd);
    return n;
}

/* Item 8: HTTP framing the daemon now refuses itself. */
static void
scenario_framing(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return;
    double t0 = h_now();
    static const char post[] = "POST /v1/smooth HTTP/1.1\r\nHost: "
                               "127.0.0.1\r\nContent-Type: "
                               "application/json\r\n";
    struct {
        const char *req;
        const char *status; /* the status line's start */
        const char *type;   /* problem type, NULL: any */
    } cases[] = {
        {"GET /livez HTTP/1.1\r\n\r\n", "HTTP/1.1 400",
         "urn:cfacs:problem:bad-request"},
        {"GET /livez HTTP/1.0\r\n\r\n", "HTTP/1.1 200", NULL},
        {"%sContent-Length: 2\r\nContent-Length: 7\r\n\r\n{}",
         "HTTP/1.1 400", "urn:cfacs:problem:bad-request"},
        {"%sTransfer-Encoding: gzip, chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n",
         "HTTP/1.1 501", "urn:cfacs:problem:not-implemented"},
        {"%sTransfer-Encoding: chunked\r\nContent-Length: 2\r\n\r\n"
         "2\r\n{}\r\n0\r\n\r\n",
         "HTTP/1.1 400", "urn:cfacs:problem:bad-request"},
        /* libmicrohttpd answers this one itself, before the daemon sees
         * the request: only that it is a 400 and the daemon lives */
        {"%sContent-Length: 5x\r\n\r\n{}", "HTTP/1.1 400", NULL},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char req[512], buf[4096];
        const char *tail = cases[k].req;
        bool is_post = !strncmp(tail, "%s", 2); /* "%s": after post[] */
        snprintf(req, sizeof req, "%s%s", is_post ? post : "",
                 is_post ? tail + 2 : tail);
        bool closed = false;
        double secs = 0;
        raw_exchange(d, req, buf, sizeof buf, &closed, &secs);
        bool ok = !strncmp(buf, cases[k].status, strlen(cases[k].status)) &&
                  (!cases[k].type || strstr(buf, cases[k].type)) && closed &&
                  secs < 2.0;
        STEP(f, (int)k, ok, "case %zu: %.60s... -> %.120s (closed %d after "
             "%.2f s)", k, req, buf, closed, secs);
    }
    struct hresp r;
    hc_get(d, "/livez", &r);
    STEP(f, 8, r.status == 200, "livez afterwards: %ld", r.status);
    hc_clear(&r);
    finish(d, "framing", f, t0);
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    make_slow();
    scenario_framing();
    scenario_body_memory();
    scenario_drip();
    if (calibrate() == 0) {
        scenario_deadline_across_steps();
        scenario_queue_timer();
        scenario_worker_kept();
        scenario_client_gone();
        scenario_drain_bounded();
    }
    free(slow_af);
    free(slow_rec);
    free(slow_body);
    printf("test_http_hostile: %.1f s\n", h_now() - t0);
    return check_summary("test_http_hostile");
}
