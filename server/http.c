/*
 * http.c - libmicrohttpd used per its contract (style.md rule 10).
 *
 * The access handler is called first with the headers (we make the
 * request state, match the route and answer at once when the answer is
 * already known: 421 for a Host the daemon does not serve, 404, 405,
 * 401/403 from the token and the route's scopes, 415, and 413 for a
 * Content-Length above the limit, before any body byte is read), then once per body chunk (kept up
 * to the limit; a chunked body past it is discarded, then answered 413
 * when it ends, or cut off by closing the connection once it passes
 * DISCARD_FACTOR times the limit: libmicrohttpd 0.9.75 refuses to queue
 * an answer while a request body is still arriving),
 * and last with no data: the route runs. Work that smooths is deferred to
 * the pool: the connection is suspended first, then the task queued, and
 * the worker resumes it when the reply is filled; libmicrohttpd then
 * calls the handler again and the reply is queued. The completion
 * callback logs the request, records its metrics and frees its state on
 * every path.
 */
#include "server/http.h"

#include "server/routes.h"

#include <arpa/inet.h>
#include <ctype.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

/* A chunked body may run this many times past the limit (discarded)
 * before the connection is dropped without an answer. */
#define DISCARD_FACTOR 4

static const char problem_type[] = "application/problem+json";

void
reply_owned(struct request *rq, int status, const char *content_type,
            char *body, size_t len)
{
    free(rq->reply.body);
    rq->reply.status = status;
    rq->reply.content_type = content_type;
    rq->reply.body = body;
    rq->reply.len = len;
    rq->phase = PHASE_DONE;
}

void
reply_copy(struct request *rq, int status, const char *content_type,
           const char *body, size_t len)
{
    char *copy = malloc(len + 1);
    if (!copy) {
        reply_owned(rq, 503, "text/plain", NULL, 0);
        rq->reply.retry_after = 1;
        return;
    }
    memcpy(copy, body, len);
    copy[len] = '\0';
    reply_owned(rq, status, content_type, copy, len);
}

void
reply_problem(struct request *rq, enum problem_kind kind,
              const struct recipe_errors *errors, const char *fmt, ...)
{
    char detail[512];
    detail[0] = '\0';
    if (fmt) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(detail, sizeof detail, fmt, ap);
        va_end(ap);
    }
    char *doc = NULL;
    size_t len = 0;
    struct cf_error err;
    cf_error_init(&err);
    int status = problem_status(kind);
    if (problem_write(kind, fmt ? detail : NULL, rq->url, rq->request_id,
                      errors, &doc, &len, &err) != CF_OK) {
        static const char oom[] =
            "{\"type\":\"urn:cfacs:problem:out-of-memory\",\"title\":"
            "\"Out of memory\",\"status\":503}";
        reply_copy(rq, 503, problem_type, oom, sizeof oom - 1);
        rq->reply.retry_after = 1;
        return;
    }
    reply_owned(rq, status, problem_type, doc, len);
    if (status == 503)
        rq->reply.retry_after = 1;
}

const char *
http_header(const struct request *rq, const char *name)
{
    return MHD_lookup_connection_value(rq->conn, MHD_HEADER_KIND, name);
}

const char *
http_query(const struct request *rq, const char *name)
{
    return MHD_lookup_connection_value(rq->conn, MHD_GET_ARGUMENT_KIND,
                                       name);
}

/* The end of a deferred request on the pool's side: the reply is
 * filled, rq goes back to libmicrohttpd. */
static void
finish_deferred(struct request *rq)
{
    struct server *srv = rq->srv;
    if (rq->phase != PHASE_DONE)
        reply_problem(rq, PROBLEM_INTERNAL, NULL, "no reply was made");
    atomic_fetch_sub(&srv->inflight, 1);
    /* last touch of rq: after this libmicrohttpd may complete and free it */
    MHD_resume_connection(rq->conn);
}

static struct request *
request_of_task(struct pool_task *t)
{
    return (struct request *)(void *)((char *)t -
                                      offsetof(struct request, task));
}

