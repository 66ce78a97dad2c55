/*
 * work.c - the synchronous routes and the execution of one recipe, on
 * worker threads (see work.h).
 *
 * The body is checked for nesting depth before cJSON sees it, then parsed
 * and validated by api/ (every field error collected), run under one
 * absolute deadline, and rendered. Before every step (and every method
 * of a comparison) the run asks what is left of the deadline and hands
 * it to the core as that step's time limit, which the core checks
 * between QP solves (CDISC: between sweeps); so a request ends at most
 * one QP solve past its deadline, whatever the number of steps, then
 * answers 503 deadline-exceeded. A synchronous request whose client has
 * hung up stops before its next step.
 */
#include "server/work.h"

#include "api/airfoil_io.h"
#include "api/compare.h"
#include "api/compare_request.h"
#include "api/document.h"
#include "api/jobspec.h"
#include "api/request.h"
#include "api/run.h"
#include "server/http.h"
#include "server/jobview.h"

#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
work_output_clear(struct work_output *out)
{
    free(out->body);
    free(out->summary);
    memset(out, 0, sizeof *out);
}

static void
fail(struct work_output *out, enum problem_kind kind, const char *msg)
{
    out->ok = false;
    out->kind = kind;
    snprintf(out->detail, sizeof out->detail, "%s", msg);
}

/* What bounds one run: the absolute deadline (monotonic ms) and, for a
 * synchronous request, its client (NULL for a job variant). */
struct bound {
    int64_t deadline_ms;
    const struct request *rq;
    bool gone;    /* the client hung up (seen before a step) */
    bool stopped; /* the drain deadline passed (work_stop_at) */
};

/* The drain deadline, monotonic ms; 0: none. */
static _Atomic int64_t stop_at_ms;

void
work_stop_at(int64_t stop_ms)
{
    atomic_store(&stop_at_ms, stop_ms > 0 ? stop_ms : 1);
}

/* run.h's budget: asked before every step (and, in a comparison, before
 * every method), so the whole request shares one deadline; each step
 * gets what is left of it as its time limit in the core. */
static double
bound_budget(void *ctx, int k)
{
    (void)k;
    struct bound *b = ctx;
    if (b->rq && http_client_gone(b->rq)) {
        b->gone = true;
        return 0.0;
    }
    int64_t now = server_now_ms(), end = b->deadline_ms;
    int64_t stop = atomic_load(&stop_at_ms);
    if (stop > 0 && stop < end) {
        if (now >= stop) {
            b->stopped = true;
            return 0.0;
        }
        end = stop;
    }
    return (double)(end - now);
}

/* Past the deadline the answer is deadline-exceeded, also for a recipe
 * whose last step happened to finish after it: the client has stopped
 * waiting by then, and the answer does not depend on timing luck. */
static bool
hit_deadline(int64_t deadline_ms)
{
    return server_now_ms() >= deadline_ms;
}

/* The problem of a run that ended with st (or was stopped), or false when
 * the run is good to render. */
static bool
run_failed(struct bound *b, enum cf_status st, const char *msg,
           enum problem_kind *kind, const char **detail)
{
    int64_t stop = atomic_load(&stop_at_ms);
    /* a step cut short by the drain deadline ends as "not reached", not
     * as an error: past the deadline the whole run counts as stopped */
    if (stop > 0 && server_now_ms() >= stop && !b->gone)
        b->stopped = true;
    if (b->stopped) {
        *kind = PROBLEM_UNAVAILABLE;
        *detail = "the daemon is shutting down; the work was stopped";
    } else if (b->gone) {
        if (b->rq)
            metrics_reject(&b->rq->srv->metrics, METRICS_REJECT_CLIENT_GONE);
        *kind = PROBLEM_UNAVAILABLE;
        *detail = "the client closed the connection; the work was stopped";
    } else if (hit_deadline(b->deadline_ms)) {
        *kind = PROBLEM_DEADLINE_EXCEEDED;
        *detail = "the work ran past the request's deadline";
    } else if (st != CF_OK) {
        *kind = problem_kind_for_run(st);
        *detail = msg;
    } else {
        return false;
    }
    return true;
}

