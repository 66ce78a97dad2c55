/*
 * jobs.c - job variants on the worker pool, the group-committing result
 * writer, and the janitor (see jobs.h).
 *
 * A variant's input was validated when the job was accepted, so parsing
 * here fails only on a damaged store row; it is still handled as a failed
 * variant with a problem document, never a crash. The result is written
 * through finish_batch, which refuses when the lease was lost (the job
 * was cancelled, or the variant was reclaimed after this daemon stalled),
 * so a variant has one result however often it ran.
 *
 * Group commit: workers do not write results themselves. They hand each
 * finished variant to the writer thread, which commits what has arrived
 * in one transaction once JOBS_COMMIT_COUNT are waiting or the oldest
 * has waited JOBS_COMMIT_WINDOW_MS, so one disk sync covers many
 * variants. Nothing is acknowledged before its commit: a job reads
 * succeeded only when the transaction holding its last result is on
 * disk, and a result lost in a crash before its commit leaves the variant
 * running under a lease that expires, so it runs again. Claims are
 * grouped the same way: a few variants per job worker are claimed ahead
 * in one transaction into a cache that all workers take from.
 *
 * Locks: jobs->lock guards the pending results; jobs->claim_lock the
 * claim cache. Neither is held during a store call except claim_lock
 * while refilling (so only one worker claims), and neither is taken under
 * the other.
 */
#include "server/jobs.h"

#include "api/airfoil_json.h"
#include "api/recipe.h"
#include "server/store_z.h"
#include "server/work.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Commit when this many results wait ... */
#define JOBS_COMMIT_COUNT 64
/* ... or the oldest has waited this long. */
#define JOBS_COMMIT_WINDOW_MS 3
/* Results waiting for the writer before workers wait for room. */
#define JOBS_PENDING_MAX 512
/* The claim cache. A worker that finds it empty claims one variant per
 * job worker in one transaction (any job: a worker is free). After each
 * commit the writer tops it up to JOBS_AHEAD claims per job worker (at
 * most JOBS_CACHE_MAX), from jobs already running only, so that a job
 * waiting behind others is not claimed ahead (it would read running
 * with no variant running), and workers seldom wait for a claim behind
 * a commit. Few, so that a study spreads over every daemon sharing a
 * store. */
#define JOBS_AHEAD 8
#define JOBS_CACHE_MAX 64
/* Retry pause of a failed commit: doubles from the first to the cap. */
#define JOBS_RETRY_FIRST_MS 10
#define JOBS_RETRY_CAP_MS 1000

_Static_assert(JOBS_COMMIT_COUNT <= STORE_FINISH_BATCH_MAX &&
                   JOBS_CACHE_MAX <= STORE_CLAIM_BATCH_MAX,
               "batches within the store's limits");

/* One finished variant on its way to the store. Strings owned. */
struct jobs_done {
    char job_id[STORE_ID_SIZE];
    int variant, attempt;
    bool ok;
    char *summary, *error;
    unsigned char *packed;      /* the deflated document (succeeded) */
    size_t packed_len, document_len;
    double ms; /* run time, for the log */
};

struct jobs {
    struct server *srv;
    pthread_mutex_t lock;
    pthread_cond_t more;           /* results arrived, or stop */
    pthread_cond_t room;           /* a batch was taken or committed */
    struct jobs_done *pending;     /* [JOBS_PENDING_MAX], FIFO from 0 */
    int n_pending;                 /* in pending[] */
    int64_t oldest_ns;             /* arrival of pending[0] */
    bool writing;                  /* the writer holds a taken batch */
    bool stop;                     /* writer: commit what is left, exit */
    pthread_t writer;              /* the writer thread */
    bool started;                  /* writer is running */
    pthread_mutex_t claim_lock;    /* guards the cache below */
    struct store_claim cache[JOBS_CACHE_MAX]; /* claimed, not started */
    int cache_next, cache_n;       /* next to hand out, filled */
    int workers;                   /* job workers */
    int cache_want;                /* top-up level: JOBS_AHEAD per job
                                    * worker, 1..JOBS_CACHE_MAX */
    bool no_claims;                /* jobs_flush: the writer stops topping
                                    * up (claim_lock) */
    long long batches, results;    /* commits and results (log) */
    int64_t commit_ns;             /* time in finish_batch (log) */
};

