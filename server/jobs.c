/*
 * jobs.c - job variants on the worker pool, and the janitor (see jobs.h).
 *
 * A variant's input was validated when the job was accepted, so parsing
 * here fails only on a damaged store row; it is still handled as a failed
 * variant with a problem document, never a crash. The result is written
 * through finish_variant, which refuses when the lease was lost (the job
 * was cancelled, or the variant was reclaimed after this daemon stalled),
 * so a variant has one result however often it ran.
 */
#include "server/jobs.h"

#include "api/airfoil_json.h"
#include "api/recipe.h"
#include "server/work.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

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
log_variant(struct server *srv, const struct store_claim *c, bool ok,
            bool written, double ms)
{
    struct log_field f[] = {
        log_str("job", c->job_id),
        log_int("variant", c->variant),
        log_int("attempt", c->attempt),
        log_str("outcome", ok ? "ok" : "failed"),
        log_str("written", written ? "yes" : "no (lease lost or cancelled)"),
        log_num("ms", ms)};
    log_write(&srv->log, LOG_INFO, "variant", (int)(sizeof f / sizeof f[0]),
              f);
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
        log_variant(srv, c, false, false,
                    (double)(server_now_ns() - t0) * 1e-6);
        work_output_clear(&out);
        return;
    }
    char *problem = out.ok ? NULL : variant_problem(c, &out);
    bool written = false;
    struct cf_error err;
    cf_error_init(&err);
    if (srv->ops->finish_variant(srv->store, c->job_id, c->variant,
                                 srv->owner, out.ok, out.summary, out.body,
                                 problem, server_wall_ms(), &written,
                                 &err) != CF_OK) {
        atomic_store(&srv->store_failed, true);
        struct log_field f = log_str("message", err.msg);
        log_write(&srv->log, LOG_ERROR, "store_finish_failed", 1, &f);
    }
    log_variant(srv, c, out.ok, written,
                (double)(server_now_ns() - t0) * 1e-6);
    free(problem);
    work_output_clear(&out);
}

bool
jobs_run_one(void *ctx)
{
    struct server *srv = ctx;
    struct store_claim c;
    store_claim_init(&c);
    bool claimed = false;
    struct cf_error err;
    cf_error_init(&err);
    if (srv->ops->claim_next(srv->store, srv->owner, server_wall_ms(),
                             srv->cfg.lease_ms, &c, &claimed,
                             &err) != CF_OK) {
        atomic_store(&srv->store_failed, true);
        struct log_field f = log_str("message", err.msg);
        log_write(&srv->log, LOG_ERROR, "store_claim_failed", 1, &f);
        return false;
    }
    atomic_store(&srv->store_failed, false);
    if (!claimed)
        return false;
    atomic_fetch_add(&srv->metrics.variant_attempts, 1);
    run_claim(srv, &c);
    store_claim_clear(&c);
    return true;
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
