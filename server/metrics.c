/*
 * metrics.c - recording and rendering of the Prometheus metrics (see
 * metrics.h). Rendering walks fixed arrays and skips zero request
 * counters, so the text stays short.
 */
#include "server/metrics.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const int status_slots[METRICS_STATUSES] = {
    200, 202, 204, 400, 404, 405, 406, 409,
    413, 415, 422, 500, 503, 0,   0,   0}; /* 0: unused; last = other */

static const char *const method_names[METRICS_METHODS] = {
    "GET", "POST", "DELETE", "OPTIONS", "other"};

static const double bucket_bounds[METRICS_BUCKETS - 1] = {
    0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
    0.1,    0.25,  0.5,    1.0,   2.5,  5.0,   10.0};

static const char *const reject_names[METRICS_REJECT_COUNT] = {
    "queue_full", "deadline", "draining", "body_too_large", "client_gone",
    "body_memory"};

void
metrics_init(struct metrics *m, int n_routes, const char *const *names)
{
    memset(m, 0, sizeof *m);
    m->n_routes = n_routes < METRICS_MAX_ROUTES ? n_routes
                                                : METRICS_MAX_ROUTES;
    for (int r = 0; r < m->n_routes; r++)
        m->route_names[r] = names[r];
}

static int
method_slot(const char *method)
{
    for (int k = 0; k < METRICS_METHODS - 1; k++)
        if (!strcmp(method, method_names[k]))
            return k;
    return METRICS_METHODS - 1;
}

static int
status_slot(int status)
{
    for (int k = 0; k < METRICS_STATUSES - 1; k++)
        if (status_slots[k] == status)
            return k;
    return METRICS_STATUSES - 1;
}

void
metrics_record(struct metrics *m, int route, const char *method,
               int status, double seconds)
{
    if (route < 0 || route >= m->n_routes)
        return;
    atomic_fetch_add(&m->requests[route][method_slot(method)]
                                 [status_slot(status)], 1);
    int b = 0;
    while (b < METRICS_BUCKETS - 1 && seconds > bucket_bounds[b])
        b++;
    atomic_fetch_add(&m->bucket[route][b], 1);
    atomic_fetch_add(&m->sum_us[route], (long long)(seconds * 1e6));
}

void
metrics_reject(struct metrics *m, enum metrics_reject why)
{
    if (why >= 0 && why < METRICS_REJECT_COUNT)
        atomic_fetch_add(&m->rejected[why], 1);
}

/* A growable text buffer; on failure buf is NULL and stays so. */
struct text {
    char *buf;
    size_t len, cap;
};

static void
add(struct text *t, const char *fmt, ...) CF_PRINTF(2, 3);

static void
add(struct text *t, const char *fmt, ...)
{
    if (!t->buf)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(t->buf + t->len, t->cap - t->len, fmt, ap);
        va_end(ap);
        if (n < 0) {
            free(t->buf);
            t->buf = NULL;
            return;
        }
        if ((size_t)n < t->cap - t->len) {
            t->len += (size_t)n;
            return;
        }
        char *nb = realloc(t->buf, t->cap * 2 + (size_t)n);
        if (!nb) {
            free(t->buf);
            t->buf = NULL;
            return;
        }
        t->buf = nb;
        t->cap = t->cap * 2 + (size_t)n;
    }
}

static void
render_requests(struct metrics *m, struct text *t)
{
    add(t, "# HELP cfacs_http_requests_total HTTP requests completed.\n"
           "# TYPE cfacs_http_requests_total counter\n");
    for (int r = 0; r < m->n_routes; r++)
        for (int k = 0; k < METRICS_METHODS; k++)
            for (int s = 0; s < METRICS_STATUSES; s++) {
                long long v = atomic_load(&m->requests[r][k][s]);
                if (!v)
                    continue;
                char st[8];
                if (s == METRICS_STATUSES - 1)
                    snprintf(st, sizeof st, "other");
                else
                    snprintf(st, sizeof st, "%d", status_slots[s]);
                add(t, "cfacs_http_requests_total{route=\"%s\",method=\"%s\","
                       "status=\"%s\"} %lld\n", m->route_names[r],
                    method_names[k], st, v);
            }
}