/* Parses the stored airfoil and recipe texts of a claim. */
static bool
load_claim(const struct store_claim *c, struct airfoil_json_airfoil *af,
           struct recipe *recipe, struct work_output *out)
{
    struct cf_error err;
    cf_error_init(&err);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    cJSON *a = NULL, *r = NULL;
    bool ok = false;
    if (airfoil_json_doc_parse(c->airfoil, strlen(c->airfoil), &a, &err) !=
            CF_OK ||
        airfoil_json_doc_parse(c->recipe, strlen(c->recipe), &r, &err) !=
            CF_OK) {
        snprintf(out->detail, sizeof out->detail, "stored input: %s",
                 err.msg);
    } else if (airfoil_json_parse(a, "/airfoil", af, &errs) != CF_OK ||
               recipe_parse(r, "/recipe", recipe, &errs) != CF_OK) {
        snprintf(out->detail, sizeof out->detail, "stored input: %.100s: "
                 "%.180s", errs.count ? errs.e[0].pointer : "",
                 errs.count ? errs.e[0].message : "invalid");
    } else {
        ok = true;
    }
    if (!ok) {
        out->ok = false;
        out->kind = PROBLEM_INTERNAL;
    }
    cJSON_Delete(a);
    cJSON_Delete(r);
    return ok;
}

/* The problem document of a failed variant. */
static char *
variant_problem(const struct store_claim *c, const struct work_output *out)
{
    char instance[96];
    snprintf(instance, sizeof instance, "/v1/jobs/%s/variants/%d",
             c->job_id, c->variant);
    char *doc = NULL;
    size_t len = 0;
    if (problem_write(out->kind, out->detail, instance, NULL, NULL, &doc,
                      &len, NULL) != CF_OK)
        return NULL;
    return doc;
}

static void
log_variant(struct server *srv, const struct jobs_done *d, bool written)
{
    struct log_field f[] = {
        log_str("job", d->job_id),
        log_int("variant", d->variant),
        log_int("attempt", d->attempt),
        log_str("outcome", d->ok ? "ok" : "failed"),
        log_str("written", written ? "yes" : "no (lease lost or cancelled)"),
        log_num("ms", d->ms)};
    log_write(&srv->log, LOG_INFO, "variant", (int)(sizeof f / sizeof f[0]),
              f);
}

static void
done_clear(struct jobs_done *d)
{
    free(d->summary);
    free(d->packed);
    free(d->error);
    memset(d, 0, sizeof *d);
}

/* Queues a finished variant for the writer (waits while the queue is
 * full). Takes the strings of d. */
static void
hand_over(struct jobs *jb, struct jobs_done *d)
{
    pthread_mutex_lock(&jb->lock);
    while (jb->n_pending == JOBS_PENDING_MAX)
        pthread_cond_wait(&jb->room, &jb->lock);
    if (jb->n_pending == 0)
        jb->oldest_ns = server_now_ns();
    jb->pending[jb->n_pending++] = *d;
    if (jb->n_pending == 1 || jb->n_pending == JOBS_COMMIT_COUNT)
        pthread_cond_signal(&jb->more);
    pthread_mutex_unlock(&jb->lock);
    memset(d, 0, sizeof *d);
}

