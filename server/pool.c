/*
 * pool.c - worker threads over one queue of synchronous tasks plus job
 * variants pulled on demand (see pool.h).
 *
 * The job hint is a generation counter: pool_notify_jobs bumps it, and a
 * worker whose pull found nothing records the generation it saw, so a
 * notification arriving during the pull is never lost. The queue itself
 * is an intrusive singly linked FIFO; reservations count toward its
 * capacity so admission is decided before a connection is suspended.
 * The timer thread sleeps (CLOCK_MONOTONIC) until the earliest deadline
 * of a queued task that can expire, unlinks every task past its deadline
 * and calls their expire callbacks outside the lock; it has its own
 * condition variable, so a submit never wakes it in place of a worker.
 */
#include "server/pool.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct pool {
    /* lock guards every member below; threads and n_threads are written
     * by the creating/shutting-down thread only (n_threads's last write,
     * to 0, under the lock since others read it) */
    pthread_mutex_t lock;
    pthread_cond_t wake;          /* work arrived or stopping */
    struct pool_task *head, *tail; /* queued tasks, FIFO */
    int queued;                   /* tasks in the queue + reservations */
    int queue_max;                /* capacity */
    int busy;                     /* workers inside a task or job_fn */
    int in_jobs;                  /* workers inside job_fn */
    int job_workers;              /* most in job_fn at once */
    unsigned long job_gen;        /* bumped by pool_notify_jobs */
    unsigned long job_seen;       /* newest generation found empty */
    bool jobs_stopped;            /* pool_stop_jobs was called */
    bool stopping;                /* pool_destroy: drain, then exit */
    long long tasks_run;          /* synchronous tasks completed */
    long long tasks_expired;      /* expired in the queue */
    pthread_cond_t timer_wake;    /* a task was queued, or stopping */
    pthread_t timer;              /* the expiry thread */
    bool timer_started;           /* it runs (joined in shutdown) */
    pool_job_fn job_fn;           /* pulls one variant; NULL: none */
    void *job_ctx;                /* its argument */
    pthread_t *threads;           /* the workers */
    int n_threads;                /* started */
};

/* Whether a worker may pull a job variant now (lock held). */
static bool
job_work_due(const struct pool *p)
{
    return p->job_fn && !p->jobs_stopped && !p->stopping &&
           p->job_gen != p->job_seen && p->in_jobs < p->job_workers;
}

static void
run_job(struct pool *p)
{
    unsigned long gen = p->job_gen;
    p->in_jobs++;
    p->busy++;
    pthread_mutex_unlock(&p->lock);
    bool ran = p->job_fn(p->job_ctx);
    pthread_mutex_lock(&p->lock);
    p->in_jobs--;
    p->busy--;
    if (!ran && p->job_gen == gen)
        p->job_seen = gen; /* nothing waiting as of this generation */
    if (ran)
        pthread_cond_signal(&p->wake); /* there may be more: pass it on */
}

static long long
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/* Unlinks the queued tasks past their deadline into *out (lock held);
 * returns the earliest deadline still pending, or -1 when none. */
static long long
take_expired(struct pool *p, long long now, struct pool_task **out)
{
    long long next = -1;
    struct pool_task **link = &p->head, *prev = NULL;
    while (*link) {
        struct pool_task *t = *link;
        if (t->expire && t->deadline_ms <= now) {
            *link = t->next;
            if (p->tail == t)
                p->tail = prev;
            p->queued--;
            p->tasks_expired++;
            t->next = *out;
            *out = t;
            continue;
        }
        if (t->expire && (next < 0 || t->deadline_ms < next))
            next = t->deadline_ms;
        prev = t;
        link = &t->next;
    }
    return next;
}