static void
render_latency(struct metrics *m, struct text *t)
{
    add(t, "# HELP cfacs_http_request_duration_seconds Time from the "
           "request's headers to its response being queued.\n"
           "# TYPE cfacs_http_request_duration_seconds histogram\n");
    for (int r = 0; r < m->n_routes; r++) {
        long long cum = 0;
        for (int b = 0; b < METRICS_BUCKETS; b++) {
            cum += atomic_load(&m->bucket[r][b]);
            if (b < METRICS_BUCKETS - 1)
                add(t, "cfacs_http_request_duration_seconds_bucket{route=\"%s"
                       "\",le=\"%g\"} %lld\n", m->route_names[r],
                    bucket_bounds[b], cum);
            else
                add(t, "cfacs_http_request_duration_seconds_bucket{route=\"%s"
                       "\",le=\"+Inf\"} %lld\n", m->route_names[r], cum);
        }
        add(t, "cfacs_http_request_duration_seconds_sum{route=\"%s\"} %.6f\n"
               "cfacs_http_request_duration_seconds_count{route=\"%s\"} "
               "%lld\n", m->route_names[r],
            (double)atomic_load(&m->sum_us[r]) * 1e-6, m->route_names[r],
            cum);
    }
}

static void
render_gauges(struct metrics *m, const struct pool_stats *ps,
              const struct store_counts *sc, struct text *t)
{
    add(t, "# HELP cfacs_queue_depth Synchronous requests waiting for a "
           "worker.\n# TYPE cfacs_queue_depth gauge\ncfacs_queue_depth %d\n"
           "# HELP cfacs_queue_capacity Most synchronous requests that may "
           "wait.\n# TYPE cfacs_queue_capacity gauge\n"
           "cfacs_queue_capacity %d\n"
           "# HELP cfacs_workers Worker threads.\n# TYPE cfacs_workers gauge\n"
           "cfacs_workers %d\n"
           "# HELP cfacs_workers_busy Workers running a request or a job "
           "variant.\n# TYPE cfacs_workers_busy gauge\n"
           "cfacs_workers_busy %d\n"
           "# HELP cfacs_requests_running Synchronous requests on a worker "
           "now.\n# TYPE cfacs_requests_running gauge\n"
           "cfacs_requests_running %d\n",
        ps->queued, ps->queue_max, ps->workers, ps->busy, ps->busy_tasks);
    add(t, "# HELP cfacs_rejected_total Requests refused before running.\n"
           "# TYPE cfacs_rejected_total counter\n");
    for (int k = 0; k < METRICS_REJECT_COUNT; k++)
        add(t, "cfacs_rejected_total{reason=\"%s\"} %lld\n", reject_names[k],
            atomic_load(&m->rejected[k]));
    add(t, "# HELP cfacs_variant_attempts_total Job variants started.\n"
           "# TYPE cfacs_variant_attempts_total counter\n"
           "cfacs_variant_attempts_total %lld\n",
        atomic_load(&m->variant_attempts));
    if (!sc)
        return;
    add(t, "# HELP cfacs_jobs Jobs in the store by state.\n"
           "# TYPE cfacs_jobs gauge\n");
    for (int s = 0; s < STORE_JOB_STATE_COUNT; s++)
        add(t, "cfacs_jobs{state=\"%s\"} %ld\n",
            store_job_state_name((enum store_job_state)s), sc->jobs[s]);
    add(t, "# HELP cfacs_variants Job variants in the store by state.\n"
           "# TYPE cfacs_variants gauge\n");
    for (int s = 0; s < STORE_VARIANT_STATE_COUNT; s++)
        add(t, "cfacs_variants{state=\"%s\"} %ld\n",
            store_variant_state_name((enum store_variant_state)s),
            sc->variants[s]);
}

char *
metrics_render(struct metrics *m, const struct pool_stats *ps,
               const struct store_counts *sc, size_t *len)
{
    struct text t = {malloc(8192), 0, 8192};
    render_requests(m, &t);
    render_latency(m, &t);
    render_gauges(m, ps, sc, &t);
    *len = t.buf ? t.len : 0;
    return t.buf;
}
