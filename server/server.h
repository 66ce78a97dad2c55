/*
 * server.h - the daemon's one process state (struct server), created in
 * main.c and passed by pointer to every server/ module, and the per-
 * request state (struct request) that lives from a request's first byte
 * to libmicrohttpd's completion callback.
 *
 * Threading: the server struct is written before the threads start; after
 * that only its atomics change (draining, inflight, store_failed) and its
 * members with their own locks (pool, store). A request belongs to one
 * libmicrohttpd thread, except while suspended, when exactly one worker
 * owns it until it calls MHD_resume_connection.
 */
#ifndef CFACS_SERVER_SERVER_H
#define CFACS_SERVER_SERVER_H

#include "server/auth.h"
#include "server/config.h"
#include "server/guard.h"
#include "server/log.h"
#include "server/metrics.h"
#include "server/pool.h"
#include "server/store.h"
#include "server/tls.h"

#include <microhttpd.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#define REQUEST_ID_SIZE 65  /* up to 64 characters + NUL */

struct server {
    struct config cfg;            /* settings (read-only once running) */
    struct logger log;            /* log sink */
    struct metrics metrics;       /* counters (atomic) */
    pool *pool;                   /* workers */
    const struct store_ops *ops;  /* job store backend */
    struct store *store;          /* its handle */
    struct MHD_Daemon *mhd;       /* the HTTP daemon */
    guard *guard;                 /* its connection deadlines and budget */
    int port;                     /* bound port */
    char owner[STORE_OWNER_SIZE]; /* this instance's lease owner id */
    atomic_bool draining;         /* SIGTERM seen: no new work */
    atomic_int inflight;          /* synchronous requests queued/running */
    atomic_llong body_bytes;      /* body memory reserved by requests
                                   * (--body-memory) */
    atomic_int live;              /* requests between their first byte and
                                   * libmicrohttpd's completion callback */
    atomic_bool store_failed;     /* the last store call failed */
    char *presets;                /* GET /v1/presets body */
    size_t presets_len;           /* its length */
    pthread_t janitor;            /* lease renewal, reclaim, purge */
    bool janitor_started;         /* janitor is running */
    pthread_mutex_t janitor_lock; /* guards janitor_stop */
    pthread_cond_t janitor_wake;  /* signalled on stop */
    bool janitor_stop;            /* ask the janitor to exit */
    auth *auth;                   /* token table; NULL = no authentication
                                   * (every request is admin) */
    tls *tls;                     /* TLS credentials; NULL = plain HTTP */
    struct jobs *jobs;            /* claim cache and result writer
                                   * (jobs.c) */
};

/* Where a request is in its life. */
enum request_phase {
    PHASE_RECEIVING = 0, /* reading the body */
    PHASE_QUEUED = 1,    /* suspended, a worker owns it */
    PHASE_DONE = 2,      /* response fields filled, ready to queue */
    PHASE_SENT = 3,      /* response queued */
};

/* The response a handler or worker fills. */
struct reply {
    int status;               /* HTTP status */
    char *body;               /* malloc'd, handed to libmicrohttpd */
    size_t len;               /* its length */
    const char *content_type; /* static string */
    char location[96];        /* Location header, "" = none */
    int retry_after;          /* Retry-After seconds, 0 = none */
    bool replayed;            /* Idempotent-Replayed: true */
    const char *allow;        /* Allow header (405), NULL = none */
    char www_auth[160];       /* WWW-Authenticate (401, 403), "" = none */
    const char *cache_control; /* Cache-Control, NULL = no-store */
    const char *etag;         /* ETag header (static), NULL = none */
    const char *const *headers; /* more name, value pairs (static),
                                 * NULL-ended; NULL = none */
};

struct request;
typedef void (*request_work_fn)(struct request *rq);

struct request {
    struct server *srv;            /* the daemon */
    struct MHD_Connection *conn;   /* its connection */
    int route;                     /* route id (routes.h) */
    char method[8];                /* GET, POST, ... ("other" if long) */
    const char *url;               /* path (libmicrohttpd's, valid here) */
    char job_id[STORE_ID_SIZE + 8]; /* {id} path parameter */
    int variant;                   /* {k} path parameter */
    char request_id[REQUEST_ID_SIZE]; /* X-Request-Id */
    int64_t start_ns;              /* monotonic arrival time */
    int64_t deadline_ms;           /* monotonic ms the work must end by */
    char *body;                    /* request body so far (malloc'd) */
    size_t len, cap;               /* its bytes, allocation */
    size_t discarded;              /* bytes dropped past the limit */
    bool too_large;                /* the body passed the limit */
    size_t reserved;               /* bytes of srv->body_bytes it holds */
    size_t expect_len;             /* Content-Length, 0 when none */
    bool close_after;              /* answer with Connection: close (the
                                    * request's framing is unknown) */
    bool want_text;                /* Accept chose text/plain */
    char idem_key[STORE_IDEM_KEY_MAX + 1]; /* Idempotency-Key, "" none */
    struct auth_identity who;      /* the caller (auth.h); principal ""
                                    * with every scope without --tokens */
    enum request_phase phase;      /* see enum */
    request_work_fn work;          /* what the worker runs */
    struct pool_task task;         /* pool link */
    struct reply reply;            /* the answer */
};

/* Monotonic clock, ns and ms. */
int64_t server_now_ns(void);
int64_t server_now_ms(void);
/* Wall clock, ms since the Unix epoch. */
int64_t server_wall_ms(void);

/* Fills buf (>= 33 bytes) with 32 random hex digits. */
void server_random_hex(char *buf);

#endif /* CFACS_SERVER_SERVER_H */