static void
reply_expired(struct request *rq)
{
    metrics_reject(&rq->srv->metrics, METRICS_REJECT_DEADLINE);
    reply_problem(rq, PROBLEM_DEADLINE_EXCEEDED, NULL,
                  "the request waited %d ms for a worker (--deadline-ms)",
                  rq->srv->cfg.deadline_ms);
}

/* The pool's timer: rq's deadline passed while it was queued. */
static void
expire_deferred(struct pool_task *t)
{
    struct request *rq = request_of_task(t);
    reply_expired(rq);
    finish_deferred(rq);
}

/* The worker side of a deferred request. */
static void
run_deferred(struct pool_task *t)
{
    struct request *rq = request_of_task(t);
    if (server_now_ms() >= rq->deadline_ms) {
        reply_expired(rq);
    } else if (http_client_gone(rq)) {
        metrics_reject(&rq->srv->metrics, METRICS_REJECT_CLIENT_GONE);
        reply_problem(rq, PROBLEM_UNAVAILABLE, NULL,
                      "the client closed the connection before the work "
                      "began");
    } else {
        rq->work(rq);
    }
    finish_deferred(rq);
}

bool
http_client_gone(const struct request *rq)
{
    const union MHD_ConnectionInfo *ci = MHD_get_connection_info(
        rq->conn, MHD_CONNECTION_INFO_CONNECTION_FD);
    if (!ci)
        return false;
    char c;
    ssize_t n = recv(ci->connect_fd, &c, 1, MSG_PEEK | MSG_DONTWAIT);
    if (n == 0)
        return true; /* orderly shutdown by the peer */
    return n < 0 && (errno == ECONNRESET || errno == EPIPE ||
                     errno == ENOTCONN || errno == ETIMEDOUT);
}

bool
http_defer(struct request *rq, request_work_fn work)
{
    struct server *srv = rq->srv;
    enum cf_status st = pool_reserve(srv->pool);
    if (st != CF_OK) {
        bool full = st == CF_ELIMIT;
        metrics_reject(&srv->metrics, full ? METRICS_REJECT_QUEUE_FULL
                                           : METRICS_REJECT_DRAINING);
        if (full)
            reply_problem(rq, PROBLEM_OVERLOADED, NULL,
                          "all %d workers are busy and %d requests wait",
                          srv->cfg.workers, srv->cfg.queue_max);
        else
            reply_problem(rq, PROBLEM_UNAVAILABLE, NULL,
                          "the daemon is shutting down");
        return false;
    }
    rq->work = work;
    rq->deadline_ms = rq->start_ns / 1000000 + srv->cfg.deadline_ms;
    rq->task.run = run_deferred;
    rq->task.expire = expire_deferred;
    rq->task.deadline_ms = rq->deadline_ms;
    rq->phase = PHASE_QUEUED;
    atomic_fetch_add(&srv->inflight, 1);
    MHD_suspend_connection(rq->conn);
    pool_submit_reserved(srv->pool, &rq->task);
    return true; /* rq is the worker's now: not one more touch */
}

/* X-Request-Id: the client's when it is 1-64 of [A-Za-z0-9._-]. */
static void
set_request_id(struct request *rq)
{
    const char *given = http_header(rq, "X-Request-Id");
    size_t n = given ? strlen(given) : 0;
    bool ok = n >= 1 && n < REQUEST_ID_SIZE;
    for (size_t k = 0; ok && k < n; k++)
        ok = isalnum((unsigned char)given[k]) || given[k] == '.' ||
             given[k] == '_' || given[k] == '-';
    if (ok)
        memcpy(rq->request_id, given, n + 1);
    else
        server_random_hex(rq->request_id);
}

static bool
is_json_type(const char *ct)
{
    if (!ct)
        return false;
    while (*ct == ' ')
        ct++;
    static const char want[] = "application/json";
    if (strncasecmp(ct, want, sizeof want - 1) != 0)
        return false;
    char c = ct[sizeof want - 1];
    return c == '\0' || c == ';' || c == ' ';
}

/* Authentication and scope of a routed request (not OPTIONS): fills
 * rq->who, or answers 401 / 403 with a Bearer challenge (RFC 6750). */
