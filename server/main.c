/*
 * main.c - cfacsd: start-up, the signal loop and the SIGTERM drain.
 *
 * Start-up may exit (style.md: only start-up code in server/ does): bad
 * flags, a job store that cannot be opened, an address that cannot be
 * bound. Then the bound address is printed on stdout (one line, for
 * scripts and tests using port 0) and the main thread waits for SIGTERM or
 * SIGINT, blocked in every other thread. Drain: readyz turns 503 and new
 * work is refused, in-flight synchronous requests finish, workers stop
 * taking job variants and finish the running ones (up to the drain
 * timeout), leases still held are released, and the process exits 0.
 */
#include "api/jobspec.h"
#include "server/config.h"
#include "server/http.h"
#include "server/jobs.h"
#include "server/routes.h"
#include "server/server.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static void
log_error(struct server *srv, const char *event, const char *msg)
{
    struct log_field f = log_str("message", msg);
    log_write(&srv->log, LOG_ERROR, event, 1, &f);
}

/* Creates the parent folders of path (mkdir -p of its dirname). */
static void
make_parents(const char *path)
{
    char buf[CONFIG_PATH_SIZE];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        if (mkdir(buf, 0755) != 0 && errno != EEXIST)
            return; /* the store's open reports the real problem */
        *p = '/';
    }
}

static int
open_store(struct server *srv)
{
    struct store_settings ss;
    store_settings_default(&ss);
    ss.max_attempts = srv->cfg.max_attempts;
    ss.retention_ms = srv->cfg.retention_s * 1000;
    srv->ops = &store_sqlite_ops;
    make_parents(srv->cfg.db);
    struct cf_error err;
    cf_error_init(&err);
    if (srv->ops->open_store(srv->cfg.db, &ss, &srv->store, &err) != CF_OK) {
        log_error(srv, "store_open_failed", err.msg);
        return 1;
    }
    return 0;
}

static int
start(struct server *srv)
{
    struct cf_error err;
    cf_error_init(&err);
    metrics_init(&srv->metrics, ROUTE_COUNT, routes_names());
    snprintf(srv->owner, sizeof srv->owner, "cfacsd-");
    server_random_hex(srv->owner + 7);
    if (jobspec_presets_write(&srv->presets, &srv->presets_len, &err) !=
        CF_OK) {
        log_error(srv, "presets_failed", err.msg);
        return 1;
    }
    if (open_store(srv))
        return 1;
    struct pool_settings ps = {srv->cfg.workers, srv->cfg.job_workers,
                               srv->cfg.queue_max, srv->cfg.worker_stack,
                               jobs_run_one, srv};
    srv->pool = pool_create(&ps, &err);
    if (!srv->pool) {
        log_error(srv, "pool_failed", err.msg);
        return 1;
    }
    if (http_start(srv, &err) != CF_OK) {
        log_error(srv, "listen_failed", err.msg);
        return 1;
    }
    if (jobs_janitor_start(srv, &err) != CF_OK) {
        log_error(srv, "janitor_failed", err.msg);
        return 1;
    }
    pool_notify_jobs(srv->pool); /* jobs left queued by a previous run */
    const char *h = srv->cfg.host;
    bool v6 = strchr(h, ':') != NULL;
    printf("listening http://%s%s%s:%d\n", v6 ? "[" : "", h, v6 ? "]" : "",
           srv->port);
    fflush(stdout);
    struct log_field f[] = {log_str("host", h), log_int("port", srv->port),
                            log_int("workers", srv->cfg.workers),
                            log_str("db", srv->cfg.db),
                            log_str("owner", srv->owner)};
    log_write(&srv->log, LOG_INFO, "started", 5, f);
    return 0;
}

/* Waits until cond(srv) or the drain deadline (monotonic ms). */
static bool
wait_until(struct server *srv, bool (*cond)(struct server *), int64_t end)
{
    while (!cond(srv)) {
        if (server_now_ms() >= end)
            return false;
        struct timespec ts = {0, 10 * 1000000L};
        nanosleep(&ts, NULL);
    }
    return true;
}

static bool
no_inflight(struct server *srv)
{
    return atomic_load(&srv->inflight) == 0;
}

static bool
no_live_requests(struct server *srv)
{
    return atomic_load(&srv->live) == 0;
}

static bool
pool_idle(struct server *srv)
{
    struct pool_stats st;
    pool_get_stats(srv->pool, &st);
    return st.busy == 0 && st.queued == 0;
}

static void
drain(struct server *srv, int sig)
{
    atomic_store(&srv->draining, true);
    struct log_field f[] = {log_str("signal", sig == SIGTERM ? "SIGTERM"
                                                              : "SIGINT"),
                            log_int("inflight", atomic_load(&srv->inflight))};
    log_write(&srv->log, LOG_INFO, "draining", 2, f);
    int64_t end = server_now_ms() + srv->cfg.drain_timeout_ms;
    bool synced = wait_until(srv, no_inflight, end);
    pool_stop_jobs(srv->pool);
    bool idle = wait_until(srv, pool_idle, end);
    /* answers still being written (a slow reader) are delivered too */
    synced = wait_until(srv, no_live_requests, end) && synced;
    struct cf_error err;
    cf_error_init(&err);
    if (srv->ops->release_owner(srv->store, srv->owner, &err) != CF_OK)
        log_error(srv, "release_failed", err.msg);
    struct log_field g[] = {log_str("requests", synced ? "done" : "timeout"),
                            log_str("variants", idle ? "done" : "timeout")};
    log_write(&srv->log, LOG_INFO, "drained", 2, g);
}

static void
shutdown_server(struct server *srv)
{
    jobs_janitor_stop(srv); /* first: its tick calls pool_notify_jobs */
    if (srv->pool)
        pool_shutdown(srv->pool); /* runs what is queued; resumes them */
    http_stop(srv); /* no handler runs after this: the pool may go */
    pool_destroy(srv->pool);
    srv->pool = NULL;
    if (srv->store)
        srv->ops->close_store(srv->store);
    free(srv->presets);
}

int
main(int argc, char **argv)
{
    static struct server srv; /* the one process state (style.md rule 9) */
    config_default(&srv.cfg);
    srv.log.fd = 2;
    if (argc == 2 && !strcmp(argv[1], "--routes")) {
        routes_print(stdout);
        return 0;
    }
    bool help = false;
    struct cf_error err;
    cf_error_init(&err);
    if (config_parse(&srv.cfg, argc, argv, &help, &err) != CF_OK) {
        fprintf(stderr, "cfacsd: %s\n", err.msg);
        return 2;
    }
    if (help) {
        fputs(config_usage(), stdout);
        return 0;
    }
    srv.log.format = srv.cfg.log_format;
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set, NULL); /* inherited by every thread */
    signal(SIGPIPE, SIG_IGN);
    int rc = start(&srv);
    if (rc == 0) {
        int sig = 0;
        sigwait(&set, &sig);
        drain(&srv, sig);
    }
    shutdown_server(&srv);
    log_write(&srv.log, LOG_INFO, "stopped", 0, NULL);
    return rc;
}
