/*
 * http.h - libmicrohttpd glue: starting and stopping the daemon, the
 * access handler (Host check, authentication, body buffering with a hard
 * cap, early 421/401/403/413/415 answers, suspension of requests handed
 * to the worker pool), TLS when configured, and the helpers that fill a
 * request's reply. Handlers never see libmicrohttpd types other
 * than the connection (for headers).
 */
#ifndef CFACS_SERVER_HTTP_H
#define CFACS_SERVER_HTTP_H

#include "api/problem.h"
#include "api/recipe.h"
#include "server/server.h"

/* Starts libmicrohttpd on srv->cfg's address with every limit set
 * explicitly; srv->port receives the bound port. CF_EIO naming the
 * address when it cannot listen. */
enum cf_status http_start(struct server *srv, struct cf_error *err)
    CF_WARN_UNUSED;

/* Stops the daemon (closes every connection). NULL-safe on srv->mhd. */
void http_stop(struct server *srv);

/* Reply helpers: each replaces rq->reply's body (taking ownership of body
 * where it says so) and sets the phase to PHASE_DONE. */
void reply_owned(struct request *rq, int status, const char *content_type,
                 char *body, size_t len);
void reply_copy(struct request *rq, int status, const char *content_type,
                const char *body, size_t len);
/* A problem document of kind with detail (printf-style; may be NULL) and
 * the field errors (NULL: none). Falls back to a fixed text on ENOMEM. */
void reply_problem(struct request *rq, enum problem_kind kind,
                   const struct recipe_errors *errors, const char *fmt, ...)
    CF_PRINTF(4, 5);

/* Hands rq to the worker pool: reserves a slot (503 overloaded when the
 * queue is full: returns false with the reply filled), suspends the
 * connection and queues work (returns true: rq is the worker's from
 * then on, see server.h). Call only from the access handler's final
 * call. */
bool http_defer(struct request *rq, request_work_fn work);

/* Whether the client of rq closed its connection (or it was reset):
 * peeks at the socket without reading. For a worker that owns a
 * suspended request (libmicrohttpd does not watch suspended connections,
 * so its completion callback cannot say so until the resume). A client
 * that half-closes its sending side after the request counts as gone;
 * over TLS a close_notify is data, so only the TCP close is seen. */
bool http_client_gone(const struct request *rq);

/* Value of a request header, NULL when absent. */
const char *http_header(const struct request *rq, const char *name);

/* Value of a query argument, NULL when absent. */
const char *http_query(const struct request *rq, const char *name);

#endif /* CFACS_SERVER_HTTP_H */