static void
check_auth(struct request *rq)
{
    struct server *srv = rq->srv;
    unsigned need = routes_need(rq->route, rq->method);
    if (!srv->auth || need == AUTH_OPEN)
        return;
    enum auth_result r = auth_check(srv->auth,
                                    http_header(rq, "Authorization"), need,
                                    &rq->who);
    struct reply *re = &rq->reply;
    if (r == AUTH_MISSING || r == AUTH_INVALID) {
        reply_problem(rq, PROBLEM_UNAUTHORIZED, NULL, "%s",
                      r == AUTH_MISSING
                          ? "this route needs an Authorization: Bearer token"
                          : "the bearer token is not valid");
        snprintf(re->www_auth, sizeof re->www_auth, "Bearer realm=\"cfacs\"%s",
                 r == AUTH_INVALID ? ", error=\"invalid_token\"" : "");
    } else if (r == AUTH_FORBIDDEN) {
        char names[96];
        auth_scope_names(need, names, sizeof names);
        reply_problem(rq, PROBLEM_FORBIDDEN, NULL,
                      "principal %s lacks the scope %s", rq->who.principal,
                      names);
        snprintf(re->www_auth, sizeof re->www_auth,
                 "Bearer realm=\"cfacs\", error=\"insufficient_scope\", "
                 "scope=\"%s\"", names);
    }
}

/* Takes n more bytes of --body-memory for rq; false (nothing taken) when
 * the bodies in flight would pass it. */
static bool
reserve_body(struct request *rq, size_t n)
{
    struct server *srv = rq->srv;
    long long now = atomic_fetch_add(&srv->body_bytes, (long long)n) +
                    (long long)n;
    if (now > (long long)srv->cfg.body_memory) {
        atomic_fetch_sub(&srv->body_bytes, (long long)n);
        return false;
    }
    rq->reserved += n;
    return true;
}

/* 503 at header time: the bodies in flight hold --body-memory. */
static void
refuse_body_memory(struct request *rq)
{
    metrics_reject(&rq->srv->metrics, METRICS_REJECT_BODY_MEMORY);
    reply_problem(rq, PROBLEM_OVERLOADED, NULL,
                  "request bodies in flight hold the daemon's body memory "
                  "(%zu bytes, --body-memory)", rq->srv->cfg.body_memory);
    rq->reply.retry_after = 1;
    rq->close_after = true;
}

/* Counts the Content-Length headers and whether they differ. */
struct cl_count {
    int n;
    const char *first;
    bool differ;
};

static enum MHD_Result
count_cl(void *cls, enum MHD_ValueKind kind, const char *key,
         const char *value)
{
    (void)kind;
    struct cl_count *c = cls;
    if (!key || strcasecmp(key, "Content-Length") != 0)
        return MHD_YES;
    if (c->n++ == 0)
        c->first = value;
    else if (!value || !c->first || strcmp(value, c->first) != 0)
        c->differ = true;
    return MHD_YES;
}

/* Framing errors of RFC 9112 that libmicrohttpd 0.9.75 lets through: an
 * HTTP/1.1 request without Host (3.2), Content-Length headers that
 * disagree or are not a plain number (6.3), a transfer coding other than
 * chunked alone (6.1: 501, instead of waiting for a body that cannot be
 * read). Each is answered at once and the connection closed. */
static bool
check_framing(struct request *rq, const char *version)
{
    if (version && !strcmp(version, "HTTP/1.1") && !http_header(rq, "Host")) {
        reply_problem(rq, PROBLEM_BAD_REQUEST, NULL,
                      "an HTTP/1.1 request needs a Host header");
    } else {
        struct cl_count c = {0, NULL, false};
        MHD_get_connection_values(rq->conn, MHD_HEADER_KIND, count_cl, &c);
        const char *te = http_header(rq, "Transfer-Encoding");
        if (c.differ) {
            reply_problem(rq, PROBLEM_BAD_REQUEST, NULL,
                          "%d Content-Length headers that differ", c.n);
        } else if (c.first && (!*c.first ||
                               strspn(c.first, "0123456789") !=
                                   strlen(c.first))) {
            reply_problem(rq, PROBLEM_BAD_REQUEST, NULL,
                          "Content-Length must be a decimal number");
        } else if (te && strcasecmp(te, "chunked") != 0) {
            reply_problem(rq, PROBLEM_NOT_IMPLEMENTED, NULL,
                          "Transfer-Encoding %.100s: only chunked is "
                          "supported", te);
        } else if (te && c.first) {
            reply_problem(rq, PROBLEM_BAD_REQUEST, NULL,
                          "both Transfer-Encoding and Content-Length");
        } else {
            return true;
        }
    }
    rq->close_after = true;
    return false;
}

