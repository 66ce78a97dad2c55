/*
 * metrics.h - the daemon's Prometheus metrics: request counters by route,
 * method and status, a latency histogram per route, rejections by reason,
 * and the gauges (queue, workers, jobs and variants by state) sampled at
 * scrape time. Counters are C11 atomics: recording never takes a lock.
 */
#ifndef CFACS_SERVER_METRICS_H
#define CFACS_SERVER_METRICS_H

#include "server/pool.h"
#include "server/store.h"

#include <stdatomic.h>
#include <stddef.h>

#define METRICS_MAX_ROUTES 16  /* route ids 0..15 */
#define METRICS_METHODS 5      /* GET POST DELETE OPTIONS other */
#define METRICS_STATUSES 16    /* status slots (metrics.c lists them) */
#define METRICS_BUCKETS 15     /* latency buckets, the last is +Inf */

enum metrics_reject {
    METRICS_REJECT_QUEUE_FULL = 0, /* 503 overloaded */
    METRICS_REJECT_DEADLINE = 1,   /* 503 deadline-exceeded */
    METRICS_REJECT_DRAINING = 2,   /* 503 unavailable while draining */
    METRICS_REJECT_BODY = 3,       /* 413 body too large */
    METRICS_REJECT_CLIENT_GONE = 4, /* work stopped: the client hung up */
    METRICS_REJECT_BODY_MEMORY = 5, /* 503: --body-memory is taken */
    METRICS_REJECT_COUNT
};

struct metrics {
    int n_routes;                             /* route names in use */
    const char *route_names[METRICS_MAX_ROUTES]; /* label values */
    atomic_llong requests[METRICS_MAX_ROUTES][METRICS_METHODS]
                         [METRICS_STATUSES]; /* completed requests */
    atomic_llong bucket[METRICS_MAX_ROUTES][METRICS_BUCKETS]; /* latency */
    atomic_llong sum_us[METRICS_MAX_ROUTES]; /* latency sum, microseconds */
    atomic_llong rejected[METRICS_REJECT_COUNT]; /* by reason */
    atomic_llong variant_attempts;           /* job variants started */
};

/* Zeroes m and sets the route label names (borrowed, static strings). */
void metrics_init(struct metrics *m, int n_routes, const char *const *names);

/* Records a completed request: route id, method name, status, seconds. */
void metrics_record(struct metrics *m, int route, const char *method,
                    int status, double seconds);

/* Counts a rejection. */
void metrics_reject(struct metrics *m, enum metrics_reject why);

/* Writes the exposition text (format 0.0.4) into a malloc'd string (free
 * with free()). ps and sc are the gauges; sc may be NULL when the store
 * could not be read (its gauges are then left out). NULL on ENOMEM. */
char *metrics_render(struct metrics *m, const struct pool_stats *ps,
                     const struct store_counts *sc, size_t *len);

#endif /* CFACS_SERVER_METRICS_H */
