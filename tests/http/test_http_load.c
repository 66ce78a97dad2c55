/*
 * test_http_load.c - the daemon under load and abuse: a full work queue
 * answers 503 overloaded at once (while the admitted requests finish
 * 200, none lost or hung), a small --deadline-ms gives 503
 * deadline-exceeded, SIGTERM drains (in-flight requests finish 200,
 * /readyz says draining, new work gets 503 unavailable, exit 0; also for
 * a client that reads its answer slowly), repeated SIGTERMs on an idle
 * daemon and on one that is being asked for /metrics exit 0, a client
 * that sends half a request is dropped after --connection-timeout, and
 * garbage on a raw socket does not hurt.
 *
 * Slow requests: a synthetic 8000-point noisy airfoil with full-chord
 * upper and lower steps (a few hundred ms each). Queue and drain
 * scenarios run with --workers 1 and 2. Scenarios return bit-coded
 * failures (bit k = step k); comments cite the x-req ids of
 * openapi.yaml.
 */
#include "../check.h"
#include "tests/http/rounds.h"

#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <stdatomic.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#define DRAIN_MS "120000"   /* --drain-timeout-ms, --deadline-ms: drains */
#define DRAIN_WAIT_MS 150000 /* how long a drain test waits for the exit */
static char *slow_body;   /* /v1/smooth body that takes slow_s */
static double slow_s;     /* its time alone on an idle daemon */
static char *slow_doc;    /* its masked answer */
static char why[300];

static const char small_body[] =
    "{\"airfoil\":{\"upper\":[[0,0],[0.25,0.05],[0.5,0.06],[0.75,0.04],"
    "[1,0.001]],\"lower\":[[0,0],[0.25,-0.04],[0.5,-0.05],[0.75,-0.03],"
    "[1,-0.001]]},\"recipe\":{\"steps\":[{\"surface\":\"upper\","
    "\"epsilon\":0.01}]}}";

/* A 503 problem of slug with an integer Retry-After (R-HTTP-007). */
static bool
prob503(const struct hresp *r, const char *slug)
{
    if (!h_problem(r, 503, slug, NULL, why, sizeof why))
        return false;
    const char *ra = hc_header(r, "retry-after");
    if (!ra || !*ra || strspn(ra, "0123456789") != strlen(ra)) {
        snprintf(why, sizeof why, "Retry-After %s", ra ? ra : "(none)");
        return false;
    }
    return true;
}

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
    if (hd_alive(d)) {
        int rc = hd_stop(d, SIGTERM, 30000);
        CHECK(rc == 0, "%s: SIGTERM exit status %d", name, rc);
    }
    CHECK(hd_sanitizer_reports(d) == 0, "%s: sanitizer reports", name);
    hd_destroy(d);
}