/* The checks that can be answered from the headers alone. */
static void
check_headers(struct request *rq, const char *version)
{
    struct server *srv = rq->srv;
    const char *allow = NULL;
    if (!check_framing(rq, version))
        return;
    const char *host = http_header(rq, "Host");
    if (!config_is_host_allowed(&srv->cfg, host)) {
        reply_problem(rq, PROBLEM_MISDIRECTED, NULL, "this daemon does not "
                      "serve the host name %s (see --allowed-hosts)", host);
        return;
    }
    if (rq->route == ROUTE_UNKNOWN) {
        reply_problem(rq, PROBLEM_NOT_FOUND, NULL, "no route for %s",
                      rq->url);
        return;
    }
    if (!strcmp(rq->method, "OPTIONS"))
        return; /* CORS preflight: answered in the final call */
    if (!routes_is_allowed(rq->route, rq->method, &allow)) {
        reply_problem(rq, PROBLEM_METHOD_NOT_ALLOWED, NULL,
                      "%s does not take %s (allowed: %s)", rq->url,
                      rq->method, allow);
        rq->reply.allow = allow;
        return;
    }
    check_auth(rq);
    if (rq->phase == PHASE_DONE || !routes_has_body(rq->route, rq->method))
        return;
    if (!is_json_type(http_header(rq, "Content-Type"))) {
        reply_problem(rq, PROBLEM_UNSUPPORTED_MEDIA_TYPE, NULL,
                      "the body must be application/json");
        return;
    }
    const char *cl = http_header(rq, "Content-Length");
    if (cl) {
        char *end = NULL;
        unsigned long long v = strtoull(cl, &end, 10);
        if (end != cl && v > srv->cfg.body_max) {
            metrics_reject(&srv->metrics, METRICS_REJECT_BODY);
            reply_problem(rq, PROBLEM_BODY_TOO_LARGE, NULL,
                          "the body has %llu bytes; the limit is %zu", v,
                          srv->cfg.body_max);
        } else if (end != cl && v > 0) {
            rq->expect_len = (size_t)v;
            if (!reserve_body(rq, rq->expect_len + 1))
                refuse_body_memory(rq);
        }
    }
}

static struct request *
request_create(struct server *srv, struct MHD_Connection *conn,
               const char *url, const char *method)
{
    struct request *rq = calloc(1, sizeof *rq);
    if (!rq)
        return NULL;
    rq->srv = srv;
    rq->conn = conn;
    rq->url = url;
    rq->start_ns = server_now_ns();
    rq->variant = -1;
    snprintf(rq->method, sizeof rq->method, "%s",
             strlen(method) < sizeof rq->method ? method : "other");
    set_request_id(rq);
    rq->route = routes_match(rq, url);
    if (!srv->auth)
        rq->who.scopes = SCOPE_ALL; /* principal "": no authentication */
    atomic_fetch_add(&srv->live, 1);
    return rq;
}