static void
render(const struct run_result *r, const struct recipe *recipe,
       const char *name, enum work_mode mode, struct work_output *out)
{
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st;
    if (mode == WORK_SELIG) {
        struct airfoil_io_view v = {
            name, r->caller_upper.x, r->caller_upper.y,
            (size_t)r->caller_upper.n, r->caller_lower.x, r->caller_lower.y,
            (size_t)r->caller_lower.n};
        st = airfoil_io_write(&v, AIRFOIL_IO_SELIG, -1, 0, &out->body,
                              &out->len, &err);
    } else {
        st = document_write(r, mode == WORK_ANALYSIS ? NULL : recipe, name,
                            &out->body, &out->len, &err);
    }
    if (st == CF_OK && mode == WORK_VARIANT)
        st = jobspec_summary_row(r, recipe, &out->summary,
                                 &out->summary_len, &err);
    if (st != CF_OK) {
        fail(out, problem_kind_for_run(st), err.msg);
        return;
    }
    out->ok = true;
}

static void
execute(const struct airfoil_json_airfoil *af, struct recipe *recipe,
        enum work_mode mode, int64_t deadline_ms, const struct request *rq,
        struct work_output *out)
{
    memset(out, 0, sizeof *out);
    struct recipe none;
    memset(&none, 0, sizeof none);
    struct recipe *use = mode == WORK_ANALYSIS ? &none : recipe;
    struct bound b = {deadline_ms, rq, false, false};
    struct run_observer obs = {NULL, bound_budget, &b};
    struct run_result r;
    run_result_init(&r);
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = run_recipe_observed(&af->data, af->normalize, use,
                                            &obs, &r, &err);
    enum problem_kind kind;
    const char *detail;
    if (run_failed(&b, st, err.msg, &kind, &detail)) {
        fail(out, kind, detail);
        out->stopped = b.stopped;
    } else
        render(&r, use, af->data.name ? af->data.name : "", mode, out);
    run_result_clear(&r);
}

void
work_execute(const struct airfoil_json_airfoil *af, struct recipe *recipe,
             enum work_mode mode, int64_t deadline_ms,
             struct work_output *out)
{
    execute(af, recipe, mode, deadline_ms, NULL, out);
}

/* Parses rq's body into *doc, or replies with the problem. */
static bool
parse_body(struct request *rq, cJSON **doc)
{
    struct cf_error err;
    cf_error_init(&err);
    *doc = NULL;
    if (rq->len == 0) {
        reply_problem(rq, PROBLEM_INVALID_JSON, NULL, "the body is empty");
        return false;
    }
    if (airfoil_json_check_depth(rq->body, rq->len, AIRFOIL_JSON_MAX_DEPTH,
                                 &err) != CF_OK) {
        reply_problem(rq, PROBLEM_TOO_DEEP, NULL, "%s", err.msg);
        return false;
    }
    enum cf_status st = airfoil_json_doc_parse(rq->body, rq->len, doc, &err);
    if (st != CF_OK) {
        reply_problem(rq, st == CF_EPARSE ? PROBLEM_INVALID_JSON
                                          : problem_kind_for_parse(st),
                      NULL, "%s", err.msg);
        return false;
    }
    return true;
}

static void
reply_field_errors(struct request *rq, enum cf_status st,
                   const struct recipe_errors *errs)
{
    int n = recipe_errors_total(errs);
    reply_problem(rq, problem_kind_for_parse(st), errs,
                  n == 1 ? "1 field is invalid" : "%d fields are invalid", n);
}

static void
run_sync(struct request *rq, bool analysis)
{
    cJSON *doc = NULL;
    if (!parse_body(rq, &doc))
        return;
    struct request_smooth req;
    request_smooth_init(&req);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    enum cf_status st = request_smooth_parse(doc, analysis, &req, &errs);
    cJSON_Delete(doc);
    if (st != CF_OK) {
        reply_field_errors(rq, st, &errs);
        request_smooth_clear(&req);
        return;
    }
    enum work_mode mode = analysis       ? WORK_ANALYSIS
                          : rq->want_text ? WORK_SELIG
                                          : WORK_DOCUMENT;
    struct work_output out;
    execute(&req.airfoil, &req.recipe, mode, rq->deadline_ms, rq, &out);
    request_smooth_clear(&req);
    if (!out.ok) {
        reply_problem(rq, out.kind, NULL, "%s", out.detail);
    } else {
        reply_owned(rq, 200, mode == WORK_SELIG ? "text/plain; charset=utf-8"
                                                : "application/json",
                    out.body, out.len);
        out.body = NULL;
    }
    work_output_clear(&out);
}

void
work_smooth(struct request *rq)
{
    run_sync(rq, false);
}

void
work_curvature(struct request *rq)
{
    run_sync(rq, true);
}

/* Runs a decoded comparison and answers with its document. The methods
 * run one after the other on this worker; their results live on the
 * heap (compare_run), not on the worker's stack. */