/* Measures the slow request on an idle daemon (and keeps its answer). */
static int
calibrate(void)
{
    const char *flags[] = {"--workers", "1", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return -1;
    struct hresp r;
    hc_post(d, "/v1/smooth", slow_body, &r);
    slow_s = r.seconds;
    if (r.status == 200)
        slow_doc = h_masked(r.body);
    CHECK(r.status == 200, "the slow request alone: %ld %s", r.status,
          r.error);
    printf("test_http_load: one slow request takes %.3f s\n", slow_s);
    hc_clear(&r);
    finish(d, "calibrate", 0, h_now());
    return slow_doc ? 0 : -1;
}

/* R-HTTP-007, overloaded: --queue-max 1, many slow requests at once. */
static unsigned
scenario_queue_full(int workers)
{
    unsigned f = 0;
    char wb[8];
    snprintf(wb, sizeof wb, "%d", workers);
    const char *flags[] = {"--workers", wb, "--queue-max", "1", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    static const char series[] = "cfacs_rejected_total{reason=\"queue_full\"}";
    double rej0 = h_metric_now(d, series);
    enum { MAX = 16 };
    int n = 2 * workers + 3;
    struct hreq rq[MAX];
    struct hresp rs[MAX];
    for (int k = 0; k < n; k++)
        rq[k] = (struct hreq){.path = "/v1/smooth", .body = slow_body,
                              .timeout_ms = 60000};
    hc_parallel(d, rq, rs, n);
    int ok = 0, busy = 0, other = 0, same = 0;
    double max503 = 0, min200 = 1e9;
    for (int k = 0; k < n; k++) {
        if (rs[k].status == 200) {
            ok++;
            min200 = fmin(min200, rs[k].seconds);
            char *m = h_masked(rs[k].body);
            same += !strcmp(m, slow_doc);
            free(m);
        } else if (prob503(&rs[k], "overloaded")) {
            busy++;
            max503 = fmax(max503, rs[k].seconds);
        } else {
            other++;
            fprintf(stderr, "  request %d: %ld %s %s\n", k, rs[k].status,
                    rs[k].error, why);
        }
        hc_clear(&rs[k]);
    }
    STEP(f, 0, other == 0 && ok + busy == n,
         "%d requests: %d 200, %d 503 overloaded, %d other (lost or hung)",
         n, ok, busy, other);
    STEP(f, 1, ok >= workers + 1 && busy >= 1,
         "%d admitted (want >= %d running + 1 queued), %d refused", ok,
         workers + 1, busy);
    STEP(f, 2, busy == 0 || max503 < 0.5 * fmax(slow_s, min200),
         "the slowest 503 took %.3f s; one smoothing takes %.3f s", max503,
         slow_s);
    STEP(f, 3, same == ok, "%d of %d answers equal the idle run", same, ok);
    double rej1 = h_metric_now(d, series);
    STEP(f, 4, rej1 - (isnan(rej0) ? 0 : rej0) == busy,
         "cfacs_rejected_total queue_full %g -> %g for %d refusals", rej0,
         rej1, busy);
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 5, r.status == 200, "afterwards a request is served: %ld",
         r.status);
    hc_clear(&r);
    char name[32];
    snprintf(name, sizeof name, "queue_full (workers %d)", workers);
    finish(d, name, f, t0);
    return f;
}

/* R-HTTP-007, deadline-exceeded: --deadline-ms 100 against requests that
 * run longer, or wait longer for the worker. */
static unsigned
scenario_deadline(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--deadline-ms", "100", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    static const char series[] = "cfacs_rejected_total{reason=\"deadline\"}";
    double rej0 = h_metric_now(d, series);
    struct hresp r;
    hc_post(d, "/v1/smooth", slow_body, &r);
    STEP(f, 0, prob503(&r, "deadline-exceeded"), "a long run: %s", why);
    STEP(f, 1, r.seconds < slow_s + 1.0,
         "answered after %.3f s (the run alone takes %.3f s)", r.seconds,
         slow_s);
    hc_clear(&r);
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 2, r.status == 200, "a short run: %ld %.200s", r.status, r.body);
    hc_clear(&r);
    struct hreq rq[3];
    struct hresp rs[3];
    for (int k = 0; k < 3; k++)
        rq[k] = (struct hreq){.path = "/v1/smooth", .body = slow_body};
    hc_parallel(d, rq, rs, 3);
    int dl = 0;
    for (int k = 0; k < 3; k++) {
        dl += prob503(&rs[k], "deadline-exceeded");
        hc_clear(&rs[k]);
    }
    STEP(f, 3, dl == 3, "%d of 3 concurrent long runs: deadline-exceeded",
         dl);
    double rej1 = h_metric_now(d, series);
    STEP(f, 4, rej1 >= (isnan(rej0) ? 0 : rej0) + 1,
         "cfacs_rejected_total deadline %g -> %g (requests that waited)",
         rej0, rej1);
    finish(d, "deadline", f, t0);
    return f;
}

/* R-HEALTH-001, R-HEALTH-003, R-HTTP-007 unavailable: SIGTERM while slow
 * requests run. */
static unsigned
scenario_drain(int workers)
{
    unsigned f = 0;
    char wb[8];
    snprintf(wb, sizeof wb, "%d", workers);
    /* generous drain and request deadlines: on a starved machine five
     * slow requests in a row can take longer than the 30 s defaults */
    const char *flags[] = {"--workers", wb, "--drain-timeout-ms", DRAIN_MS,
                           "--deadline-ms", DRAIN_MS, NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    enum { N = 5 };
    struct hreq rq[N];
    struct hresp rs[N];
    for (int k = 0; k < N; k++)
        rq[k] = (struct hreq){.path = "/v1/smooth", .body = slow_body,
                              .timeout_ms = 120000};
    struct hc_batch *b = hc_start(d, rq, rs, N);
    /* every request admitted (running or queued) before the SIGTERM: a
     * request still sending its body then is new work, refused */
    double end = h_now() + 20;
    double busy = 0, queued = 0;
    while (h_now() < end) {
        struct hresp m;
        hc_get(d, "/metrics", &m);
        busy = h_metric(m.body, "cfacs_workers_busy");
        queued = h_metric(m.body, "cfacs_queue_depth");
        hc_clear(&m);
        if (busy == workers && busy + queued >= N)
            break;
        h_sleep_ms(5);
    }
    STEP(f, 0, busy == workers && busy + queued >= N,
         "%g workers busy and %g queued before the SIGTERM", busy, queued);
    hd_signal(d, SIGTERM);
    long ready = 0;
    cJSON *j = NULL;
    end = h_now() + 5;
    do {
        cJSON_Delete(j);
        j = h_get_json(d, "/readyz", &ready);
    } while (ready == 200 && h_now() < end);
    STEP(f, 1, ready == 503 && !strcmp(h_sv(hj_str(j, "status")), "draining"),
         "readyz while draining: %ld %s", ready, h_sv(hj_str(j, "status")));
    cJSON_Delete(j);
    struct hresp r;
    hc_post(d, "/v1/smooth", small_body, &r);
    STEP(f, 2, prob503(&r, "unavailable"), "a new POST /v1/smooth: %s", why);
    hc_clear(&r);
    hc_post(d, "/v1/jobs", small_body, &r);
    STEP(f, 3, prob503(&r, "unavailable"), "a new POST /v1/jobs: %s", why);
    hc_clear(&r);
    j = h_get_json(d, "/livez", &ready);
    STEP(f, 4, ready == 200, "livez while draining: %ld", ready);
    cJSON_Delete(j);
    hc_join(b);
    int ok = 0, same = 0;
    for (int k = 0; k < N; k++) {
        ok += rs[k].status == 200;
        char *m = h_masked(rs[k].body);
        same += !strcmp(m, slow_doc);
        free(m);
        if (rs[k].status != 200)
            fprintf(stderr, "  in-flight %d: %ld %s %.200s\n", k,
                    rs[k].status, rs[k].error, rs[k].body);
        hc_clear(&rs[k]);
    }
    STEP(f, 5, ok == N && same == N,
         "%d of %d in-flight requests finished 200 (%d equal)", ok, N, same);
    int rc = hd_wait(d, DRAIN_WAIT_MS);
    STEP(f, 6, rc == 0 && hd_log_contains(d, "requests=done"),
         "exit status %d after the drain", rc);
    char name[32];
    snprintf(name, sizeof name, "drain (workers %d)", workers);
    finish(d, name, f, t0);
    return f;
}

/* The status and whether the body is complete (Content-Length bytes) of
 * a raw HTTP/1.1 response in buf. */
static long
raw_response(const char *buf, size_t len, bool *complete, size_t *want)
{
    *complete = false;
    *want = 0;
    long status = 0;
    if (sscanf(buf, "HTTP/1.1 %ld", &status) != 1)
        return 0;
    const char *end = strstr(buf, "\r\n\r\n");
    const char *cl = strstr(buf, "\r\nContent-Length:");
    if (!cl)
        cl = strstr(buf, "\r\ncontent-length:");
    if (end && cl && cl < end) {
        *want = strtoul(cl + 17, NULL, 10);
        *complete = len - (size_t)(end + 4 - buf) == *want;
    }
    return status;
}

/* SIGTERM while a slow reader's request runs: the drain must not close
 * the connection before the answer is delivered (R-HEALTH-003 drain). */
static unsigned
scenario_drain_slow_reader(void)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--drain-timeout-ms", DRAIN_MS,
                           "--deadline-ms", DRAIN_MS, NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    int fd = raw_connect_rcvbuf(d, 4096);
    char head[256];
    snprintf(head, sizeof head, "POST /v1/smooth HTTP/1.1\r\nHost: "
             "127.0.0.1\r\nContent-Type: application/json\r\n"
             "Content-Length: %zu\r\nConnection: close\r\n\r\n",
             strlen(slow_body));
    STEP(f, 0, fd >= 0 && raw_send(fd, head, strlen(head)) == 0 &&
                   raw_send(fd, slow_body, strlen(slow_body)) == 0,
         "send the slow request");
    double end = h_now() + 20;
    while (h_now() < end &&
           !(h_metric_now(d, "cfacs_requests_running") >= 1))
        h_sleep_ms(5);
    hd_signal(d, SIGTERM);
    /* do not read until the smoothing is surely over */
    int early = hd_wait(d, (int)(slow_s * 3000) + 1000);
    size_t cap = (size_t)16 << 20;
    char *buf = malloc(cap);
    bool closed = false, complete = false;
    double secs = 0;
    size_t got = fd >= 0 ? raw_read(fd, buf, cap, 20000, &closed, &secs) : 0;
    size_t want = 0;
    long st = raw_response(buf, got, &complete, &want);
    STEP(f, 1, st == 200 && complete,
         "the slow reader got status %ld and %zu bytes of a %zu-byte body "
         "(the daemon had %s before the client read)", st, got, want,
         early == -1 ? "not exited" : "exited");
    int rc = hd_wait(d, DRAIN_WAIT_MS);
    STEP(f, 2, rc == 0, "exit status %d", rc);
    free(buf);
    if (fd >= 0)
        close(fd);
    finish(d, "drain_slow_reader", f, t0);
    return f;
}

/* SIGTERM on an idle daemon whose janitor ticks often (--lease-ms 100):
 * every stop must exit 0, promptly (no crash or hang in the shutdown). */
static unsigned
scenario_quick_stops(int rounds)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", "--lease-ms", "100", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    int bad = 0, last = 0;
    for (int k = 0; k < rounds; k++) {
        if (k > 0 && hd_restart(d, NULL) != 0) {
            bad++;
            break;
        }
        h_sleep_ms(20 + 5 * (k % 8));
        int rc = hd_stop(d, SIGTERM, 10000);
        if (rc != 0) {
            bad++;
            last = rc;
            fprintf(stderr, "  stop %d: exit %d%s\n", k, rc,
                    rc == -1 ? " (hung: killed)" : "");
        }
    }
    STEP(f, 0, bad == 0,
         "%d of %d SIGTERM stops failed (last exit %d: 139 = SIGSEGV, "
         "-1 = hang)", bad, rounds, last);
    finish(d, "quick_stops", f, t0);
    return f;
}