static void
run_claim(struct server *srv, const struct store_claim *c)
{
    int64_t t0 = server_now_ns();
    struct airfoil_json_airfoil af;
    airfoil_json_init(&af);
    struct recipe recipe;
    memset(&recipe, 0, sizeof recipe);
    struct work_output out;
    memset(&out, 0, sizeof out);
    if (load_claim(c, &af, &recipe, &out))
        work_execute(&af, &recipe, WORK_VARIANT,
                     server_now_ms() + srv->cfg.job_deadline_ms, &out);
    airfoil_json_clear(&af);
    if (out.stopped) { /* drain deadline: the lease release gives it back */
        struct log_field f[] = {
            log_str("job", c->job_id), log_int("variant", c->variant),
            log_int("attempt", c->attempt),
            log_num("ms", (double)(server_now_ns() - t0) * 1e-6)};
        log_write(&srv->log, LOG_INFO, "variant_stopped",
                  (int)(sizeof f / sizeof f[0]), f);
        work_output_clear(&out);
        return;
    }
    struct jobs_done d;
    memset(&d, 0, sizeof d);
    snprintf(d.job_id, sizeof d.job_id, "%s", c->job_id);
    d.variant = c->variant;
    d.attempt = c->attempt;
    d.ok = out.ok && out.summary && out.body;
    if (d.ok) {
        struct cf_error err;
        cf_error_init(&err);
        d.document_len = out.len;
        if (store_z_pack(out.body, out.len, &d.packed, &d.packed_len,
                         &err) != CF_OK) {
            d.ok = out.ok = false;
            out.kind = PROBLEM_INTERNAL;
            snprintf(out.detail, sizeof out.detail, "%s", err.msg);
        } else {
            d.summary = out.summary; /* taken over from out */
            out.summary = NULL;
        }
    }
    if (!d.ok) {
        if (out.ok) { /* no document: treat as an internal failure */
            out.ok = false;
            out.kind = PROBLEM_INTERNAL;
            snprintf(out.detail, sizeof out.detail, "no result document");
        }
        d.error = variant_problem(c, &out);
    }
    work_output_clear(&out);
    d.ms = (double)(server_now_ns() - t0) * 1e-6;
    if (!d.ok && !d.error) { /* out of memory for the problem text */
        struct log_field f = log_str("message", "cannot write the problem");
        log_write(&srv->log, LOG_ERROR, "variant_lost", 1, &f);
        return; /* the lease expires and the variant runs again */
    }
    hand_over(srv->jobs, &d);
}

/* Claims up to want variants into the cache after its live entries
 * (claim_lock held). */
static void
refill_locked(struct server *srv, int want, bool started_only)
{
    struct jobs *jb = srv->jobs;
    int live = jb->cache_n - jb->cache_next;
    if (jb->cache_next > 0) { /* move the live ones to the front */
        memmove(jb->cache, jb->cache + jb->cache_next,
                (size_t)live * sizeof jb->cache[0]);
        for (int i = live; i < jb->cache_n; i++)
            store_claim_init(&jb->cache[i]);
        jb->cache_next = 0;
        jb->cache_n = live;
    }
    if (want > jb->cache_want - live)
        want = jb->cache_want - live;
    if (want < 1)
        return;
    struct cf_error err;
    cf_error_init(&err);
    int n = 0;
    if (srv->ops->claim_batch(srv->store, srv->owner, server_wall_ms(),
                              srv->cfg.lease_ms, want, started_only,
                              jb->cache + live, &n, &err) != CF_OK) {
        atomic_store(&srv->store_failed, true);
        struct log_field f = log_str("message", err.msg);
        log_write(&srv->log, LOG_ERROR, "store_claim_failed", 1, &f);
        return;
    }
    jb->cache_n = live + n;
}

/* Takes the next cached claim into *out, refilling the cache with one
 * claim transaction when it is empty. False when nothing is queued or
 * the store failed. */
static bool
next_claim(struct server *srv, struct store_claim *out)
{
    struct jobs *jb = srv->jobs;
    bool got = false;
    pthread_mutex_lock(&jb->claim_lock);
    if (jb->cache_next == jb->cache_n)
        refill_locked(srv, jb->workers, false);
    if (jb->cache_next < jb->cache_n) {
        *out = jb->cache[jb->cache_next];
        store_claim_init(&jb->cache[jb->cache_next]);
        jb->cache_next++;
        got = true;
    }
    pthread_mutex_unlock(&jb->claim_lock);
    return got;
}