static void
reply_compare(struct request *rq, const struct compare_request *req)
{
    struct compare_result r;
    compare_result_init(&r);
    struct cf_error err;
    cf_error_init(&err);
    struct compare_spec spec = req->spec;
    struct bound b = {rq->deadline_ms, rq, false, false};
    struct run_observer obs = {NULL, bound_budget, &b};
    spec.bound = &obs; /* one deadline across the methods */
    const struct airfoil_json_airfoil *af = &req->airfoil;
    enum cf_status st = compare_run(&af->data, af->normalize, &spec, &r,
                                    &err);
    char *doc = NULL;
    size_t len = 0;
    enum problem_kind kind;
    const char *detail;
    if (run_failed(&b, st, err.msg, &kind, &detail)) {
        reply_problem(rq, kind, NULL, "%s", detail);
    } else if (compare_document_write(&r, af->data.name ? af->data.name : "",
                                      &doc, &len, &err) != CF_OK) {
        reply_problem(rq, problem_kind_for_run(err.code), NULL, "%s",
                      err.msg);
    } else {
        reply_owned(rq, 200, "application/json", doc, len);
    }
    compare_result_clear(&r);
}

void
work_compare(struct request *rq)
{
    cJSON *doc = NULL;
    if (!parse_body(rq, &doc))
        return;
    struct compare_request *req = malloc(sizeof *req);
    struct recipe_errors *errs = malloc(sizeof *errs);
    if (!req || !errs) {
        cJSON_Delete(doc);
        free(req);
        free(errs);
        reply_problem(rq, PROBLEM_OUT_OF_MEMORY, NULL, "decoding the body");
        return;
    }
    recipe_errors_init(errs);
    enum cf_status st = compare_request_parse(doc, false, req, errs);
    cJSON_Delete(doc);
    if (st != CF_OK)
        reply_field_errors(rq, st, errs);
    else
        reply_compare(rq, req);
    compare_request_clear(req);
    free(req);
    free(errs);
}

static void
store_job(struct request *rq, const struct jobspec *js)
{
    struct server *srv = rq->srv;
    char id[STORE_ID_SIZE] = "j-";
    server_random_hex(id + 2);
    struct store_new_job nj = {
        id, js->name ? js->name : "", rq->idem_key, js->canonical,
        js->airfoil, js->n_variants, (const char *const *)js->recipes,
        (const char *const *)js->parameters, server_wall_ms(),
        srv->cfg.job_queue_max, rq->who.principal};
    struct store_job job;
    bool replayed = false, conflict = false, full = false;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = srv->ops->put_job(srv->store, &nj, &job, &replayed,
                                          &conflict, &full, &err);
    if (st == CF_OK && full) {
        metrics_reject(&srv->metrics, METRICS_REJECT_QUEUE_FULL);
        reply_problem(rq, PROBLEM_OVERLOADED, NULL,
                      "%d more job variants would pass the queue limit of "
                      "%ld", js->n_variants, srv->cfg.job_queue_max);
        return;
    }
    if (conflict) {
        reply_problem(rq, PROBLEM_IDEMPOTENCY_KEY_REUSE, NULL,
                      "Idempotency-Key %s was used with another body",
                      rq->idem_key);
        return;
    }
    if (st != CF_OK) {
        atomic_store(&srv->store_failed, true);
        reply_problem(rq, PROBLEM_UNAVAILABLE, NULL, "job store: %s",
                      err.msg);
        return;
    }
    atomic_store(&srv->store_failed, false);
    char *doc = NULL;
    size_t len = 0;
    if (jobview_job_doc(&job, &doc, &len, &err) != CF_OK) {
        reply_problem(rq, PROBLEM_OUT_OF_MEMORY, NULL, "%s", err.msg);
        return;
    }
    reply_owned(rq, 202, "application/json", doc, len);
    snprintf(rq->reply.location, sizeof rq->reply.location, "/v1/jobs/%s",
             job.id);
    rq->reply.retry_after = 1;
    rq->reply.replayed = replayed;
    if (!replayed)
        pool_notify_jobs(srv->pool);
}

void
work_submit_job(struct request *rq)
{
    cJSON *doc = NULL;
    if (!parse_body(rq, &doc))
        return;
    struct jobspec js;
    jobspec_init(&js);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    enum cf_status st = jobspec_parse(doc, &js, &errs);
    cJSON_Delete(doc);
    if (st != CF_OK)
        reply_field_errors(rq, st, &errs);
    else
        store_job(rq, &js);
    jobspec_clear(&js);
}
