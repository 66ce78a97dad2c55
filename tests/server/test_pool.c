/*
 * test_pool.c - the worker pool: every submitted task runs exactly once,
 * admission refuses exactly when the queue and the idle workers are
 * taken, job pulls stop when the callback finds nothing and resume on
 * notify, job_workers caps concurrent pulls (by default one worker
 * fewer than there are, so a synchronous task finds one free while jobs
 * run), a queued task past its deadline is expired by the timer while
 * every worker is busy (and never run), and destroy drains the queue.
 */
#include "server/pool.h"

#include "tests/check.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <time.h>

static void
sleep_ms(int ms)
{
    struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

struct counted {
    struct pool_task task;
    atomic_int *runs;
    int hold_ms;
};

static void
count_run(struct pool_task *t)
{
    struct counted *c = (struct counted *)(void *)t;
    if (c->hold_ms)
        sleep_ms(c->hold_ms);
    atomic_fetch_add(c->runs, 1);
}

static struct pool *
make_pool(int workers, int job_workers, int queue_max, pool_job_fn fn,
          void *ctx)
{
    struct pool_settings s = {workers, job_workers, queue_max,
                              (size_t)1 << 20, fn, ctx};
    struct cf_error err;
    cf_error_init(&err);
    struct pool *p = pool_create(&s, &err);
    CHECK(p != NULL, "pool_create: %s", err.msg);
    return p;
}

static void
test_every_task_runs_once(void)
{
    enum { N = 2000 };
    static struct counted tasks[N];
    atomic_int runs = 0;
    struct pool *p = make_pool(4, 0, N, NULL, NULL);
    int refused = 0;
    for (int k = 0; k < N; k++) {
        tasks[k].task.run = count_run;
        tasks[k].runs = &runs;
        tasks[k].hold_ms = 0;
        if (pool_reserve(p) != CF_OK) {
            refused++;
            continue;
        }
        pool_submit_reserved(p, &tasks[k].task);
    }
    pool_destroy(p); /* drains */
    CHECK(refused == 0, "%d of %d refused with room for all", refused, N);
    CHECK(atomic_load(&runs) == N, "%d runs for %d tasks", atomic_load(&runs),
          N);
}

static void
test_admission(void)
{
    /* 2 workers, 3 waiting: 5 slots while the workers are held busy */
    atomic_int runs = 0;
    struct pool *p = make_pool(2, 0, 3, NULL, NULL);
    static struct counted tasks[8];
    int accepted = 0;
    for (int k = 0; k < 8; k++) {
        tasks[k].task.run = count_run;
        tasks[k].runs = &runs;
        tasks[k].hold_ms = 200;
        if (pool_reserve(p) == CF_OK) {
            pool_submit_reserved(p, &tasks[k].task);
            accepted++;
            if (k < 2)
                sleep_ms(30); /* let the workers pick the first two up */
        }
    }
    CHECK(accepted == 5, "accepted %d with 2 workers + 3 queue slots",
          accepted);
    struct pool_stats st;
    pool_get_stats(p, &st);
    CHECK(st.busy == 2 && st.queued == 3, "busy %d queued %d", st.busy,
          st.queued);
    /* a reservation given back frees its slot */
    pool_destroy(p);
    CHECK(atomic_load(&runs) == 5, "%d of 5 ran", atomic_load(&runs));

    p = make_pool(1, 0, 0, NULL, NULL);
    CHECK(pool_reserve(p) == CF_OK, "idle worker: first reservation");
    CHECK(pool_reserve(p) == CF_ELIMIT, "queue 0: second refused");
    pool_unreserve(p);
    CHECK(pool_reserve(p) == CF_OK, "slot given back is reusable");
    pool_unreserve(p);
    pool_destroy(p);
}

/* A job source with a fixed number of variants. */
struct source {
    atomic_int left;      /* variants still queued */
    atomic_int pulls;     /* callback calls */
    atomic_int inside;    /* callbacks running now */
    atomic_int max_inside; /* most at once */
    int hold_ms;          /* work per variant */
};

static bool
pull(void *ctx)
{
    struct source *s = ctx;
    atomic_fetch_add(&s->pulls, 1);
    int in = atomic_fetch_add(&s->inside, 1) + 1;
    int m = atomic_load(&s->max_inside);
    while (in > m && !atomic_compare_exchange_weak(&s->max_inside, &m, in)) {
    }
    bool ran = false;
    int left = atomic_load(&s->left);
    while (left > 0 && !atomic_compare_exchange_weak(&s->left, &left,
                                                     left - 1)) {
    }
    if (left > 0) {
        sleep_ms(s->hold_ms);
        ran = true;
    }
    atomic_fetch_sub(&s->inside, 1);
    return ran;
}

static void
test_job_pulls(void)
{
    struct source s;
    atomic_init(&s.left, 0);
    atomic_init(&s.pulls, 0);
    atomic_init(&s.inside, 0);
    atomic_init(&s.max_inside, 0);
    s.hold_ms = 5;
    struct pool *p = make_pool(4, 2, 4, pull, &s);
    sleep_ms(50);
    CHECK(atomic_load(&s.pulls) == 0, "no pull before a notify (%d)",
          atomic_load(&s.pulls));
    atomic_store(&s.left, 40);
    pool_notify_jobs(p);
    for (int k = 0; k < 400 && atomic_load(&s.left) > 0; k++)
        sleep_ms(5);
    sleep_ms(50);
    CHECK(atomic_load(&s.left) == 0, "%d variants left", atomic_load(&s.left));
    CHECK(atomic_load(&s.max_inside) <= 2, "job_workers 2, %d at once",
          atomic_load(&s.max_inside));
    CHECK(atomic_load(&s.max_inside) == 2, "both job workers used (%d)",
          atomic_load(&s.max_inside));
    int pulls = atomic_load(&s.pulls);
    sleep_ms(100);
    CHECK(atomic_load(&s.pulls) == pulls, "idle after an empty pull (%d -> "
          "%d)", pulls, atomic_load(&s.pulls));
    pool_stop_jobs(p);
    atomic_store(&s.left, 5);
    pool_notify_jobs(p);
    sleep_ms(100);
    CHECK(atomic_load(&s.left) == 5, "no pulls after pool_stop_jobs");
    pool_destroy(p);
}

static void
test_bad_settings(void)
{
    struct cf_error err;
    cf_error_init(&err);
    struct pool_settings s = {0, 0, 1, (size_t)1 << 20, NULL, NULL};
    CHECK(pool_create(&s, &err) == NULL && err.code == CF_EINVAL,
          "0 workers refused");
    struct pool_settings t = {2, 3, 1, (size_t)1 << 20, NULL, NULL};
    CHECK(pool_create(&t, &err) == NULL, "job_workers > workers refused");
    pool_destroy(NULL);
}

/* A task that holds its worker until *gate is set. */
struct gated {
    struct pool_task task;
    atomic_int *gate;
    atomic_int runs, expiries;
};

static void
gated_run(struct pool_task *t)
{
    struct gated *g = (struct gated *)(void *)t;
    for (int k = 0; k < 2000 && g->gate && !atomic_load(g->gate); k++)
        sleep_ms(5);
    atomic_fetch_add(&g->runs, 1);
}

static void
gated_expire(struct pool_task *t)
{
    struct gated *g = (struct gated *)(void *)t;
    atomic_fetch_add(&g->expiries, 1);
}

static long long
mono_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

static void
test_expiry(void)
{
    atomic_int gate = 0;
    struct gated busy = {{gated_run, NULL, 0, NULL}, &gate, 0, 0};
    struct gated late = {{gated_run, gated_expire, 0, NULL}, NULL, 0, 0};
    struct pool *p = make_pool(1, 0, 4, NULL, NULL);
    CHECK(pool_reserve(p) == CF_OK, "first reservation");
    pool_submit_reserved(p, &busy.task);
    CHECK(pool_reserve(p) == CF_OK, "second reservation");
    late.task.deadline_ms = mono_ms() + 50;
    pool_submit_reserved(p, &late.task);
    for (int k = 0; k < 2000 && !atomic_load(&late.expiries); k++)
        sleep_ms(5);
    CHECK(atomic_load(&late.expiries) == 1 && atomic_load(&busy.runs) == 0,
          "expired while the worker was held: %d expiries, busy ran %d",
          atomic_load(&late.expiries), atomic_load(&busy.runs));
    struct pool_stats st;
    pool_get_stats(p, &st);
    CHECK(st.queued == 0 && st.tasks_expired == 1,
          "queue %d, expired %lld after the expiry", st.queued,
          st.tasks_expired);
    atomic_store(&gate, 1);
    pool_destroy(p);
    CHECK(atomic_load(&late.runs) == 0 && atomic_load(&busy.runs) == 1,
          "the expired task never ran (%d), the other once (%d)",
          atomic_load(&late.runs), atomic_load(&busy.runs));
}

static void
test_default_keeps_a_worker(void)
{
    struct source s;
    atomic_init(&s.left, 4);
    atomic_init(&s.pulls, 0);
    atomic_init(&s.inside, 0);
    atomic_init(&s.max_inside, 0);
    s.hold_ms = 300;
    struct pool *p = make_pool(2, 0, 4, pull, &s);
    pool_notify_jobs(p);
    for (int k = 0; k < 400 && atomic_load(&s.inside) == 0; k++)
        sleep_ms(5);
    atomic_int runs = 0;
    struct counted c = {{count_run, NULL, 0, NULL}, &runs, 0};
    CHECK(pool_reserve(p) == CF_OK, "reservation while a job runs");
    pool_submit_reserved(p, &c.task);
    for (int k = 0; k < 400 && atomic_load(&runs) == 0; k++)
        sleep_ms(1);
    int left = atomic_load(&s.left);
    CHECK(atomic_load(&runs) == 1 && left >= 2,
          "the task ran while variants were left (%d left)", left);
    pool_destroy(p);
    CHECK(atomic_load(&s.max_inside) == 1,
          "2 workers, default job_workers: %d in jobs at once",
          atomic_load(&s.max_inside));
}

int
main(void)
{
    test_every_task_runs_once();
    test_admission();
    test_job_pulls();
    test_expiry();
    test_default_keeps_a_worker();
    test_bad_settings();
    return check_summary("test_pool");
}