static enum MHD_Result
add_body(struct request *rq, const char *data, size_t size)
{
    size_t max = rq->srv->cfg.body_max;
    if (rq->too_large || rq->len + size > max) {
        if (!rq->too_large)
            metrics_reject(&rq->srv->metrics, METRICS_REJECT_BODY);
        rq->too_large = true;
        rq->discarded += size;
        return rq->discarded > DISCARD_FACTOR * max ? MHD_NO : MHD_YES;
    }
    if (rq->len + size + 1 > rq->cap) {
        /* a declared length is allocated (and reserved) at once */
        size_t cap = rq->expect_len >= rq->len + size ? rq->expect_len + 1
                     : rq->cap                        ? rq->cap
                                                      : 16384;
        while (cap < rq->len + size + 1)
            cap *= 2;
        if (cap > max + 1)
            cap = max + 1;
        /* a chunked body takes its memory as it grows; past the budget
         * the connection is dropped (no answer can be queued while a
         * body arrives, see the top of this file) */
        if (cap > rq->reserved && !reserve_body(rq, cap - rq->reserved)) {
            metrics_reject(&rq->srv->metrics, METRICS_REJECT_BODY_MEMORY);
            return MHD_NO;
        }
        char *nb = realloc(rq->body, cap);
        if (!nb)
            return MHD_NO;
        rq->body = nb;
        rq->cap = cap;
    }
    memcpy(rq->body + rq->len, data, size);
    rq->len += size;
    rq->body[rq->len] = '\0';
    return MHD_YES;
}

static void
add_cors(struct request *rq, struct MHD_Response *resp)
{
    const char *origin = http_header(rq, "Origin");
    if (!origin || !config_is_origin_allowed(&rq->srv->cfg, origin))
        return;
    MHD_add_response_header(resp, "Access-Control-Allow-Origin", origin);
    MHD_add_response_header(resp, "Vary", "Origin");
    MHD_add_response_header(resp, "Access-Control-Expose-Headers",
                            "Location, Retry-After, X-Request-Id, "
                            "Idempotent-Replayed");
    if (!strcmp(rq->method, "OPTIONS")) {
        MHD_add_response_header(resp, "Access-Control-Allow-Methods",
                                rq->reply.allow ? rq->reply.allow
                                                : "OPTIONS");
        MHD_add_response_header(resp, "Access-Control-Allow-Headers",
                                "Authorization, Content-Type, "
                                "Idempotency-Key, X-Request-Id");
        MHD_add_response_header(resp, "Access-Control-Max-Age", "600");
    }
}

static enum MHD_Result
send_reply(struct request *rq)
{
    struct reply *r = &rq->reply;
    struct MHD_Response *resp = MHD_create_response_from_buffer(
        r->len, r->body, r->body ? MHD_RESPMEM_MUST_FREE
                                 : MHD_RESPMEM_PERSISTENT);
    if (!resp)
        return MHD_NO;
    r->body = NULL; /* libmicrohttpd frees it now */
    if (r->content_type)
        MHD_add_response_header(resp, "Content-Type", r->content_type);
    MHD_add_response_header(resp, "X-Request-Id", rq->request_id);
    MHD_add_response_header(resp, "Cache-Control",
                            r->cache_control ? r->cache_control : "no-store");
    if (r->etag)
        MHD_add_response_header(resp, "ETag", r->etag);
    for (const char *const *h = r->headers; h && h[0] && h[1]; h += 2)
        MHD_add_response_header(resp, h[0], h[1]);
    if (r->location[0])
        MHD_add_response_header(resp, "Location", r->location);
    if (r->retry_after > 0) {
        char v[16];
        snprintf(v, sizeof v, "%d", r->retry_after);
        MHD_add_response_header(resp, "Retry-After", v);
    }
    if (r->replayed)
        MHD_add_response_header(resp, "Idempotent-Replayed", "true");
    if (r->allow)
        MHD_add_response_header(resp, "Allow", r->allow);
    if (r->www_auth[0])
        MHD_add_response_header(resp, "WWW-Authenticate", r->www_auth);
    if (rq->close_after)
        MHD_add_response_header(resp, "Connection", "close");
    if (rq->srv->tls)
        MHD_add_response_header(resp, "Strict-Transport-Security",
                                "max-age=31536000");
    add_cors(rq, resp);
    enum MHD_Result ret = MHD_queue_response(rq->conn, (unsigned)r->status,
                                             resp);
    MHD_destroy_response(resp);
    rq->phase = PHASE_SENT;
    return ret;
}

