/*
 * client.c - requests to the daemon under test: libcurl for HTTP (one
 * easy handle per request, so any thread may call), raw sockets for the
 * misbehaving clients, and the recording of every response for the
 * OpenAPI validator (see harness.h).
 */
#include "tests/http/harness.h"

#include <arpa/inet.h>
#include <ctype.h>
#include <curl/curl.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#define DEFAULT_TIMEOUT_MS 30000L

struct buf {
    char *p;
    size_t len, cap;
};

static bool
buf_add(struct buf *b, const char *data, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *np = realloc(b->p, cap);
        if (!np)
            return false;
        b->p = np;
        b->cap = cap;
    }
    memcpy(b->p + b->len, data, n);
    b->len += n;
    b->p[b->len] = '\0';
    return true;
}

static size_t
on_body(char *data, size_t size, size_t n, void *ud)
{
    return buf_add(ud, data, size * n) ? size * n : 0;
}

static void
clear_headers(struct hresp *r)
{
    for (int k = 0; k < r->n_headers; k++) {
        free(r->h[k].name);
        free(r->h[k].value);
    }
    r->n_headers = 0;
}

/* One header line; a status line starts the headers of a new response
 * (after 100 Continue, only the final one's are kept). */
static size_t
on_header(char *data, size_t size, size_t n, void *ud)
{
    struct hresp *r = ud;
    size_t len = size * n;
    if (len >= 5 && !strncmp(data, "HTTP/", 5)) {
        clear_headers(r);
        return len;
    }
    const char *colon = memchr(data, ':', len);
    if (!colon || r->n_headers >= HC_MAX_HEADERS)
        return len;
    size_t nl = (size_t)(colon - data);
    const char *v = colon + 1;
    size_t vl = len - nl - 1;
    while (vl > 0 && (*v == ' ' || *v == '\t')) {
        v++;
        vl--;
    }
    while (vl > 0 && (v[vl - 1] == '\r' || v[vl - 1] == '\n' ||
                      v[vl - 1] == ' '))
        vl--;
    struct hheader *h = &r->h[r->n_headers];
    h->name = strndup(data, nl);
    h->value = strndup(v, vl);
    if (!h->name || !h->value) {
        free(h->name);
        free(h->value);
        return len;
    }
    for (char *c = h->name; *c; c++)
        *c = (char)tolower((unsigned char)*c);
    r->n_headers++;
    return len;
}

struct upload {
    const char *p;
    size_t left;
};

static size_t
on_read(char *dst, size_t size, size_t n, void *ud)
{
    struct upload *u = ud;
    size_t max = size * n;
    if (max > 65536)
        max = 65536;
    size_t take = u->left < max ? u->left : max;
    memcpy(dst, u->p, take);
    u->p += take;
    u->left -= take;
    return take;
}

static const char *
effective_method(const struct hreq *rq)
{
    if (rq->method)
        return rq->method;
    return rq->body ? "POST" : "GET";
}

/* ---------------------------------------------------------- recording */

static atomic_int record_seq;

static cJSON *
record_body(const struct hresp *r, const char *ctype)
{
    if (r->len == 0)
        return cJSON_CreateNull();
    size_t base = ctype ? strcspn(ctype, "; ") : 0;
    bool json = ctype && ((base == 16 && !strncasecmp(ctype,
                                                      "application/json",
                                                      16)) ||
                          (base == 24 && !strncasecmp(
                                             ctype,
                                             "application/problem+json",
                                             24)));
    if (json) {
        cJSON *v = cJSON_ParseWithLength(r->body, r->len);
        if (v)
            return v;
    }
    return cJSON_CreateString(r->body);
}

