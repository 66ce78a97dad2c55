/*
 * jobs.h - execution of queued job variants and the janitor thread.
 *
 * jobs_run_one is the pool's job callback: it takes one variant claimed
 * under this daemon's lease (claims come in small batches), runs it and
 * hands the result to the writer thread, which commits results in groups
 * (one transaction and one disk sync for many variants). The janitor
 * renews this daemon's leases, puts expired leases (of a crashed daemon)
 * back in the queue, purges expired jobs, and nudges the pool so variants
 * queued by anyone are picked up.
 */
#ifndef CFACS_SERVER_JOBS_H
#define CFACS_SERVER_JOBS_H

#include "server/server.h"

/* Creates the claim cache and starts the writer thread (srv->jobs);
 * before the pool starts. Destroy with jobs_destroy. */
enum cf_status jobs_create(struct server *srv, struct cf_error *err)
    CF_WARN_UNUSED;
/* Drops the cached claims (release_owner queues them again) and waits
 * until every handed-over result is committed, or end_ms (monotonic)
 * passes: false then. Call once the workers are idle. */
bool jobs_flush(struct server *srv, int64_t end_ms);
/* Commits what is still pending, stops the writer and frees srv->jobs;
 * after the pool is destroyed. NULL srv->jobs is a no-op. */
void jobs_destroy(struct server *srv);

/* Claims and runs one variant (ctx is the struct server). Returns false
 * when nothing was queued or the store failed. Worker threads only. */
bool jobs_run_one(void *ctx);

/* Starts / stops the janitor thread. */
enum cf_status jobs_janitor_start(struct server *srv, struct cf_error *err)
    CF_WARN_UNUSED;
void jobs_janitor_stop(struct server *srv);

#endif /* CFACS_SERVER_JOBS_H */
