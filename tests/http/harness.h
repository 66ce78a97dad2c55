/*
 * harness.h - what the HTTP integration tests (tests/http/test_*.c) share:
 * a real cfacsd as a child process, a libcurl client, raw sockets, JSON
 * and airfoil helpers, and the recording of every response for
 * tests/openapi/validate.mjs (style.md rule 15).
 *
 * Daemon (harness.c): hd_start() makes a fresh mkdtemp folder with its own
 * database and log, starts $CFACS_BUILD/cfacsd (default build/) with
 * --listen 127.0.0.1:0 and the given flags, and reads the bound port from
 * the one line the daemon prints on stdout. Its stderr goes to the log
 * file; hd_log_tail() prints the end of it. Every daemon started is
 * killed (SIGKILL) at exit and on a fatal signal of the test, and its
 * folder removed (set CFACS_KEEP_TMP=1 to keep the folders).
 *
 * Client (client.c): hc_do() runs one request with libcurl (CURLOPT_TIMEOUT
 * and CURLOPT_NOSIGNAL always set, so it is safe from any thread) and
 * returns status, headers (names in lower case) and body. When
 * CFACS_RECORD_DIR is set, each response is also written there as
 * <program>-<pid>-<seq>.json: {"method", "route" (the openapi.yaml path
 * template, null for unknown paths), "status", "content_type", "headers",
 * "body" (parsed JSON for JSON bodies, else a string)}.
 *
 * Data (data.c): airfoil files of tests/data/airfoils/, synthetic noisy
 * airfoils of any size, request bodies, the in-process run of a request
 * (api/run.h + api/document.h), openapi.yaml's operations, metrics
 * lines, and problem-document checks.
 *
 * Threads: hd_* and the check macros belong to the main thread; hc_* and
 * the pure helpers of data.c may be called from any thread.
 */
#ifndef CFACS_TESTS_HTTP_HARNESS_H
#define CFACS_TESTS_HTTP_HARNESS_H

#include <cJSON.h>
#include <stdbool.h>
#include <stddef.h>
#include <sys/types.h>

/* STEP(fails, bit, cond, fmt, ...): a check (tests/check.h, which the
 * test includes first) that also sets bit `bit` of `fails` when it does
 * not hold, so a scenario returns a bit-coded value naming its red
 * steps. */
#define STEP(fails, bit, cond, ...)                                            \
    do {                                                                       \
        int step_ok_ = (cond) ? 1 : 0;                                         \
        char step_detail_[512];                                                \
        h_detail(step_detail_, sizeof step_detail_, __VA_ARGS__);             \
        if (!check_record(step_ok_, __FILE__, __LINE__, #cond,                \
                          step_detail_))                                       \
            (fails) |= 1u << (bit);                                            \
    } while (0)

