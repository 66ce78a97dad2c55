/*
 * guard.h - the connection guard: deadlines and a connection budget that
 * libmicrohttpd 0.9.75 does not have. Its --connection-timeout is an idle
 * timeout (every byte resets it), so a client that drips one header byte
 * a second holds its connection for ever, and at its connection limit it
 * stops accepting, which leaves new clients waiting in the kernel's
 * backlog behind the slow ones. The guard tracks every connection
 * (libmicrohttpd's connection notifications) in one of three phases:
 * waiting for a request's headers (from the connection's start or the
 * previous answer), receiving its body, or served (its request is being
 * worked on or answered). A timer thread closes a connection whose
 * headers took longer than header_ms, or whose body took longer than
 * body_ms; and the accept policy keeps room: a new connection past
 * max_connections closes the oldest connection still waiting for its
 * headers in its favour (the table is in order of arrival, and a phase
 * change does not reorder it), and is refused at once (closed, not left
 * in the backlog) when there is none. Connections receiving a body or
 * served are closed only by their deadlines, never to make room.
 *
 * Closing is shutdown(2) of the socket, which libmicrohttpd then sees as
 * the peer's close on its own thread (completion callback, notification)
 * and closes. Thread safety: every function may be called from any
 * thread; one mutex guards the table.
 */
#ifndef CFACS_SERVER_GUARD_H
#define CFACS_SERVER_GUARD_H

#include "core/status.h"

#include <microhttpd.h>
#include <stdbool.h>

struct guard_settings {
    int max_connections; /* the budget, >= 1 */
    int header_ms;       /* headers deadline, > 0 */
    int body_ms;         /* body deadline, > 0 */
};

struct guard_stats {
    int open;                  /* connections tracked now */
    long long closed_headers;  /* closed: headers too slow */
    long long closed_body;     /* closed: body too slow */
    long long made_room;       /* closed for a new connection */
    long long refused;         /* new connections refused (no room) */
};

typedef struct guard guard;

/* Starts the timer thread. Allocates; NULL on failure (err set). */
guard *guard_create(const struct guard_settings *s, struct cf_error *err);

/* Stops the timer thread and frees (call after libmicrohttpd stopped).
 * NULL is a no-op. */
void guard_destroy(guard *g);

/* MHD_OPTION_ACCEPT_POLICY callback (cls: the guard). */
enum MHD_Result guard_accept(void *cls, const struct sockaddr *addr,
                             socklen_t addrlen);

/* MHD_OPTION_NOTIFY_CONNECTION callback (cls: the guard). */
void guard_notify(void *cls, struct MHD_Connection *conn,
                  void **socket_context,
                  enum MHD_ConnectionNotificationCode code);

/* Phase changes of conn's current request: its headers arrived (the
 * body deadline starts), its body arrived (served from now on), its
 * answer went out (waiting for the next request's headers). */
void guard_headers_done(guard *g, struct MHD_Connection *conn);
void guard_body_done(guard *g, struct MHD_Connection *conn);
void guard_request_done(guard *g, struct MHD_Connection *conn);

/* A snapshot of the counters. */
void guard_get_stats(guard *g, struct guard_stats *out);

#endif /* CFACS_SERVER_GUARD_H */
