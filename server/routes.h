/*
 * routes.h - the route table of the daemon (method + path template ->
 * handler), matched on every request, and the handlers that answer
 * without the worker pool (reads of the job store, health, metrics, the
 * spec). tests/http checks the table against openapi.yaml's paths in both
 * directions through `cfacsd --routes`.
 */
#ifndef CFACS_SERVER_ROUTES_H
#define CFACS_SERVER_ROUTES_H

#include "server/server.h"

enum route_id {
    ROUTE_SMOOTH = 0,
    ROUTE_CURVATURE,
    ROUTE_JOBS,
    ROUTE_JOB,
    ROUTE_JOB_RESULT,
    ROUTE_JOB_VARIANT,
    ROUTE_PRESETS,
    ROUTE_OPENAPI,
    ROUTE_LIVEZ,
    ROUTE_READYZ,
    ROUTE_METRICS,
    ROUTE_COMPARE,
    ROUTE_DASHBOARD, /* GET / (static_files.c) */
    ROUTE_ASSET,     /* GET /assets/{name} */
    ROUTE_UNKNOWN, /* no route matched (404) */
    ROUTE_COUNT
};

/* Matches url against the table: the route id (ROUTE_UNKNOWN when none)
 * and the path parameters into rq->job_id / rq->variant. */
int routes_match(struct request *rq, const char *url);

/* Whether the route accepts the method ("HEAD" counts as "GET"); *allow
 * gets the Allow header value. */
bool routes_is_allowed(int route, const char *method, const char **allow);

/* What the method of the route needs: AUTH_OPEN, AUTH_ANY or the scope
 * bits of auth.h. OPTIONS and unknown routes are AUTH_OPEN. */
unsigned routes_need(int route, const char *method);

/* Whether the route takes a JSON body (POST). */
bool routes_has_body(int route, const char *method);

/* Answers the request (final access-handler call): fills rq->reply and
 * returns false, or defers to the pool and returns true; rq then belongs
 * to a worker until it resumes the connection, and the caller must not
 * read or write it (server.h). */
bool routes_dispatch(struct request *rq);

/* Label names of the route ids, for metrics (static). */
const char *const *routes_names(void);

/* Writes "METHOD TEMPLATE\n" for every operation to out (for tests). */
void routes_print(void *out);

/* Writes "METHOD TEMPLATE NEED\n" for every operation, NEED being "open"
 * (no token), "any" (any valid token) or the scopes, comma-separated
 * (for the test that compares them with openapi.yaml's security). */
void routes_print_scopes(void *out);

#endif /* CFACS_SERVER_ROUTES_H */
