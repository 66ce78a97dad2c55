/*
 * main.c - cfacsd: start-up, the signal loop and the SIGTERM drain.
 *
 * Start-up may exit (style.md: only start-up code in server/ does): bad
 * flags, a job store that cannot be opened, an address that cannot be
 * bound. Then the bound address is printed on stdout (one line, for
 * scripts and tests using port 0) and the main thread waits for SIGTERM or
 * SIGINT (SIGHUP rereads the token file and the TLS certificate and key,
 * keeping the old ones when the new ones do not load), all three blocked
 * in every other thread. Drain: readyz turns 503 and new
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
#include "server/work.h"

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

static void
log_warn(struct server *srv, const char *event, const char *msg)
{
    struct log_field f = log_str("message", msg);
    log_write(&srv->log, LOG_WARN, event, 1, &f);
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

/* The rules on who may reach the daemon, checked before anything is
 * opened: no root without --allow-root; a non-loopback listen needs
 * --tokens (or --insecure-no-auth). The message goes to stderr. */
static int
check_policy(const struct server *srv)
{
    const struct config *c = &srv->cfg;
    if (geteuid() == 0 && !c->allow_root) {
        fprintf(stderr, "cfacsd: refusing to run as root (uid 0): run it as "
                "an unprivileged user that owns the data folder, or give "
                "--allow-root\n");
        return 1;
    }
    if (!c->tokens[0] && !config_is_loopback(c) && !c->insecure_no_auth) {
        fprintf(stderr, "cfacsd: --listen %s is not a loopback address and "
                "no --tokens file is given: anyone who can reach it could "
                "use the API. Give --tokens FILE (make tokens with `cfacsd "
                "token new NAME --scopes ...`), or --insecure-no-auth to "
                "accept that\n", c->host);
        return 1;
    }
    return 0;
}

/* Loads the token file and the TLS credentials, and says in the log how
 * the daemon is protected. */
static int
load_security(struct server *srv)
{
    struct cf_error err;
    cf_error_init(&err);
    const struct config *c = &srv->cfg;
    if (c->tokens[0]) {
        srv->auth = auth_create(c->tokens, &err);
        if (!srv->auth) {
            log_error(srv, "tokens_failed", err.msg);
            return 1;
        }
    }
    if (c->tls_cert[0]) {
        srv->tls = tls_create(c->tls_cert, c->tls_key, &err);
        if (!srv->tls) {
            log_error(srv, "tls_failed", err.msg);
            return 1;
        }
    }
    struct log_field f[] = {
        log_str("auth", srv->auth ? "tokens" : "off"),
        log_int("tokens", srv->auth ? auth_count(srv->auth) : 0),
        log_str("tls", srv->tls ? "on" : "off")};
    log_write(&srv->log, srv->auth ? LOG_INFO : LOG_WARN, "security", 3, f);
    if (!srv->auth)
        log_warn(srv, "auth_off",
                 config_is_loopback(c)
                     ? "no --tokens: authentication is off; every client "
                       "that can connect to this loopback address is admin"
                     : "--insecure-no-auth: authentication is off on a "
                       "non-loopback address; anyone who can reach it is "
                       "admin");
    else if (!srv->tls && !config_is_loopback(c))
        log_warn(srv, "plaintext_tokens",
                 "tokens travel in clear text: give --tls-cert and "
                 "--tls-key");
    return 0;
}

/* SIGHUP: rereads the token file and the TLS files; a file that does not
 * load leaves the current table or credentials in use. */
static void
reload(struct server *srv)
{
    struct cf_error err;
    cf_error_init(&err);
    if (srv->auth) {
        int n = 0;
        if (auth_reload(srv->auth, &n, &err) != CF_OK) {
            log_error(srv, "tokens_reload_failed", err.msg);
        } else {
            struct log_field f = log_int("tokens", n);
            log_write(&srv->log, LOG_INFO, "tokens_reloaded", 1, &f);
        }
    }
    cf_error_init(&err);
    if (srv->tls) {
        if (tls_reload(srv->tls, &err) != CF_OK)
            log_error(srv, "tls_reload_failed", err.msg);
        else
            log_write(&srv->log, LOG_INFO, "tls_reloaded", 0, NULL);
    }
}

static int
start(struct server *srv)
{
    struct cf_error err;
    cf_error_init(&err);
    if (load_security(srv))
        return 1;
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
    if (jobs_create(srv, &err) != CF_OK) {
        log_error(srv, "jobs_failed", err.msg);
        return 1;
    }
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
    printf("listening %s://%s%s%s:%d\n", srv->tls ? "https" : "http",
           v6 ? "[" : "", h, v6 ? "]" : "", srv->port);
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
    work_stop_at(end); /* running steps stop there, their variants are
                        * released below, not failed */
    bool synced = wait_until(srv, no_inflight, end);
    pool_stop_jobs(srv->pool);
    bool idle = wait_until(srv, pool_idle, end);
    /* answers still being written (a slow reader) are delivered too */
    synced = wait_until(srv, no_live_requests, end) && synced;
    if (!jobs_flush(srv, end)) /* results first: release requeues */
        log_error(srv, "flush_failed", "results not committed in time");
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
    jobs_destroy(srv); /* commits what the last variants handed over */
    if (srv->store)
        srv->ops->close_store(srv->store);
    free(srv->presets);
    auth_destroy(srv->auth);
    tls_destroy(srv->tls); /* after http_stop: no handshake uses it */
}

/* cfacsd token new NAME --scopes LIST: prints a new token (stdout, once)
 * and the line for the token file. Exit 0, or 2 on bad arguments. */
static int
token_command(int argc, char **argv)
{
    const char *scopes = NULL;
    if (argc == 6 && !strcmp(argv[4], "--scopes"))
        scopes = argv[5];
    else if (argc == 5 && !strncmp(argv[4], "--scopes=", 9))
        scopes = argv[4] + 9;
    if (argc < 4 || strcmp(argv[2], "new") != 0 || !scopes) {
        fprintf(stderr, "usage: cfacsd token new NAME --scopes LIST\n"
                "  LIST: comma-separated smooth, jobs:submit, jobs:read, "
                "metrics, admin\n");
        return 2;
    }
    char token[AUTH_TOKEN_LEN + 1], line[256];
    struct cf_error err;
    cf_error_init(&err);
    if (auth_token_new(argv[3], scopes, token, line, sizeof line, &err) !=
        CF_OK) {
        fprintf(stderr, "cfacsd token: %s\n", err.msg);
        return 2;
    }
    printf("token: %s\n", token);
    printf("line:  %s\n", line);
    fprintf(stderr, "Give the token to the client (it is shown only "
            "now; clients send it as Authorization: Bearer TOKEN). Add the "
            "line to the --tokens file and send the daemon SIGHUP.\n");
    return 0;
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
    if (argc == 2 && !strcmp(argv[1], "--route-scopes")) {
        routes_print_scopes(stdout);
        return 0;
    }
    if (argc >= 2 && !strcmp(argv[1], "token"))
        return token_command(argc, argv);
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
    if (check_policy(&srv))
        return 2;
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set, NULL); /* inherited by every thread */
    signal(SIGPIPE, SIG_IGN);
    int rc = start(&srv);
    if (rc == 0) {
        int sig = 0;
        while (sigwait(&set, &sig) == 0 && sig == SIGHUP)
            reload(&srv);
        drain(&srv, sig);
    }
    shutdown_server(&srv);
    log_write(&srv.log, LOG_INFO, "stopped", 0, NULL);
    return rc;
}