/* The writer's top-up after a commit: the claim transaction does not wait
 * for the disk (store.h), so it is short. */
static void
top_up(struct server *srv)
{
    struct jobs *jb = srv->jobs;
    pthread_mutex_lock(&jb->claim_lock);
    if (!jb->no_claims && jb->cache_n - jb->cache_next < jb->cache_want)
        refill_locked(srv, jb->cache_want, true);
    pthread_mutex_unlock(&jb->claim_lock);
}

bool
jobs_run_one(void *ctx)
{
    struct server *srv = ctx;
    struct store_claim c;
    store_claim_init(&c);
    if (!next_claim(srv, &c))
        return false;
    atomic_fetch_add(&srv->metrics.variant_attempts, 1);
    run_claim(srv, &c);
    store_claim_clear(&c);
    return true;
}

/* Commits batch[0..n) until it is written, retrying with a capped
 * backoff while the store fails; gives up only when stopping (the
 * variants stay leased to this daemon, whose release_owner or lease
 * expiry queues them again). */
static void
commit_batch(struct jobs *jb, struct jobs_done *batch,
             struct store_finish *fin, bool *written, int n)
{
    struct server *srv = jb->srv;
    for (int i = 0; i < n; i++)
        fin[i] = (struct store_finish){batch[i].job_id,
                                       batch[i].variant,
                                       srv->owner,
                                       batch[i].ok,
                                       batch[i].summary,
                                       NULL,
                                       batch[i].error,
                                       batch[i].packed,
                                       batch[i].packed_len,
                                       batch[i].document_len,
                                       batch[i].attempt};
    int pause = JOBS_RETRY_FIRST_MS;
    for (;;) {
        struct cf_error err;
        cf_error_init(&err);
        if (srv->ops->finish_batch(srv->store, fin, n, server_wall_ms(),
                                   written, &err) == CF_OK)
            break;
        atomic_store(&srv->store_failed, true);
        struct log_field f[] = {log_str("message", err.msg),
                                log_int("results", n)};
        log_write(&srv->log, LOG_ERROR, "store_finish_failed", 2, f);
        pthread_mutex_lock(&jb->lock);
        bool stop = jb->stop;
        pthread_mutex_unlock(&jb->lock);
        if (stop) {
            for (int i = 0; i < n; i++)
                written[i] = false;
            return;
        }
        struct timespec ts = {pause / 1000, (long)(pause % 1000) * 1000000L};
        nanosleep(&ts, NULL);
        pause = pause * 2 > JOBS_RETRY_CAP_MS ? JOBS_RETRY_CAP_MS : pause * 2;
    }
    atomic_store(&srv->store_failed, false);
}

/* Waits (lock held) until a batch is due: enough results, the window of
 * the oldest passed, or stop. */
static void
wait_batch(struct jobs *jb)
{
    while (jb->n_pending == 0 && !jb->stop)
        pthread_cond_wait(&jb->more, &jb->lock);
    int64_t due = jb->oldest_ns + (int64_t)JOBS_COMMIT_WINDOW_MS * 1000000;
    while (jb->n_pending > 0 && jb->n_pending < JOBS_COMMIT_COUNT &&
           !jb->stop && server_now_ns() < due) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        int64_t left = due - server_now_ns();
        ts.tv_nsec += (long)(left > 0 ? left : 0);
        while (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&jb->more, &jb->lock, &ts);
    }
}