static enum MHD_Result
access_handler(void *cls, struct MHD_Connection *conn, const char *url,
               const char *method, const char *version,
               const char *upload_data, size_t *upload_data_size,
               void **con_cls)
{
    struct server *srv = cls;
    struct request *rq = *con_cls;
    if (!rq) {
        rq = request_create(srv, conn, url, method);
        if (!rq)
            return MHD_NO;
        *con_cls = rq;
        guard_headers_done(srv->guard, conn);
        check_headers(rq, version);
        return rq->phase == PHASE_DONE ? send_reply(rq) : MHD_YES;
    }
    if (*upload_data_size) {
        size_t n = *upload_data_size;
        *upload_data_size = 0;
        if (rq->phase != PHASE_RECEIVING)
            return MHD_YES;
        return add_body(rq, upload_data, n);
    }
    guard_body_done(srv->guard, conn);
    if (rq->phase == PHASE_RECEIVING) {
        if (rq->too_large)
            reply_problem(rq, PROBLEM_BODY_TOO_LARGE, NULL,
                          "the body passed the limit of %zu bytes",
                          srv->cfg.body_max);
        else if (routes_dispatch(rq))
            return MHD_YES; /* a worker owns rq until it resumes us */
    }
    /* here rq is this thread's: answered now, or resumed by its worker
     * (MHD_resume_connection orders the worker's writes before this) */
    if (rq->phase == PHASE_DONE)
        return send_reply(rq);
    return MHD_YES; /* already sent */
}

static void
completed(void *cls, struct MHD_Connection *conn, void **con_cls,
          enum MHD_RequestTerminationCode toe)
{
    struct server *srv = cls;
    if (srv->guard)
        guard_request_done(srv->guard, conn);
    struct request *rq = *con_cls;
    if (!rq)
        return;
    *con_cls = NULL;
    double secs = (double)(server_now_ns() - rq->start_ns) * 1e-9;
    int status = rq->phase == PHASE_SENT ? rq->reply.status : 0;
    metrics_record(&srv->metrics, rq->route, rq->method, status, secs);
    if (srv->cfg.log_requests) {
        struct log_field f[] = {
            log_str("request_id", rq->request_id),
            log_str("method", rq->method),
            log_str("path", routes_names()[rq->route]),
            log_str("principal", rq->who.principal[0] ? rq->who.principal
                                                      : "-"),
            log_int("status", status),
            log_num("ms", secs * 1e3),
            log_int("bytes_in", (long long)(rq->len + rq->discarded)),
            log_str("end", toe == MHD_REQUEST_TERMINATED_COMPLETED_OK
                               ? "ok"
                               : "aborted"),
        };
        log_write(&srv->log, status >= 500 ? LOG_WARN : LOG_INFO, "request",
                  (int)(sizeof f / sizeof f[0]), f);
    }
    free(rq->body);
    free(rq->reply.body);
    atomic_fetch_sub(&srv->body_bytes, (long long)rq->reserved);
    free(rq);
    atomic_fetch_sub(&srv->live, 1);
}

static void
mhd_logger(void *cls, const char *fmt, va_list ap)
{
    struct server *srv = cls;
    char msg[512];
    vsnprintf(msg, sizeof msg, fmt, ap);
    size_t n = strlen(msg);
    while (n > 0 && msg[n - 1] == '\n')
        msg[--n] = '\0';
    /* every connection the guard closes (and every client that hangs up
     * mid-request) makes this line: under a slow-client attack it would
     * flood the log, and the guard counts those closes itself */
    if (strstr(msg, "closed by remote side with incomplete request"))
        return;
    struct log_field f = log_str("message", msg);
    log_write(&srv->log, LOG_WARN, "libmicrohttpd", 1, &f);
}

