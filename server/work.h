/*
 * work.h - the smoothing work of the daemon, run on worker threads only:
 * the synchronous routes (POST /v1/smooth, /v1/curvature, /v1/compare,
 * /v1/jobs) and one job variant, all over api/ (request parsing,
 * run_recipe, the result document). Every failure becomes a problem kind and a detail; nothing
 * here can bring the daemon down on bad input.
 */
#ifndef CFACS_SERVER_WORK_H
#define CFACS_SERVER_WORK_H

#include "api/airfoil_json.h"
#include "api/problem.h"
#include "api/recipe.h"
#include "server/server.h"

enum work_mode {
    WORK_DOCUMENT = 0, /* result document (JSON) */
    WORK_SELIG = 1,    /* smoothed airfoil as a Selig file */
    WORK_ANALYSIS = 2, /* analysis only (no steps) */
    WORK_VARIANT = 3,  /* document plus the result-table row */
};

/* What work_execute produced. */
struct work_output {
    bool ok;                 /* body (and summary) are set */
    char *body;              /* document or Selig text (malloc'd) */
    size_t len;              /* its length */
    char *summary;           /* WORK_VARIANT: result-table row JSON */
    size_t summary_len;      /* its length */
    bool stopped;            /* !ok because the daemon is stopping
                              * (work_stop_at): not the variant's fault */
    enum problem_kind kind;  /* when !ok */
    char detail[CF_ERROR_MSG_SIZE + 64]; /* when !ok */
};

/* Frees what out holds. */
void work_output_clear(struct work_output *out);

/* Runs recipe on af (both borrowed; the steps' time limits are set from
 * deadline_ms, monotonic) and renders the result by mode. */
void work_execute(const struct airfoil_json_airfoil *af,
                  struct recipe *recipe, enum work_mode mode,
                  int64_t deadline_ms, struct work_output *out);

/* From now on every run ends its work by stop_ms (monotonic ms) at the
 * latest: the drain deadline of SIGTERM. Runs stopped by it fail with
 * stopped set (a job variant is then left to the lease release, not
 * failed). Any thread; once. */
void work_stop_at(int64_t stop_ms);

/* Route workers (request_work_fn). */
void work_smooth(struct request *rq);
void work_curvature(struct request *rq);
void work_compare(struct request *rq);
void work_submit_job(struct request *rq);

#endif /* CFACS_SERVER_WORK_H */