static void *
writer_main(void *arg)
{
    struct jobs *jb = arg;
    struct jobs_done batch[JOBS_COMMIT_COUNT];
    struct store_finish fin[JOBS_COMMIT_COUNT];
    bool written[JOBS_COMMIT_COUNT];
    pthread_mutex_lock(&jb->lock);
    for (;;) {
        wait_batch(jb);
        if (jb->n_pending == 0 && jb->stop)
            break;
        int n = jb->n_pending < JOBS_COMMIT_COUNT ? jb->n_pending
                                                  : JOBS_COMMIT_COUNT;
        memcpy(batch, jb->pending, (size_t)n * sizeof batch[0]);
        jb->n_pending -= n;
        memmove(jb->pending, jb->pending + n,
                (size_t)jb->n_pending * sizeof jb->pending[0]);
        jb->oldest_ns = server_now_ns();
        jb->writing = true;
        pthread_cond_broadcast(&jb->room);
        pthread_mutex_unlock(&jb->lock);
        int64_t c0 = server_now_ns();
        commit_batch(jb, batch, fin, written, n);
        int64_t c1 = server_now_ns();
        top_up(jb->srv);
        for (int i = 0; i < n; i++) {
            log_variant(jb->srv, &batch[i], written[i]);
            done_clear(&batch[i]);
        }
        pthread_mutex_lock(&jb->lock);
        jb->writing = false;
        jb->batches++;
        jb->results += n;
        jb->commit_ns += c1 - c0;
        pthread_cond_broadcast(&jb->room);
    }
    pthread_mutex_unlock(&jb->lock);
    return NULL;
}

enum cf_status
jobs_create(struct server *srv, struct cf_error *err)
{
    struct jobs *jb = calloc(1, sizeof *jb);
    if (jb)
        jb->pending = calloc(JOBS_PENDING_MAX, sizeof *jb->pending);
    if (!jb || !jb->pending) {
        free(jb);
        return CF_ERROR(err, CF_ENOMEM, "cannot allocate the job writer");
    }
    jb->srv = srv;
    int workers = srv->cfg.job_workers ? srv->cfg.job_workers
                                       : srv->cfg.workers;
    jb->workers = workers < 1 ? 1 : workers;
    if (jb->workers > JOBS_CACHE_MAX)
        jb->workers = JOBS_CACHE_MAX;
    jb->cache_want = workers * JOBS_AHEAD;
    if (jb->cache_want < 1)
        jb->cache_want = 1;
    if (jb->cache_want > JOBS_CACHE_MAX)
        jb->cache_want = JOBS_CACHE_MAX;
    pthread_mutex_init(&jb->lock, NULL);
    pthread_mutex_init(&jb->claim_lock, NULL);
    pthread_cond_init(&jb->more, NULL);
    pthread_cond_init(&jb->room, NULL);
    for (int i = 0; i < JOBS_CACHE_MAX; i++)
        store_claim_init(&jb->cache[i]);
    srv->jobs = jb;
    if (pthread_create(&jb->writer, NULL, writer_main, jb) != 0) {
        jobs_destroy(srv);
        return CF_ERROR(err, CF_EIO, "cannot start the job writer thread");
    }
    jb->started = true;
    return CF_OK;
}

bool
jobs_flush(struct server *srv, int64_t end_ms)
{
    struct jobs *jb = srv->jobs;
    bool done = true;
    if (!jb)
        return true;
    pthread_mutex_lock(&jb->claim_lock);
    for (int i = 0; i < JOBS_CACHE_MAX; i++)
        store_claim_clear(&jb->cache[i]); /* release_owner requeues them */
    jb->cache_next = jb->cache_n = 0;
    jb->no_claims = true;
    pthread_mutex_unlock(&jb->claim_lock);
    pthread_mutex_lock(&jb->lock);
    if (jb->n_pending > 0)
        pthread_cond_signal(&jb->more);
    while (jb->started && (jb->n_pending > 0 || jb->writing)) {
        if (server_now_ms() >= end_ms) {
            done = false;
            break;
        }
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 10 * 1000000L;
        if (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&jb->room, &jb->lock, &ts);
    }
    pthread_mutex_unlock(&jb->lock);
    return done;
}