static void
record(const struct hreq *rq, const struct hresp *r)
{
    const char *dir = getenv("CFACS_RECORD_DIR");
    if (!dir || !*dir || r->status <= 0 || rq->no_record)
        return;
    mkdir(dir, 0755);
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "method", effective_method(rq));
    const char *route = oa_route(rq->path);
    if (route)
        cJSON_AddStringToObject(o, "route", route);
    else
        cJSON_AddNullToObject(o, "route");
    cJSON_AddNumberToObject(o, "status", (double)r->status);
    const char *ct = hc_header(r, "content-type");
    if (ct)
        cJSON_AddStringToObject(o, "content_type", ct);
    else
        cJSON_AddNullToObject(o, "content_type");
    cJSON *h = cJSON_AddObjectToObject(o, "headers");
    for (int k = 0; k < r->n_headers; k++) {
        cJSON *old = cJSON_GetObjectItemCaseSensitive(h, r->h[k].name);
        if (old && cJSON_IsString(old)) {
            char *joined = h_fmt("%s, %s", old->valuestring, r->h[k].value);
            cJSON_ReplaceItemInObjectCaseSensitive(
                h, r->h[k].name, cJSON_CreateString(joined));
            free(joined);
        } else {
            cJSON_AddStringToObject(h, r->h[k].name, r->h[k].value);
        }
    }
    cJSON_AddItemToObject(o, "body", record_body(r, ct));
    char *text = cJSON_PrintUnformatted(o);
    cJSON_Delete(o);
    if (!text)
        return;
    char path[1024];
    snprintf(path, sizeof path, "%s/%s-%d-%06d.json", dir, harness_program(),
             (int)getpid(), atomic_fetch_add(&record_seq, 1));
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    } else {
        fprintf(stderr, "harness: cannot write %s\n", path);
    }
    free(text);
}

/* ------------------------------------------------ common headers */

static atomic_int missing_common;
static pthread_mutex_t missing_lock = PTHREAD_MUTEX_INITIALIZER;
static char missing_last[256];

/* The Cache-Control a response must carry: no-store, but no-cache for a
 * file of the dashboard (200 or 304 on / and /assets/{name}). */
static const char *
expected_cache_control(const struct hreq *rq, const struct hresp *r)
{
    const char *route = oa_route(rq->path);
    bool file = route && (!strcmp(route, "/") ||
                          !strcmp(route, "/assets/{name}"));
    return file && (r->status == 200 || r->status == 304) ? "no-cache"
                                                          : "no-store";
}

static void
check_common(const struct hreq *rq, const struct hresp *r)
{
    const char *id = hc_header(r, "x-request-id");
    const char *cc = hc_header(r, "cache-control");
    if (r->status <= 0 ||
        (id && *id && cc && !strcmp(cc, expected_cache_control(rq, r))))
        return;
    atomic_fetch_add(&missing_common, 1);
    pthread_mutex_lock(&missing_lock);
    h_detail(missing_last, sizeof missing_last,
             "%s %.100s -> %ld: X-Request-Id %s, Cache-Control %s",
             effective_method(rq), rq->path, r->status, id ? id : "(none)",
             cc ? cc : "(none)");
    pthread_mutex_unlock(&missing_lock);
}

int
hc_missing_common_headers(char *last, size_t size)
{
    pthread_mutex_lock(&missing_lock);
    snprintf(last, size, "%s", missing_last);
    pthread_mutex_unlock(&missing_lock);
    return atomic_load(&missing_common);
}

/* ------------------------------------------------------------- libcurl */

static struct curl_slist *
request_headers(const struct hreq *rq)
{
    struct curl_slist *l = NULL;
    if (rq->body || rq->content_type) {
        const char *ct = rq->content_type ? rq->content_type
                                          : "application/json";
        char line[256];
        snprintf(line, sizeof line, "Content-Type:%s%s", *ct ? " " : "", ct);
        l = curl_slist_append(l, line);
    }
    l = curl_slist_append(l, rq->expect_continue ? "Expect: 100-continue"
                                                 : "Expect:");
    if (rq->chunked)
        l = curl_slist_append(l, "Transfer-Encoding: chunked");
    for (int k = 0; k < 8 && rq->headers[k]; k++)
        l = curl_slist_append(l, rq->headers[k]);
    return l;
}