/* vsnprintf into buf (the message of a STEP). */
void h_detail(char *buf, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* ------------------------------------------------------------ process */

#define HD_MAX_FLAGS 40

struct hdaemon {
    pid_t pid;                 /* running child, 0 when stopped */
    int port;                  /* bound port of the running child */
    char dir[256];             /* its mkdtemp folder */
    char db[300];              /* dir/x.db */
    char log[300];             /* dir/cfacsd.log (stderr of every run) */
    char *flags[HD_MAX_FLAGS]; /* flags of the last start (owned) */
    int n_flags;               /* their count */
    int last_status;           /* exit code of the last stop; 128+sig
                                  when killed by a signal; -1 unknown */
    long long log_mark;        /* log size at the last (re)start */
};

/* Once, first thing in main(): program name (argv[0]), libcurl, exit and
 * signal cleanup. Returns 0, or -1 when the repository root (the folder
 * with openapi.yaml; the current one or $CFACS_ROOT) is not found. */
int harness_init(const char *argv0);

/* The repository root (also made the current folder), the build folder
 * ($CFACS_BUILD or "build") and the program's name (from argv[0]). */
const char *harness_root(void);
const char *harness_build(void);
const char *harness_program(void);

/* Starts a daemon with flags (NULL-terminated; NULL for none) in a new
 * folder. NULL when it does not come up (the log tail is printed). */
struct hdaemon *hd_start(const char *const *flags);

/* Starts d again on the same database and log; flags NULL keeps the
 * previous ones. d must be stopped. 0 on success. */
int hd_restart(struct hdaemon *d, const char *const *flags);

/* Sends sig and waits up to timeout_ms for the exit; past that, SIGKILL.
 * Returns the exit code (128+signal when killed), -1 on timeout. */
int hd_stop(struct hdaemon *d, int sig, int timeout_ms);

/* Sends sig without waiting. */
void hd_signal(struct hdaemon *d, int sig);

/* Waits up to timeout_ms for the child to exit: its code as in hd_stop,
 * or -1 while it still runs. */
int hd_wait(struct hdaemon *d, int timeout_ms);

/* Whether the child is still running (not exited). */
bool hd_alive(struct hdaemon *d);

/* Prints the last `lines` lines the daemon logged (this run and earlier
 * runs on the same folder) to stderr. */
void hd_log_tail(const struct hdaemon *d, int lines);

/* Whether the log since the last (re)start contains needle. */
bool hd_log_contains(const struct hdaemon *d, const char *needle);

/* Kills the child (SIGKILL) if running, removes the folder, frees d.
 * NULL-safe. */
void hd_destroy(struct hdaemon *d);

/* ------------------------------------------------------------- client */

#define HC_MAX_HEADERS 48

struct hreq {
    const char *method;       /* NULL: POST with a body, else GET */
    const char *path;         /* path and query, "/v1/jobs?limit=2" */
    const char *body;         /* NULL: no body */
    size_t len;               /* body bytes; 0: strlen(body) */
    const char *content_type; /* NULL: application/json with a body;
                                 "": no Content-Type header */
    const char *headers[8];   /* more "Name: value" lines, NULL-ended */
    bool chunked;             /* send the body chunked (no length) */
    bool expect_continue;     /* send Expect: 100-continue */
    long timeout_ms;          /* 0: 30000 */
    bool no_record;           /* not recorded (for hammering loops whose
                                 thousands of answers say nothing new) */
};

struct hheader {
    char *name;  /* lower case */
    char *value; /* trimmed */
};

struct hresp {
    long status;          /* HTTP status; 0 when no response */
    int curl_code;        /* CURLcode of the transfer */
    char error[256];      /* curl's message when curl_code != 0 */
    char *body;           /* NUL-terminated (owned; "" when empty) */
    size_t len;           /* body bytes */
    int n_headers;        /* headers of the final response */
    struct hheader h[HC_MAX_HEADERS];
    double seconds;       /* wall time of the exchange */
};

/* Runs rq against d (loopback). Returns 0 when a response arrived
 * (out->status > 0), -1 otherwise (out->error says why). out is always
 * filled and must be cleared with hc_clear. Records the response when
 * CFACS_RECORD_DIR is set. Thread-safe. */
int hc_do(const struct hdaemon *d, const struct hreq *rq, struct hresp *out);

/* Responses so far without X-Request-Id or with a Cache-Control other
 * than no-store (R-HTTP-001, R-HTTP-002: every response has both; the
 * dashboard's files, 200 and 304 on / and /assets/{name}, have no-cache
 * instead, R-WEB-003); the last one is described in last (size bytes). */
int hc_missing_common_headers(char *last, size_t size);

/* Shortcuts. */
int hc_get(const struct hdaemon *d, const char *path, struct hresp *out);
int hc_post(const struct hdaemon *d, const char *path, const char *body,
            struct hresp *out);
int hc_delete(const struct hdaemon *d, const char *path, struct hresp *out);

/* Runs the n requests at once, one thread each (released together by a
 * barrier), and waits for all; resps[k] answers reqs[k]. hc_start
 * returns at once (NULL on failure) and hc_join waits and frees. */
struct hc_batch;
struct hc_batch *hc_start(const struct hdaemon *d, const struct hreq *reqs,
                          struct hresp *resps, int n);
void hc_join(struct hc_batch *b);
void hc_parallel(const struct hdaemon *d, const struct hreq *reqs,
                 struct hresp *resps, int n);

/* Value of a response header (any case), NULL when absent. */
const char *hc_header(const struct hresp *r, const char *name);

/* The body parsed as JSON (caller deletes), NULL when it is not. */
cJSON *hc_json(const struct hresp *r);

void hc_clear(struct hresp *r);

/* Raw TCP to d: a connected socket, or -1. raw_connect_rcvbuf first sets
 * SO_RCVBUF (a slow reader: the daemon's writes back up). */
int raw_connect(const struct hdaemon *d);
int raw_connect_rcvbuf(const struct hdaemon *d, int rcvbuf);
/* Sends all of buf; 0 on success. */
int raw_send(int fd, const void *buf, size_t len);
/* Reads until the peer closes or timeout_ms passes; returns the bytes
 * read into buf (NUL-terminated, at most cap - 1), *closed whether the
 * peer closed (EOF or reset), *seconds the time waited. */
size_t raw_read(int fd, char *buf, size_t cap, int timeout_ms, bool *closed,
                double *seconds);

/* ---------------------------------------------------------------- data */

/* malloc'd printf. */
char *h_fmt(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The contents of a file (NUL-terminated, *len bytes; len may be NULL),
 * NULL when unreadable. */
char *h_read_file(const char *path, size_t *len);

/* tests/data/airfoils/<name>, NULL when unreadable. */
char *h_airfoil_file(const char *name);

/* JSON string literal of s (quoted and escaped), malloc'd. */
char *h_json_string(const char *s);

/* {"airfoil":{"text":<file text>}[,"recipe":<recipe>]} for /v1/smooth;
 * recipe is JSON text or NULL (left out). */
char *h_body_text(const char *file_text, const char *recipe);

/* A synthetic NACA 00xx (12 %) airfoil object {"upper":[...],"lower":[...]}
 * with n cosine-spaced points per surface and uniform noise of
 * +-amplitude (chords) on the inner points, from seed (deterministic). */
char *h_synthetic_airfoil(int n, double amplitude, unsigned seed);

/* The result document the daemon would answer for a /v1/smooth body,
 * made in-process by api/ (request_smooth_parse, run_recipe,
 * document_write); NULL on any error (message in err, at least 256
 * bytes). */
char *h_inproc_smooth(const char *body, char *err);

/* A copy of a result document with every "elapsed_ms" value (the only
 * timing in it) replaced by 0, so runs compare as text. */
char *h_masked(const char *doc);

/* Monotonic seconds; sleeping in ms. */
double h_now(void);
void h_sleep_ms(int ms);

/* openapi.yaml's operations, read line by line: paths at indent 2 under
 * "paths:", HTTP methods at indent 4 (upper-cased). */
struct oa_op {
    char path[128];
    char method[8];
};
/* Up to max operations into ops; the count, -1 when unreadable. */
int oa_read(const char *file, struct oa_op *ops, int max);

/* The openapi.yaml path template that path (query ignored) matches,
 * NULL when none. Thread-safe (reads the repository's file once). */
const char *oa_route(const char *path);

/* The methods openapi.yaml lists for template, e.g. "GET,POST,OPTIONS"
 * (its order), into buf; false when the path is unknown. */
bool oa_methods(const char *template_path, char *buf, size_t size);

/* The value of the metric line whose series (name and labels, exactly
 * as written) is series; NAN when absent. */
double h_metric(const char *text, const char *series);

/* Checks r is a problem document of status and type urn:cfacs:problem:
 * <slug>: content type, title, status, detail, instance (== instance when
 * not NULL), request_id equal to the X-Request-Id header, Cache-Control.
 * On failure writes why (size bytes) and returns false. */
bool h_problem(const struct hresp *r, int status, const char *slug,
               const char *instance, char *why, size_t size);

/* A JSON member as a string / number / int (NULL, NAN, -1 if missing or
 * of another type). path is "a/b/c" of object members. */
const char *hj_str(const cJSON *o, const char *path);
double hj_num(const cJSON *o, const char *path);
int hj_int(const cJSON *o, const char *path);
int hj_len(const cJSON *o, const char *path); /* array size or -1 */

/* Polls GET /v1/jobs/<id> every 30 ms until the job has finished
 * (succeeded, failed or cancelled) or timeout_ms passed; returns the last
 * job document (caller deletes) or NULL when none could be read. */
cJSON *h_wait_job(const struct hdaemon *d, const char *id, int timeout_ms);

/* GET path as JSON (caller deletes; NULL when not JSON); *status the
 * HTTP status (0: no answer). */
cJSON *h_get_json(const struct hdaemon *d, const char *path, long *status);

/* One series of GET /metrics (NAN when absent or no answer). */
double h_metric_now(const struct hdaemon *d, const char *series);

/* Polls GET /metrics every 10 ms until series is at least want or
 * timeout_ms passed; returns the last value read (NAN when none was).
 * The daemon records a request's metrics in libmicrohttpd's completion
 * callback, after the response went out, so a client that has its answer
 * can still read the counters from before it; a check of a counter moved
 * by the test's own requests waits with this. */
double h_metric_wait(const struct hdaemon *d, const char *series, double want,
                     int timeout_ms);

/* An RFC 3339 UTC time with milliseconds ("2026-12-13T15:20:31.042Z") in
 * ms since the epoch; -1 when it is not one. */
long long h_time_ms(const char *s);

/* Whether header name of r is exactly want. */
bool h_header_is(const struct hresp *r, const char *name, const char *want);

/* Whether s is 32 lower-case hex digits (a generated request id). */
bool h_is_hex32(const char *s);

/* Whether two comma/space-separated method lists hold the same methods. */
bool h_same_methods(const char *a, const char *b);

/* Whether r's problem document has an errors[] member with pointer (and
 * a message). */
bool h_has_error_pointer(const struct hresp *r, const char *pointer);

/* tpl ("/v1/jobs/{id}/variants/{k}") with {id} = id and {k} = 0. */
void h_concrete_path(const char *tpl, const char *id, char *out,
                     size_t size);

/* POST /v1/jobs with body (and an Idempotency-Key when key is not NULL);
 * the new job's id into id (64 bytes; "" unless 202). Returns the
 * status. */
long h_post_job(const struct hdaemon *d, const char *body, const char *key,
                char *id);

/* Sanitizer reports (AddressSanitizer, LeakSanitizer, ThreadSanitizer,
 * UBSan "runtime error") in the daemon's whole log; each one is
 * printed. */
int hd_sanitizer_reports(const struct hdaemon *d);

/* Whether j's state is an end state. */
bool h_job_finished(const cJSON *job);

#endif /* CFACS_TESTS_HTTP_HARNESS_H */
