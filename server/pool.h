/*
 * pool.h - the worker thread pool: every smoothing of the daemon runs
 * here, never on libmicrohttpd's threads.
 *
 * Two kinds of work: synchronous tasks (a bounded FIFO queue; a caller
 * first reserves a slot, so a full queue is known before anything is
 * suspended) and job variants, pulled from the job store by idle workers
 * through a callback whenever pool_notify_jobs has signalled new work.
 * Synchronous tasks go first; at most job_workers workers run variants at
 * once, so latency-sensitive requests always find a worker soon. A timer
 * thread expires queued tasks at their deadline, so a task that waits
 * behind long work is answered when its time is up, not when a worker
 * frees. Workers are created with an explicit stack size.
 *
 * Thread safety: every function may be called from any thread. One mutex
 * (pool.lock) guards the queue, the counters and the job-hint generation;
 * no other lock is taken while it is held.
 */
#ifndef CFACS_SERVER_POOL_H
#define CFACS_SERVER_POOL_H

#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>

/* A synchronous task, embedded in the caller's request state. For every
 * submitted task exactly one of run and expire is called, once: run on a
 * worker thread when one takes it (also during a draining shutdown), or
 * expire on the pool's timer thread when it is still waiting in the
 * queue at deadline_ms (monotonic ms, CLOCK_MONOTONIC; expire NULL: it
 * never expires). Both are called without the pool lock. */
struct pool_task {
    void (*run)(struct pool_task *t);    /* the work */
    void (*expire)(struct pool_task *t); /* its deadline passed in the
                                          * queue; NULL: none */
    long long deadline_ms;               /* for expire */
    struct pool_task *next;              /* queue link (pool-private) */
};

/* Pulls and runs one job variant; returns false when none was available.
 * Called on worker threads without the pool lock. */
typedef bool (*pool_job_fn)(void *ctx);

struct pool_settings {
    int workers;        /* threads, >= 1 */
    int job_workers;    /* most threads in job_fn at once; 0: workers - 1
                         * (one always free for synchronous tasks), or 1
                         * with a single worker */
    int queue_max;      /* waiting synchronous tasks, >= 0 */
    size_t stack_bytes; /* thread stack size */
    pool_job_fn job_fn; /* NULL: no job work */
    void *job_ctx;      /* passed to job_fn */
};

struct pool_stats {
    int workers;      /* threads */
    int busy;         /* threads running a task or a variant */
    int busy_tasks;   /* of those, running a synchronous task */
    int queued;       /* synchronous tasks waiting (reserved included) */
    int queue_max;    /* capacity */
    long long tasks_run; /* synchronous tasks run since start */
    long long tasks_expired; /* expired in the queue since start */
};

typedef struct pool pool;

/* Starts the threads. Allocates; stop with pool_destroy. NULL on failure
 * (err: CF_EINVAL for bad settings, CF_ENOMEM, CF_EIO when a thread cannot
 * be created). */
pool *pool_create(const struct pool_settings *s, struct cf_error *err);

/* Reserves a queue slot: CF_OK, or CF_ELIMIT when the queue is full, or
 * CF_EINVAL when the pool is shutting down. Every CF_OK must be followed
 * by exactly one pool_submit_reserved or pool_unreserve. */
enum cf_status pool_reserve(pool *p) CF_WARN_UNUSED;

/* Queues t into a reserved slot (cannot fail). */
void pool_submit_reserved(pool *p, struct pool_task *t);

/* Gives a reserved slot back. */
void pool_unreserve(pool *p);

/* Tells idle workers that job variants may be waiting. */
void pool_notify_jobs(pool *p);

/* Stops taking job variants (the drain of SIGTERM); synchronous tasks
 * still run. */
void pool_stop_jobs(pool *p);

/* A snapshot of the counters. */
void pool_get_stats(pool *p, struct pool_stats *out);

/* Refuses new work (pool_reserve then fails with CF_EINVAL), runs every
 * queued task, waits for running ones and joins the threads. The pool
 * stays readable (pool_get_stats) until pool_destroy. Idempotent. */
void pool_shutdown(pool *p);

/* pool_shutdown, then frees. NULL is a no-op. */
void pool_destroy(pool *p);

#endif /* CFACS_SERVER_POOL_H */