static void
set_method(CURL *c, const struct hreq *rq, struct upload *up)
{
    const char *m = effective_method(rq);
    if (rq->body && rq->chunked) {
        curl_easy_setopt(c, CURLOPT_POST, 1L);
        curl_easy_setopt(c, CURLOPT_READFUNCTION, on_read);
        curl_easy_setopt(c, CURLOPT_READDATA, up);
    } else if (rq->body) {
        curl_easy_setopt(c, CURLOPT_POSTFIELDSIZE_LARGE,
                         (curl_off_t)up->left);
        curl_easy_setopt(c, CURLOPT_POSTFIELDS, rq->body);
    } else if (!strcmp(m, "POST")) {
        curl_easy_setopt(c, CURLOPT_POSTFIELDSIZE, 0L);
        curl_easy_setopt(c, CURLOPT_POSTFIELDS, "");
    } else if (!strcmp(m, "HEAD")) {
        curl_easy_setopt(c, CURLOPT_NOBODY, 1L);
    }
    if (strcmp(m, "GET") && strcmp(m, "POST") && strcmp(m, "HEAD"))
        curl_easy_setopt(c, CURLOPT_CUSTOMREQUEST, m);
}

int
hc_do(const struct hdaemon *d, const struct hreq *rq, struct hresp *out)
{
    memset(out, 0, sizeof *out);
    struct buf body = {0};
    buf_add(&body, "", 0);
    CURL *c = curl_easy_init();
    if (!c) {
        snprintf(out->error, sizeof out->error, "curl_easy_init failed");
        out->body = body.p;
        return -1;
    }
    char url[2048];
    snprintf(url, sizeof url, "http://127.0.0.1:%d%s", d->port, rq->path);
    struct upload up = {rq->body, rq->body ? (rq->len ? rq->len
                                                      : strlen(rq->body))
                                           : 0};
    struct curl_slist *hl = request_headers(rq);
    char errbuf[CURL_ERROR_SIZE] = "";
    long timeout = rq->timeout_ms > 0 ? rq->timeout_ms : DEFAULT_TIMEOUT_MS;
    curl_easy_setopt(c, CURLOPT_URL, url);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(c, CURLOPT_TIMEOUT_MS, timeout);
    curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT_MS, 5000L);
    curl_easy_setopt(c, CURLOPT_NOPROXY, "*");
    curl_easy_setopt(c, CURLOPT_ERRORBUFFER, errbuf);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, &body);
    curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(c, CURLOPT_HEADERDATA, out);
    curl_easy_setopt(c, CURLOPT_HTTPHEADER, hl);
    set_method(c, rq, &up);
    double t0 = h_now();
    CURLcode cc = curl_easy_perform(c);
    out->seconds = h_now() - t0;
    out->curl_code = (int)cc;
    if (cc != CURLE_OK)
        h_detail(out->error, sizeof out->error, "%s: %s",
                 curl_easy_strerror(cc), errbuf);
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &out->status);
    curl_easy_cleanup(c);
    curl_slist_free_all(hl);
    out->body = body.p;
    out->len = body.len;
    if (cc != CURLE_OK && out->status == 0)
        return -1;
    check_common(rq, out);
    record(rq, out);
    return out->status > 0 ? 0 : -1;
}

int
hc_get(const struct hdaemon *d, const char *path, struct hresp *out)
{
    return hc_do(d, &(struct hreq){.method = "GET", .path = path}, out);
}

int
hc_post(const struct hdaemon *d, const char *path, const char *body,
        struct hresp *out)
{
    return hc_do(d, &(struct hreq){.path = path, .body = body}, out);
}

int
hc_delete(const struct hdaemon *d, const char *path, struct hresp *out)
{
    return hc_do(d, &(struct hreq){.method = "DELETE", .path = path}, out);
}

const char *
hc_header(const struct hresp *r, const char *name)
{
    for (int k = 0; k < r->n_headers; k++)
        if (!strcasecmp(r->h[k].name, name))
            return r->h[k].value;
    return NULL;
}

