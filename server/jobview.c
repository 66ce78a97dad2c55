/*
 * jobview.c - Job, job list and result table documents (see jobview.h).
 */
#include "server/jobview.h"

#include <cJSON.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

void
jobview_time(int64_t ms, char *buf, size_t size)
{
    time_t s = (time_t)(ms / 1000);
    struct tm tm;
    gmtime_r(&s, &tm);
    snprintf(buf, size, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ",
             tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
             tm.tm_min, tm.tm_sec, (int)(ms % 1000));
}

static void
time_or_null(struct jsonw *w, const char *key, int64_t ms)
{
    jsonw_key(w, key);
    if (ms <= 0) {
        jsonw_null(w);
        return;
    }
    char buf[40];
    jobview_time(ms, buf, sizeof buf);
    jsonw_string(w, buf);
}

void
jobview_job(struct jsonw *w, const struct store_job *j)
{
    char link[96];
    jsonw_begin_object(w);
    jsonw_key(w, "id");
    jsonw_string(w, j->id);
    jsonw_key(w, "name");
    jsonw_string(w, j->name);
    jsonw_key(w, "state");
    jsonw_string(w, store_job_state_name(j->state));
    jsonw_key(w, "progress");
    jsonw_begin_object(w);
    jsonw_key(w, "total");
    jsonw_int(w, j->total);
    jsonw_key(w, "done");
    jsonw_int(w, j->done);
    jsonw_key(w, "succeeded");
    jsonw_int(w, j->succeeded);
    jsonw_key(w, "failed");
    jsonw_int(w, j->failed);
    jsonw_end_object(w);
    time_or_null(w, "created_at", j->created_ms);
    time_or_null(w, "started_at", j->started_ms);
    time_or_null(w, "finished_at", j->finished_ms);
    time_or_null(w, "expires_at", j->expires_ms);
    jsonw_key(w, "links");
    jsonw_begin_object(w);
    snprintf(link, sizeof link, "/v1/jobs/%s", j->id);
    jsonw_key(w, "self");
    jsonw_string(w, link);
    snprintf(link, sizeof link, "/v1/jobs/%s/result", j->id);
    jsonw_key(w, "result");
    jsonw_string(w, link);
    jsonw_end_object(w);
    jsonw_end_object(w);
}

enum cf_status
jobview_job_doc(const struct store_job *j, char **out, size_t *len,
                struct cf_error *err)
{
    struct jsonw w;
    jsonw_init(&w, 0);
    jobview_job(&w, j);
    return jsonw_take(&w, out, len, err);
}

enum cf_status
jobview_list_doc(const struct store_job *jobs, int count, bool more,
                 char **out, size_t *len, struct cf_error *err)
{
    struct jsonw w;
    jsonw_init(&w, 0);
    jsonw_begin_object(&w);
    jsonw_key(&w, "jobs");
    jsonw_begin_array(&w);
    for (int k = 0; k < count; k++)
        jobview_job(&w, &jobs[k]);
    jsonw_end_array(&w);
    jsonw_key(&w, "next_cursor");
    if (more && count > 0)
        jsonw_string(&w, jobs[count - 1].id);
    else
        jsonw_null(&w);
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}

/* Writes a parsed cJSON value through the writer. */
static void
write_value(struct jsonw *w, const cJSON *v, int depth)
{
    if (depth > 32 || cJSON_IsNull(v) || !v) {
        jsonw_null(w);
    } else if (cJSON_IsBool(v)) {
        jsonw_bool(w, cJSON_IsTrue(v));
    } else if (cJSON_IsNumber(v)) {
        jsonw_number_or_null(w, v->valuedouble);
    } else if (cJSON_IsString(v)) {
        jsonw_string(w, v->valuestring);
    } else if (cJSON_IsArray(v)) {
        jsonw_begin_array(w);
        for (const cJSON *c = v->child; c; c = c->next)
            write_value(w, c, depth + 1);
        jsonw_end_array(w);
    } else if (cJSON_IsObject(v)) {
        jsonw_begin_object(w);
        for (const cJSON *c = v->child; c; c = c->next) {
            jsonw_key(w, c->string);
            write_value(w, c, depth + 1);
        }
        jsonw_end_object(w);
    } else {
        jsonw_null(w);
    }
}

/* The members of the stored object text (summary row) into the open
 * object of w. */
static void
splice_members(struct jsonw *w, const char *text)
{
    cJSON *o = text ? cJSON_Parse(text) : NULL;
    if (cJSON_IsObject(o))
        for (const cJSON *c = o->child; c; c = c->next) {
            jsonw_key(w, c->string);
            write_value(w, c, 1);
        }
    cJSON_Delete(o);
}

static void
splice_value(struct jsonw *w, const char *text)
{
    cJSON *o = text ? cJSON_Parse(text) : NULL;
    write_value(w, o, 0);
    cJSON_Delete(o);
}

/* Walk state of jobview_result_doc: rows are written as the store reads
 * them, and a gap in the indexes (a damaged store) is an error. */
struct row_walk {
    struct jsonw *w;
    const struct store_job *j;
    int next; /* index of the row expected next */
    struct cf_error *err;
};

static enum cf_status
write_row(void *ctx, int k, const struct store_variant *v)
{
    struct row_walk *rw = ctx;
    struct jsonw *w = rw->w;
    if (k != rw->next || k >= rw->j->total)
        return CF_ERROR(rw->err, CF_EIO, "job %s: variant %d out of order",
                        rw->j->id, k);
    rw->next++;
    char link[96];
    snprintf(link, sizeof link, "/v1/jobs/%s/variants/%d", rw->j->id, k);
    jsonw_begin_object(w);
    jsonw_key(w, "variant");
    jsonw_int(w, k);
    jsonw_key(w, "state");
    jsonw_string(w, store_variant_state_name(v->state));
    jsonw_key(w, "parameters");
    splice_value(w, v->parameters ? v->parameters : "{}");
    if (v->state == STORE_VARIANT_SUCCEEDED)
        splice_members(w, v->summary);
    jsonw_key(w, "document");
    jsonw_string(w, link);
    jsonw_key(w, "error");
    if (v->state == STORE_VARIANT_FAILED && v->error)
        splice_value(w, v->error);
    else
        jsonw_null(w);
    jsonw_end_object(w);
    return CF_OK;
}

enum cf_status
jobview_result_doc(const struct store_ops *ops, struct store *st,
                   const struct store_job *j, char **out, size_t *len,
                   struct cf_error *err)
{
    struct jsonw w;
    jsonw_init(&w, (size_t)256 << 20);
    jsonw_begin_object(&w);
    jsonw_key(&w, "job");
    jobview_job(&w, j);
    jsonw_key(&w, "rows");
    jsonw_begin_array(&w);
    struct row_walk rw = {&w, j, 0, err};
    bool found = false;
    enum cf_status rc =
        ops->each_variant(st, j->id, write_row, &rw, &found, err);
    if (rc == CF_OK && rw.next != j->total)
        rc = CF_ERROR(err, CF_EIO, "job %s: %d of %d variants stored", j->id,
                      rw.next, j->total);
    if (rc != CF_OK) {
        jsonw_clear(&w);
        *out = NULL;
        *len = 0;
        return rc;
    }
    jsonw_end_array(&w);
    jsonw_end_object(&w);
    return jsonw_take(&w, out, len, err);
}
