/*
 * jobs.h - execution of queued job variants and the janitor thread.
 *
 * jobs_run_one is the pool's job callback: it claims one variant under
 * this daemon's lease, runs it and writes its result once. The janitor
 * renews this daemon's leases, puts expired leases (of a crashed daemon)
 * back in the queue, purges expired jobs, and nudges the pool so variants
 * queued by anyone are picked up.
 */
#ifndef CFACS_SERVER_JOBS_H
#define CFACS_SERVER_JOBS_H

#include "server/server.h"

/* Claims and runs one variant (ctx is the struct server). Returns false
 * when nothing was queued or the store failed. Worker threads only. */
bool jobs_run_one(void *ctx);

/* Starts / stops the janitor thread. */
enum cf_status jobs_janitor_start(struct server *srv, struct cf_error *err)
    CF_WARN_UNUSED;
void jobs_janitor_stop(struct server *srv);

#endif /* CFACS_SERVER_JOBS_H */