void
jobs_destroy(struct server *srv)
{
    struct jobs *jb = srv ? srv->jobs : NULL;
    if (!jb)
        return;
    if (jb->started) {
        pthread_mutex_lock(&jb->lock);
        jb->stop = true;
        pthread_cond_signal(&jb->more);
        pthread_mutex_unlock(&jb->lock);
        pthread_join(jb->writer, NULL);
    }
    struct log_field f[] = {log_int("batches", jb->batches),
                            log_int("results", jb->results),
                            log_num("commit_ms", (double)jb->commit_ns * 1e-6)};
    log_write(&srv->log, LOG_INFO, "job_writer", 3, f);
    for (int i = 0; i < jb->n_pending; i++)
        done_clear(&jb->pending[i]);
    for (int i = 0; i < JOBS_CACHE_MAX; i++)
        store_claim_clear(&jb->cache[i]);
    pthread_cond_destroy(&jb->room);
    pthread_cond_destroy(&jb->more);
    pthread_mutex_destroy(&jb->claim_lock);
    pthread_mutex_destroy(&jb->lock);
    free(jb->pending);
    free(jb);
    srv->jobs = NULL;
}

static void
janitor_tick(struct server *srv, int64_t *next_purge)
{
    struct cf_error err;
    cf_error_init(&err);
    int64_t now = server_wall_ms();
    int reclaimed = 0, purged = 0;
    enum cf_status st =
        srv->ops->renew_leases(srv->store, srv->owner, now,
                               srv->cfg.lease_ms, &err);
    if (st == CF_OK)
        st = srv->ops->reclaim_expired(srv->store, now, &reclaimed, &err);
    if (st == CF_OK && now >= *next_purge) {
        st = srv->ops->purge_expired(srv->store, now, &purged, &err);
        *next_purge = now; /* every tick: an indexed delete of few rows */
    }
    if (st != CF_OK) {
        atomic_store(&srv->store_failed, true);
        struct log_field f = log_str("message", err.msg);
        log_write(&srv->log, LOG_ERROR, "janitor_failed", 1, &f);
        return;
    }
    if (reclaimed > 0 || purged > 0) {
        struct log_field f[] = {log_int("reclaimed", reclaimed),
                                log_int("purged", purged)};
        log_write(&srv->log, LOG_INFO, "janitor", 2, f);
    }
    pool_notify_jobs(srv->pool); /* variants queued by anyone, or freed */
}

static void *
janitor_main(void *arg)
{
    struct server *srv = arg;
    int period = srv->cfg.lease_ms / 3;
    if (period > 1000)
        period = 1000;
    int64_t next_purge = 0;
    pthread_mutex_lock(&srv->janitor_lock);
    while (!srv->janitor_stop) {
        pthread_mutex_unlock(&srv->janitor_lock);
        janitor_tick(srv, &next_purge);
        pthread_mutex_lock(&srv->janitor_lock);
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_sec += period / 1000;
        ts.tv_nsec += (long)(period % 1000) * 1000000L;
        if (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        while (!srv->janitor_stop &&
               pthread_cond_timedwait(&srv->janitor_wake, &srv->janitor_lock,
                                      &ts) != ETIMEDOUT) {
        }
    }
    pthread_mutex_unlock(&srv->janitor_lock);
    return NULL;
}

enum cf_status
jobs_janitor_start(struct server *srv, struct cf_error *err)
{
    pthread_mutex_init(&srv->janitor_lock, NULL);
    pthread_cond_init(&srv->janitor_wake, NULL);
    srv->janitor_stop = false;
    if (pthread_create(&srv->janitor, NULL, janitor_main, srv) != 0)
        return CF_ERROR(err, CF_EIO, "cannot start the janitor thread");
    srv->janitor_started = true;
    return CF_OK;
}

void
jobs_janitor_stop(struct server *srv)
{
    if (!srv->janitor_started)
        return;
    pthread_mutex_lock(&srv->janitor_lock);
    srv->janitor_stop = true;
    pthread_cond_signal(&srv->janitor_wake);
    pthread_mutex_unlock(&srv->janitor_lock);
    pthread_join(srv->janitor, NULL);
    srv->janitor_started = false;
    pthread_cond_destroy(&srv->janitor_wake);
    pthread_mutex_destroy(&srv->janitor_lock);
}