struct hammer {
    const struct hdaemon *d;
    atomic_bool stop;
    atomic_int answers;
};

static void *
hammer_main(void *arg)
{
    struct hammer *h = arg;
    while (!atomic_load(&h->stop)) {
        struct hresp r;
        if (hc_do(h->d, &(struct hreq){.path = "/metrics", .timeout_ms = 2000,
                                       .no_record = true},
                  &r) == 0)
            atomic_fetch_add(&h->answers, 1);
        hc_clear(&r);
    }
    return NULL;
}

/* SIGTERM while clients keep asking for /metrics: the shutdown must not
 * serve a request with the worker pool already destroyed. */
static unsigned
scenario_stop_under_requests(int rounds)
{
    unsigned f = 0;
    const char *flags[] = {"--workers", "1", NULL};
    struct hdaemon *d = start(flags);
    if (!d)
        return 1;
    double t0 = h_now();
    int bad = 0, last = 0, answers = 0;
    for (int k = 0; k < rounds; k++) {
        if (k > 0 && hd_restart(d, NULL) != 0) {
            bad++;
            break;
        }
        struct hammer h = {d, false, 0};
        pthread_t t[4];
        for (int i = 0; i < 4; i++)
            pthread_create(&t[i], NULL, hammer_main, &h);
        h_sleep_ms(60);
        int rc = hd_stop(d, SIGTERM, 10000);
        atomic_store(&h.stop, true);
        for (int i = 0; i < 4; i++)
            pthread_join(t[i], NULL);
        answers += atomic_load(&h.answers);
        if (rc != 0) {
            bad++;
            last = rc;
            fprintf(stderr, "  stop %d under requests: exit %d\n", k, rc);
        }
    }
    STEP(f, 0, bad == 0 && answers > rounds,
         "%d of %d stops under requests failed (last exit %d; %d answers)",
         bad, rounds, last, answers);
    finish(d, "stop_under_requests", f, t0);
    return f;
}

