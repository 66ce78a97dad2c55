/*
 * jobview.h - the JSON views of stored jobs: the Job document, the job
 * list and the result table of docs/http-api.md, written with api/jsonw.h
 * from store records. Stored JSON texts (parameters, summary rows,
 * problems) are spliced in after a cJSON round trip, so a damaged
 * database row can never break the document's syntax.
 */
#ifndef CFACS_SERVER_JOBVIEW_H
#define CFACS_SERVER_JOBVIEW_H

#include "api/jsonw.h"
#include "server/store.h"

/* Writes the Job object of j into w (an open value position). */
void jobview_job(struct jsonw *w, const struct store_job *j);

/* The Job document alone, malloc'd; CF_ENOMEM. */
enum cf_status jobview_job_doc(const struct store_job *j, char **out,
                               size_t *len, struct cf_error *err)
    CF_WARN_UNUSED;

/* {"jobs": [...], "next_cursor": ...}. */
enum cf_status jobview_list_doc(const struct store_job *jobs, int count,
                                bool more, char **out, size_t *len,
                                struct cf_error *err) CF_WARN_UNUSED;

/* The result table of job j, reading every variant from the store in
 * one query (each_variant; the store's lock is held while the rows are
 * written). */
enum cf_status jobview_result_doc(const struct store_ops *ops,
                                  struct store *st,
                                  const struct store_job *j, char **out,
                                  size_t *len, struct cf_error *err)
    CF_WARN_UNUSED;

/* Formats ms since the epoch as RFC 3339 UTC with milliseconds into buf
 * (>= 32 bytes). */
void jobview_time(int64_t ms, char *buf, size_t size);

#endif /* CFACS_SERVER_JOBVIEW_H */