cJSON *
hc_json(const struct hresp *r)
{
    return r->body && r->len ? cJSON_ParseWithLength(r->body, r->len) : NULL;
}

void
hc_clear(struct hresp *r)
{
    clear_headers(r);
    free(r->body);
    r->body = NULL;
    r->len = 0;
}

/* ---------------------------------------------------------- raw sockets */

int
raw_connect(const struct hdaemon *d)
{
    return raw_connect_rcvbuf(d, 0);
}

int
raw_connect_rcvbuf(const struct hdaemon *d, int rcvbuf)
{
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
        return -1;
    if (rcvbuf > 0)
        setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((uint16_t)d->port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, (struct sockaddr *)&a, sizeof a) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

int
raw_send(int fd, const void *buf, size_t len)
{
    const char *p = buf;
    while (len > 0) {
        ssize_t n = send(fd, p, len, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return -1;
        p += n;
        len -= (size_t)n;
    }
    return 0;
}

size_t
raw_read(int fd, char *buf, size_t cap, int timeout_ms, bool *closed,
         double *seconds)
{
    size_t got = 0;
    double t0 = h_now(), end = t0 + timeout_ms / 1000.0;
    *closed = false;
    for (;;) {
        int left = (int)((end - h_now()) * 1000);
        if (left <= 0)
            break;
        struct pollfd p = {fd, POLLIN, 0};
        int pr = poll(&p, 1, left);
        if (pr < 0 && errno == EINTR)
            continue;
        if (pr <= 0)
            break;
        char tmp[4096];
        ssize_t n = recv(fd, tmp, sizeof tmp, 0);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            *closed = true;
            break;
        }
        size_t take = (size_t)n;
        if (got + take > cap - 1)
            take = cap - 1 - got;
        memcpy(buf + got, tmp, take);
        got += take;
    }
    buf[got] = '\0';
    *seconds = h_now() - t0;
    return got;
}

/* ------------------------------------------------------------ batches */

struct hc_call {
    struct hc_batch *batch;
    const struct hreq *rq;
    struct hresp *resp;
};

struct hc_batch {
    const struct hdaemon *d;
    pthread_barrier_t go;
    int n, started;
    pthread_t *threads;
    struct hc_call *calls;
};

static void *
call_main(void *arg)
{
    struct hc_call *c = arg;
    pthread_barrier_wait(&c->batch->go);
    hc_do(c->batch->d, c->rq, c->resp);
    return NULL;
}

struct hc_batch *
hc_start(const struct hdaemon *d, const struct hreq *reqs,
         struct hresp *resps, int n)
{
    struct hc_batch *b = calloc(1, sizeof *b);
    if (!b)
        return NULL;
    b->d = d;
    b->n = n;
    b->threads = calloc((size_t)n, sizeof *b->threads);
    b->calls = calloc((size_t)n, sizeof *b->calls);
    if (!b->threads || !b->calls ||
        pthread_barrier_init(&b->go, NULL, (unsigned)n + 1) != 0) {
        free(b->threads);
        free(b->calls);
        free(b);
        return NULL;
    }
    for (int k = 0; k < n; k++) {
        memset(&resps[k], 0, sizeof resps[k]);
        b->calls[k] = (struct hc_call){b, &reqs[k], &resps[k]};
        if (pthread_create(&b->threads[k], NULL, call_main, &b->calls[k]) !=
            0) {
            fprintf(stderr, "harness: pthread_create failed\n");
            abort();
        }
        b->started++;
    }
    pthread_barrier_wait(&b->go);
    return b;
}

void
hc_join(struct hc_batch *b)
{
    if (!b)
        return;
    for (int k = 0; k < b->started; k++)
        pthread_join(b->threads[k], NULL);
    pthread_barrier_destroy(&b->go);
    free(b->threads);
    free(b->calls);
    free(b);
}

void
hc_parallel(const struct hdaemon *d, const struct hreq *reqs,
            struct hresp *resps, int n)
{
    hc_join(hc_start(d, reqs, resps, n));
}