static void *
timer_main(void *arg)
{
    struct pool *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->stopping) {
        struct pool_task *expired = NULL;
        long long next = take_expired(p, now_ms(), &expired);
        if (expired) {
            pthread_mutex_unlock(&p->lock);
            while (expired) {
                struct pool_task *t = expired;
                expired = t->next;
                t->expire(t);
            }
            pthread_mutex_lock(&p->lock);
            continue;
        }
        if (next < 0) {
            pthread_cond_wait(&p->timer_wake, &p->lock);
        } else {
            struct timespec ts = {(time_t)(next / 1000),
                                  (long)(next % 1000) * 1000000L};
            pthread_cond_timedwait(&p->timer_wake, &p->lock, &ts);
        }
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static void *
worker_main(void *arg)
{
    struct pool *p = arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        if (p->head) {
            struct pool_task *t = p->head;
            p->head = t->next;
            if (!p->head)
                p->tail = NULL;
            p->queued--;
            p->busy++;
            pthread_mutex_unlock(&p->lock);
            t->run(t);
            pthread_mutex_lock(&p->lock);
            p->busy--;
            p->tasks_run++;
            continue;
        }
        if (job_work_due(p)) {
            run_job(p);
            continue;
        }
        if (p->stopping && p->queued == 0)
            break;
        pthread_cond_wait(&p->wake, &p->lock);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

pool *
pool_create(const struct pool_settings *s, struct cf_error *err)
{
    if (!s || s->workers < 1 || s->queue_max < 0 || s->job_workers < 0 ||
        s->job_workers > s->workers) {
        CF_ERROR(err, CF_EINVAL, "pool: bad settings");
        return NULL;
    }
    struct pool *p = calloc(1, sizeof *p);
    if (!p) {
        CF_ERROR(err, CF_ENOMEM, "pool: out of memory");
        return NULL;
    }
    p->threads = calloc((size_t)s->workers, sizeof *p->threads);
    if (!p->threads) {
        free(p);
        CF_ERROR(err, CF_ENOMEM, "pool: out of memory");
        return NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&p->timer_wake, &ca);
    pthread_condattr_destroy(&ca);
    p->queue_max = s->queue_max;
    p->job_workers = s->job_workers       ? s->job_workers
                     : s->workers > 1     ? s->workers - 1
                                          : 1;
    p->job_fn = s->job_fn;
    p->job_ctx = s->job_ctx;
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    if (pthread_attr_setstacksize(&attr, s->stack_bytes) != 0) {
        pthread_attr_destroy(&attr);
        pool_destroy(p);
        CF_ERROR(err, CF_EINVAL, "pool: stack size %zu refused",
                 s->stack_bytes);
        return NULL;
    }
    for (int k = 0; k < s->workers; k++) {
        if (pthread_create(&p->threads[k], &attr, worker_main, p) != 0) {
            pthread_attr_destroy(&attr);
            pool_destroy(p);
            CF_ERROR(err, CF_EIO, "pool: cannot start worker %d", k);
            return NULL;
        }
        p->n_threads++;
    }
    if (pthread_create(&p->timer, &attr, timer_main, p) != 0) {
        pthread_attr_destroy(&attr);
        pool_destroy(p);
        CF_ERROR(err, CF_EIO, "pool: cannot start the timer thread");
        return NULL;
    }
    p->timer_started = true;
    pthread_attr_destroy(&attr);
    return p;
}

enum cf_status
pool_reserve(pool *p)
{
    enum cf_status st = CF_OK;
    pthread_mutex_lock(&p->lock);
    if (p->stopping)
        st = CF_EINVAL;
    else if (p->queued >= p->queue_max + (p->n_threads - p->busy))
        st = CF_ELIMIT; /* idle workers take tasks at once: they count */
    else
        p->queued++;
    pthread_mutex_unlock(&p->lock);
    return st;
}

void
pool_submit_reserved(pool *p, struct pool_task *t)
{
    t->next = NULL;
    bool expires = t->expire != NULL; /* t is a worker's once unlocked */
    pthread_mutex_lock(&p->lock);
    if (p->tail)
        p->tail->next = t;
    else
        p->head = t;
    p->tail = t;
    pthread_mutex_unlock(&p->lock);
    pthread_cond_signal(&p->wake); /* after unlocking: the woken worker
                                    * need not wait for the mutex */
    if (expires)
        pthread_cond_signal(&p->timer_wake);
}

void
pool_unreserve(pool *p)
{
    pthread_mutex_lock(&p->lock);
    p->queued--;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
}

void
pool_notify_jobs(pool *p)
{
    pthread_mutex_lock(&p->lock);
    p->job_gen++;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
}

void
pool_stop_jobs(pool *p)
{
    pthread_mutex_lock(&p->lock);
    p->jobs_stopped = true;
    pthread_mutex_unlock(&p->lock);
}

void
pool_get_stats(pool *p, struct pool_stats *out)
{
    pthread_mutex_lock(&p->lock);
    out->workers = p->n_threads;
    out->busy = p->busy;
    out->busy_tasks = p->busy - p->in_jobs;
    out->queued = p->queued;
    out->queue_max = p->queue_max;
    out->tasks_run = p->tasks_run;
    out->tasks_expired = p->tasks_expired;
    pthread_mutex_unlock(&p->lock);
}

void
pool_shutdown(pool *p)
{
    pthread_mutex_lock(&p->lock);
    p->stopping = true;
    pthread_cond_broadcast(&p->wake);
    pthread_cond_broadcast(&p->timer_wake);
    pthread_mutex_unlock(&p->lock);
    for (int k = 0; k < p->n_threads; k++) /* only this thread writes it */
        pthread_join(p->threads[k], NULL);
    /* joined: a second shutdown has nothing to wait for (under the lock:
     * pool_get_stats reads it, e.g. for a /metrics request still being
     * answered during the shutdown) */
    pthread_mutex_lock(&p->lock);
    p->n_threads = 0;
    pthread_mutex_unlock(&p->lock);
    if (p->timer_started)
        pthread_join(p->timer, NULL);
    p->timer_started = false;
}

void
pool_destroy(pool *p)
{
    if (!p)
        return;
    pool_shutdown(p);
    pthread_cond_destroy(&p->wake);
    pthread_cond_destroy(&p->timer_wake);
    pthread_mutex_destroy(&p->lock);
    free(p->threads);
    free(p);
}