/* Waits for both sockets to be closed by the daemon; close times. */
static void
wait_closed(const int *fd, int n, double t0, double *closed_at, int limit_s)
{
    for (int k = 0; k < n; k++)
        closed_at[k] = -1;
    double end = t0 + limit_s;
    for (;;) {
        struct pollfd p[4];
        int m = 0;
        for (int k = 0; k < n; k++)
            if (closed_at[k] < 0)
                p[m++] = (struct pollfd){fd[k], POLLIN, 0};
        int left = (int)((end - h_now()) * 1000);
        if (m == 0 || left <= 0 || poll(p, (nfds_t)m, left) <= 0)
            return;
        for (int k = 0; k < n; k++) {
            if (closed_at[k] >= 0)
                continue;
            char buf[4096];
            struct pollfd q = {fd[k], POLLIN, 0};
            if (poll(&q, 1, 0) == 1 && recv(fd[k], buf, sizeof buf, 0) <= 0)
                closed_at[k] = h_now() - t0;
        }
    }
}

/* Slowloris: half a request; the daemon drops it after
 * --connection-timeout (1 s) and serves others meanwhile. */
static unsigned
scenario_slowloris(struct hdaemon *d)
{
    unsigned f = 0;
    static const char *const halves[2] = {
        "POST /v1/smooth HTTP/1.1\r\nHost: 127.0.0.1\r\n"
        "Content-Type: application/json\r\nContent-Length: 100\r\n\r\n"
        "{\"airfoil\"",
        "GET /livez HT"};
    int fd[2];
    double t0 = h_now();
    for (int k = 0; k < 2; k++) {
        fd[k] = raw_connect(d);
        STEP(f, 0, fd[k] >= 0 && raw_send(fd[k], halves[k],
                                          strlen(halves[k])) == 0,
             "connect and send half request %d", k);
    }
    struct hresp r;
    hc_get(d, "/livez", &r);
    STEP(f, 1, r.status == 200, "livez while the slow clients hang: %ld",
         r.status);
    hc_clear(&r);
    double closed[2];
    wait_closed(fd, 2, t0, closed, 8);
    for (int k = 0; k < 2; k++) {
        STEP(f, 2, closed[k] >= 0.5 && closed[k] < 5.0,
             "half request %d dropped after %.2f s (timeout 1 s)", k,
             closed[k]);
        if (fd[k] >= 0)
            close(fd[k]);
    }
    return f;
}

