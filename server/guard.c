/*
 * guard.c - the connection guard (see guard.h): a doubly linked table of
 * open connections under one mutex, a timer thread that wakes every 50 ms
 * (CLOCK_MONOTONIC) to close the ones past their phase's deadline, and
 * the accept policy that makes room at the budget.
 *
 * A connection is shut down only while it is in the table, under the
 * mutex; libmicrohttpd removes it (notification "closed") before it
 * closes the socket, so a shutdown never reaches a reused descriptor.
 */
#include "server/guard.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>

#define TICK_MS 50 /* timer period */

enum phase { PH_HEADERS = 0, PH_BODY = 1, PH_SERVED = 2 };

struct gconn {
    int fd;                   /* its socket */
    enum phase phase;         /* see guard.h */
    long long since_ms;       /* start of the phase (monotonic) */
    bool closing;             /* shut down, waiting for libmicrohttpd */
    struct gconn *prev, *next; /* table links */
};

struct guard {
    pthread_mutex_t lock; /* guards every member below but the thread */
    pthread_cond_t wake;  /* stop */
    struct gconn *head;   /* oldest first (appended at the tail) */
    struct gconn *tail;
    int open;             /* in the table */
    bool stop;            /* ask the timer to exit */
    struct guard_settings set;
    struct guard_stats st;
    pthread_t timer;
    bool timer_started;
};

static long long
now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/* Shuts c's socket down (lock held). */
static void
close_conn(struct gconn *c)
{
    if (c->closing)
        return;
    c->closing = true;
    shutdown(c->fd, SHUT_RDWR);
}

static void *
timer_main(void *arg)
{
    struct guard *g = arg;
    pthread_mutex_lock(&g->lock);
    while (!g->stop) {
        long long now = now_ms();
        for (struct gconn *c = g->head; c; c = c->next) {
            if (c->closing)
                continue;
            if (c->phase == PH_HEADERS &&
                now - c->since_ms > g->set.header_ms) {
                close_conn(c);
                g->st.closed_headers++;
            } else if (c->phase == PH_BODY &&
                       now - c->since_ms > g->set.body_ms) {
                close_conn(c);
                g->st.closed_body++;
            }
        }
        long long next = now_ms() + TICK_MS;
        struct timespec ts = {(time_t)(next / 1000),
                              (long)(next % 1000) * 1000000L};
        pthread_cond_timedwait(&g->wake, &g->lock, &ts);
    }
    pthread_mutex_unlock(&g->lock);
    return NULL;
}

guard *
guard_create(const struct guard_settings *s, struct cf_error *err)
{
    if (!s || s->max_connections < 1 || s->header_ms <= 0 ||
        s->body_ms <= 0) {
        CF_ERROR(err, CF_EINVAL, "guard: bad settings");
        return NULL;
    }
    struct guard *g = calloc(1, sizeof *g);
    if (!g) {
        CF_ERROR(err, CF_ENOMEM, "guard: out of memory");
        return NULL;
    }
    g->set = *s;
    pthread_mutex_init(&g->lock, NULL);
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&g->wake, &ca);
    pthread_condattr_destroy(&ca);
    if (pthread_create(&g->timer, NULL, timer_main, g) != 0) {
        guard_destroy(g);
        CF_ERROR(err, CF_EIO, "guard: cannot start its timer thread");
        return NULL;
    }
    g->timer_started = true;
    return g;
}

void
guard_destroy(guard *g)
{
    if (!g)
        return;
    pthread_mutex_lock(&g->lock);
    g->stop = true;
    pthread_cond_broadcast(&g->wake);
    pthread_mutex_unlock(&g->lock);
    if (g->timer_started)
        pthread_join(g->timer, NULL);
    while (g->head) { /* libmicrohttpd stopped: nothing left normally */
        struct gconn *c = g->head;
        g->head = c->next;
        free(c);
    }
    pthread_cond_destroy(&g->wake);
    pthread_mutex_destroy(&g->lock);
    free(g);
}

enum MHD_Result
guard_accept(void *cls, const struct sockaddr *addr, socklen_t addrlen)
{
    (void)addr;
    (void)addrlen;
    struct guard *g = cls;
    enum MHD_Result ok = MHD_YES;
    pthread_mutex_lock(&g->lock);
    int live = 0;
    for (struct gconn *c = g->head; c; c = c->next)
        live += !c->closing;
    if (live >= g->set.max_connections) {
        /* the oldest connection still waiting for headers: a client that
         * sends its request at once leaves that phase within a round
         * trip, so it is the last to go */
        struct gconn *victim = NULL;
        for (struct gconn *c = g->head; c && !victim; c = c->next)
            if (!c->closing && c->phase == PH_HEADERS)
                victim = c;
        if (victim) {
            close_conn(victim);
            g->st.made_room++;
        } else {
            g->st.refused++;
            ok = MHD_NO;
        }
    }
    pthread_mutex_unlock(&g->lock);
    return ok;
}

void
guard_notify(void *cls, struct MHD_Connection *conn, void **socket_context,
             enum MHD_ConnectionNotificationCode code)
{
    struct guard *g = cls;
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
        const union MHD_ConnectionInfo *ci =
            MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CONNECTION_FD);
        struct gconn *c = ci ? calloc(1, sizeof *c) : NULL;
        *socket_context = c;
        if (!c)
            return; /* untracked: only libmicrohttpd's limits apply */
        c->fd = ci->connect_fd;
        c->phase = PH_HEADERS;
        c->since_ms = now_ms();
        pthread_mutex_lock(&g->lock);
        c->prev = g->tail;
        if (g->tail)
            g->tail->next = c;
        else
            g->head = c;
        g->tail = c;
        g->open++;
        pthread_mutex_unlock(&g->lock);
        return;
    }
    struct gconn *c = *socket_context;
    if (!c)
        return;
    *socket_context = NULL;
    pthread_mutex_lock(&g->lock);
    if (c->prev)
        c->prev->next = c->next;
    else
        g->head = c->next;
    if (c->next)
        c->next->prev = c->prev;
    else
        g->tail = c->prev;
    g->open--;
    pthread_mutex_unlock(&g->lock);
    free(c);
}

static void
set_phase(guard *g, struct MHD_Connection *conn, enum phase ph)
{
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(conn, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    struct gconn *c = ci ? ci->socket_context : NULL;
    if (!c)
        return;
    pthread_mutex_lock(&g->lock);
    c->phase = ph;
    c->since_ms = now_ms();
    pthread_mutex_unlock(&g->lock);
}

void
guard_headers_done(guard *g, struct MHD_Connection *conn)
{
    set_phase(g, conn, PH_BODY);
}

void
guard_body_done(guard *g, struct MHD_Connection *conn)
{
    set_phase(g, conn, PH_SERVED);
}

void
guard_request_done(guard *g, struct MHD_Connection *conn)
{
    set_phase(g, conn, PH_HEADERS);
}

void
guard_get_stats(guard *g, struct guard_stats *out)
{
    pthread_mutex_lock(&g->lock);
    *out = g->st;
    out->open = g->open;
    pthread_mutex_unlock(&g->lock);
}