static enum cf_status
make_address(const struct config *c, struct sockaddr_storage *ss,
             unsigned *flags, struct cf_error *err)
{
    memset(ss, 0, sizeof *ss);
    struct sockaddr_in *v4 = (struct sockaddr_in *)ss;
    struct sockaddr_in6 *v6 = (struct sockaddr_in6 *)ss;
    if (inet_pton(AF_INET, c->host, &v4->sin_addr) == 1) {
        v4->sin_family = AF_INET;
        v4->sin_port = htons((uint16_t)c->port);
        return CF_OK;
    }
    if (inet_pton(AF_INET6, c->host, &v6->sin6_addr) == 1) {
        v6->sin6_family = AF_INET6;
        v6->sin6_port = htons((uint16_t)c->port);
        *flags |= MHD_USE_IPv6;
        return CF_OK;
    }
    return CF_ERROR(err, CF_EINVAL, "--listen: %s is not an IPv4 or IPv6 "
                    "address", c->host);
}

enum cf_status
http_start(struct server *srv, struct cf_error *err)
{
    const struct config *c = &srv->cfg;
    unsigned flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_EPOLL |
                     MHD_ALLOW_SUSPEND_RESUME | MHD_USE_ERROR_LOG;
    struct sockaddr_storage ss;
    enum cf_status st = make_address(c, &ss, &flags, err);
    if (st != CF_OK)
        return st;
    if (srv->tls && !MHD_is_feature_supported(MHD_FEATURE_TLS))
        return CF_ERROR(err, CF_EINVAL, "this libmicrohttpd was built "
                        "without TLS support; --tls-cert cannot be used");
    if (srv->tls)
        flags |= MHD_USE_TLS;
    /* Without TLS the two TLS options are skipped: MHD_OPTION_ARRAY with
     * an empty array ends at once. */
    struct MHD_OptionItem tls_opts[] = {
        {MHD_OPTION_HTTPS_PRIORITIES, 0, (void *)(uintptr_t)TLS_PRIORITIES},
        {MHD_OPTION_HTTPS_CERT_CALLBACK, 0,
         (void *)(uintptr_t)tls_cert_callback()},
        {MHD_OPTION_END, 0, NULL},
    };
    struct guard_settings gs = {c->max_connections, c->header_timeout_ms,
                                c->body_timeout_ms};
    srv->guard = guard_create(&gs, err);
    if (!srv->guard)
        return err ? err->code : CF_ENOMEM;
    /* libmicrohttpd's own limit sits above the guard's budget, so it
     * never stops accepting (which would leave clients in the backlog):
     * the guard decides first, and the margin covers connections it has
     * shut down that libmicrohttpd has not closed yet */
    int margin = c->max_connections / 2 > 64 ? c->max_connections / 2 : 64;
    srv->mhd = MHD_start_daemon(
        flags, (uint16_t)c->port, guard_accept, srv->guard, access_handler,
        srv,
        MHD_OPTION_EXTERNAL_LOGGER, mhd_logger, srv,
        MHD_OPTION_ARRAY, srv->tls ? tls_opts : tls_opts + 2,
        MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&ss,
        MHD_OPTION_THREAD_POOL_SIZE, (unsigned)c->io_threads,
        MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)c->connection_timeout_s,
        MHD_OPTION_CONNECTION_LIMIT, (unsigned)(c->max_connections + margin),
        MHD_OPTION_NOTIFY_CONNECTION, guard_notify, srv->guard,
        MHD_OPTION_PER_IP_CONNECTION_LIMIT, (unsigned)c->per_ip_connections,
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, c->connection_memory,
        MHD_OPTION_NOTIFY_COMPLETED, completed, srv,
        MHD_OPTION_LISTEN_BACKLOG_SIZE, 128u, MHD_OPTION_END);
    if (!srv->mhd) {
        guard_destroy(srv->guard);
        srv->guard = NULL;
        return CF_ERROR(err, CF_EIO, "cannot listen on %s:%d (address in "
                        "use, or not permitted)", c->host, c->port);
    }
    const union MHD_DaemonInfo *info =
        MHD_get_daemon_info(srv->mhd, MHD_DAEMON_INFO_BIND_PORT);
    srv->port = info ? (int)info->port : c->port;
    return CF_OK;
}

void
http_stop(struct server *srv)
{
    if (srv->mhd)
        MHD_stop_daemon(srv->mhd);
    srv->mhd = NULL;
    guard_destroy(srv->guard);
    srv->guard = NULL;
}
