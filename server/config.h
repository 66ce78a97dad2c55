/*
 * config.h - the daemon's settings: defaults, then environment variables
 * (CFACSD_<NAME>), then command-line flags (--<name>), each validated with
 * a message naming the flag. Every limit the daemon enforces is a field
 * here, so none is implicit. Plain data; no global state.
 */
#ifndef CFACS_SERVER_CONFIG_H
#define CFACS_SERVER_CONFIG_H

#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define CONFIG_MAX_ORIGINS 16   /* CORS origins kept */
#define CONFIG_ORIGIN_SIZE 256  /* bytes of one origin */
#define CONFIG_PATH_SIZE 1024   /* bytes of the database path */
#define CONFIG_MAX_HOSTS 16     /* --allowed-hosts names kept */
#define CONFIG_HOST_SIZE 256    /* bytes of one allowed host name */

enum config_log_format {
    CONFIG_LOG_TEXT = 0, /* key=value pairs */
    CONFIG_LOG_JSON = 1, /* one JSON object per line */
};

struct config {
    char host[64];               /* listen address (IPv4 dotted or ::1) */
    int port;                    /* listen port; 0 = pick a free one */
    int workers;                 /* worker threads (default: cores) */
    int job_workers;             /* of those, most running job variants */
    int io_threads;              /* libmicrohttpd threads */
    int queue_max;               /* synchronous tasks waiting, at most */
    long job_queue_max;          /* queued job variants, at most */
    char db[CONFIG_PATH_SIZE];   /* SQLite file (created if missing) */
    size_t body_max;             /* request body bytes */
    size_t body_memory;          /* body bytes held by all requests at
                                  * once (503 past it) */
    int deadline_ms;             /* synchronous request deadline */
    int job_deadline_ms;         /* one job variant's deadline */
    int connection_timeout_s;    /* idle connection timeout */
    int max_connections;         /* open connections in all (guard.h:
                                  * past it the oldest one still sending
                                  * its headers makes room) */
    int header_timeout_ms;       /* a request's headers must arrive within
                                  * this from the connection's start or
                                  * the previous answer */
    int body_timeout_ms;         /* its body within this from the end of
                                  * the headers */
    int per_ip_connections;      /* open connections per client address */
    size_t connection_memory;    /* libmicrohttpd pool bytes/connection */
    size_t worker_stack;         /* stack bytes of every worker thread */
    int lease_ms;                /* job variant lease */
    int64_t retention_s;         /* finished jobs kept this long */
    int max_attempts;            /* claims of one variant before failing */
    int drain_timeout_ms;        /* SIGTERM: wait this long for work */
    int n_origins;               /* CORS origins in use */
    char origins[CONFIG_MAX_ORIGINS][CONFIG_ORIGIN_SIZE]; /* "*" = any */
    enum config_log_format log_format; /* text or json */
    bool log_requests;           /* one line per request */
    char tokens[CONFIG_PATH_SIZE]; /* token file; "" = no authentication */
    bool insecure_no_auth;       /* allow a non-loopback listen without
                                  * tokens */
    int n_allowed_hosts;         /* names in allowed_hosts */
    char allowed_hosts[CONFIG_MAX_HOSTS][CONFIG_HOST_SIZE]; /* Host names
                                  * served besides the listen address;
                                  * "*" = any */
    char tls_cert[CONFIG_PATH_SIZE]; /* PEM certificate chain; "" = no TLS */
    char tls_key[CONFIG_PATH_SIZE];  /* PEM private key */
    bool allow_root;             /* run even as uid 0 */
};

/* Fills c with the defaults: 127.0.0.1:8080, one worker per core, queue
 * 64, data/cfacs.db, 16 MiB bodies, 30 s deadlines, 30 s connection
 * timeout, 256 connections (64 per address), 8 MiB worker stacks, 30 s
 * leases, 7 days retention, 3 attempts, text logs. */
void config_default(struct config *c);

/* Applies CFACSD_* environment variables, then argv[1..argc) flags
 * (--name value or --name=value) to c. --help sets *help and returns
 * CF_OK. Errors: CF_EINVAL naming the flag or variable and the value. */
enum cf_status config_parse(struct config *c, int argc, char **argv,
                            bool *help, struct cf_error *err) CF_WARN_UNUSED;

/* The --help text (static). */
const char *config_usage(void);

/* Whether origin is allowed by the CORS list. */
bool config_is_origin_allowed(const struct config *c, const char *origin);

/* Whether c->host is a loopback address (127.0.0.0/8 or ::1). */
bool config_is_loopback(const struct config *c);

/* Whether a Host header value (NULL: absent) may be served: its name
 * (port dropped, case ignored) is the listen address, any IP literal when
 * listening on every address (0.0.0.0, ::), "localhost" on a loopback
 * listen, or one of --allowed-hosts ("*" allows every name). An absent
 * Host (HTTP/1.0) passes. */
bool config_is_host_allowed(const struct config *c, const char *host);

#endif /* CFACS_SERVER_CONFIG_H */