/* Garbage on raw sockets: refused or dropped, the daemon lives on. */
static unsigned
scenario_garbage(struct hdaemon *d)
{
    unsigned f = 0;
    size_t n = 8192;
    char *junk = malloc(n + 300);
    unsigned s = 12345;
    for (size_t k = 0; k < n; k++) {
        s = s * 1103515245u + 12345u;
        junk[k] = (char)(s >> 16);
    }
    memcpy(junk + n - 4, "\r\n\r\n", 4);
    char *longhdr = malloc(200000);
    int hl = snprintf(longhdr, 200000, "GET /livez HTTP/1.1\r\nX-Long: ");
    memset(longhdr + hl, 'x', 150000);
    memcpy(longhdr + hl + 150000, "\r\n\r\n", 5);
    struct {
        const char *what;
        const char *data;
        size_t len;
    } cases[] = {
        {"random bytes", junk, n},
        {"bad request line", "HELLO WORLD\r\n\r\n", 0},
        {"NUL in the request line", "GET /li\0vez HTTP/1.1\r\n\r\n", 24},
        {"bad version", "GET /livez HTTP/9.9\r\nHost: x\r\n\r\n", 0},
        {"150 KB header", longhdr, 0},
        {"bad chunk size", "POST /v1/smooth HTTP/1.1\r\nHost: x\r\n"
                           "Content-Type: application/json\r\n"
                           "Transfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n"
                           "0\r\n\r\n", 0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        int fd = raw_connect(d);
        size_t len = cases[k].len ? cases[k].len : strlen(cases[k].data);
        bool sent = fd >= 0 && raw_send(fd, cases[k].data, len) == 0;
        char buf[2048];
        bool closed = false;
        double secs = 0;
        if (fd >= 0)
            raw_read(fd, buf, sizeof buf, 6000, &closed, &secs);
        bool refused = !strncmp(buf, "HTTP/1.1 4", 10) ||
                       !strncmp(buf, "HTTP/1.0 4", 10);
        STEP(f, 0, fd >= 0 && (refused || closed) && secs < 5.0,
             "%s (sent %d): answer '%.40s', closed %d after %.2f s",
             cases[k].what, sent, buf, closed, secs);
        if (fd >= 0)
            close(fd);
        struct hresp r;
        hc_get(d, "/livez", &r);
        STEP(f, 1, r.status == 200 && hd_alive(d),
             "after %s: livez %ld, alive %d", cases[k].what, r.status,
             hd_alive(d));
        hc_clear(&r);
    }
    free(junk);
    free(longhdr);
    return f;
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    double t0 = h_now();
    char *af = h_synthetic_airfoil(8000, 1e-5, 3);
    /* knot reduction off: about half a second of real work per request
     * on the 8000-point section (with it, this noise-free data's jump
     * bounds at rounding level take the interior-point stage, seconds) */
    slow_body = h_fmt("{\"airfoil\":%s,\"recipe\":{\"steps\":[{\"surface\":"
                      "\"upper\",\"epsilon\":0.01,\"knot_reduction\":\"off\"},"
                      "{\"surface\":\"lower\",\"epsilon\":0.01,"
                      "\"knot_reduction\":\"off\"}]}}", af);
    free(af);
    if (calibrate() != 0)
        return check_summary("test_http_load");
    for (int w = 1; w <= 2; w++)
        scenario_queue_full(w);
    scenario_deadline();
    for (int w = 1; w <= 2; w++)
        scenario_drain(w);
    scenario_drain_slow_reader();
    scenario_quick_stops(40);
    scenario_stop_under_requests(12);
    const char *flags[] = {"--workers", "1", "--connection-timeout", "1",
                           NULL};
    struct hdaemon *d = start(flags);
    if (d) {
        double t1 = h_now();
        unsigned fails = scenario_slowloris(d);
        fails |= scenario_garbage(d) << 4;
        finish(d, "slowloris+garbage", fails, t1);
    }
    free(slow_body);
    free(slow_doc);
    printf("test_http_load: %.1f s\n", h_now() - t0);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0, "%d responses without X-Request-Id or "
          "Cache-Control: no-store; last: %s", missing, last);
    return check_summary("test_http_load");
}
