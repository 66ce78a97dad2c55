/*
 * store.h - the durable job store behind one interface: jobs (one request,
 * N variants) and their variants (one recipe each, run once, result
 * written once). Backends export one const struct store_ops each
 * (store_sqlite_ops first; PostgreSQL later) and the daemon picks one at
 * start-up from the --db setting; nothing outside store_*.c knows which.
 *
 * Execution model: a variant is queued, then claimed by a worker under a
 * lease (owner id + expiry), then finished exactly once: set_result only
 * writes while the caller still holds the lease, so a variant re-run after
 * a crash (at-least-once execution) still gets one result. Expired leases
 * are put back in the queue by reclaim_expired. Times are milliseconds
 * since the Unix epoch, passed in by the caller (tests control the clock).
 *
 * Thread safety: every op may be called from any thread; a backend
 * serializes internally (its lock is documented in its file). Strings
 * returned in out-structs are malloc'd and owned by the caller (freed by
 * the matching *_clear function).
 */
#ifndef CFACS_SERVER_STORE_H
#define CFACS_SERVER_STORE_H

#include "core/status.h"

#include <stdbool.h>
#include <stdint.h>

/* Size of a job id buffer: "j-" + 32 hex digits + NUL. */
#define STORE_ID_SIZE 35
/* Size of an owner id buffer (daemon instance id). */
#define STORE_OWNER_SIZE 40
/* Longest Idempotency-Key (bytes). */
#define STORE_IDEM_KEY_MAX 128
/* Longest job name (bytes). */
#define STORE_NAME_MAX 200
/* Most variants of one job. */
#define STORE_MAX_VARIANTS 1000
/* Longest principal name (bytes; auth.h's AUTH_PRINCIPAL_MAX). */
#define STORE_PRINCIPAL_MAX 64
/* Most jobs one list call returns. */
#define STORE_LIST_MAX 200

/* Failures of the database itself are CF_EIO with the backend's message;
 * "not found" is never an error (each op has a found flag). */

enum store_job_state {
    STORE_JOB_QUEUED = 0,    /* no variant started */
    STORE_JOB_RUNNING = 1,   /* some variant started, not all finished */
    STORE_JOB_SUCCEEDED = 2, /* all finished, at least one succeeded */
    STORE_JOB_FAILED = 3,    /* all finished, every one failed */
    STORE_JOB_CANCELLED = 4, /* cancelled before all finished */
    STORE_JOB_STATE_COUNT
};

enum store_variant_state {
    STORE_VARIANT_QUEUED = 0,    /* waiting for a worker */
    STORE_VARIANT_RUNNING = 1,   /* claimed under a lease */
    STORE_VARIANT_SUCCEEDED = 2, /* result document written */
    STORE_VARIANT_FAILED = 3,    /* error (problem JSON) written */
    STORE_VARIANT_CANCELLED = 4, /* job cancelled before it finished */
    STORE_VARIANT_STATE_COUNT
};

/* A job as stored (no request text). */
struct store_job {
    char id[STORE_ID_SIZE];     /* "j-" + 32 hex */
    char name[STORE_NAME_MAX + 1]; /* label from the request, "" if none */
    enum store_job_state state; /* see enum */
    int total;                  /* variants */
    int done;                   /* variants finished (any end state) */
    int succeeded, failed;      /* of those, by outcome */
    int64_t created_ms;         /* accepted */
    int64_t started_ms;         /* first variant claimed; 0 = not yet */
    int64_t finished_ms;        /* last variant finished or cancel; 0 */
    int64_t expires_ms;         /* purge time after finishing; 0 */
    char principal[STORE_PRINCIPAL_MAX + 1]; /* who submitted it; "" =
                                  * no authentication (or a job stored
                                  * before schema version 2) */
};

/* A new job to insert. Everything borrowed for the call. */
struct store_new_job {
    const char *id;           /* fresh id made by the caller */
    const char *name;         /* "" for none */
    const char *idem_key;     /* NULL or "" for none */
    const char *request;      /* canonical request JSON (idempotency) */
    const char *airfoil;      /* airfoil JSON shared by the variants */
    int n_variants;           /* 1..STORE_MAX_VARIANTS */
    const char *const *recipes;    /* [n_variants] recipe JSON texts */
    const char *const *parameters; /* [n_variants] parameters JSON ("{}") */
    int64_t now_ms;           /* created_ms */
    long max_queued;          /* admission: refuse when the queued variants
                               * would pass this; 0 = no limit */
    const char *principal;    /* submitter (NULL or "" = anonymous); the
                               * idempotency key is scoped to it */
};

/* A claimed variant: what a worker needs to run it. Strings owned. */
struct store_claim {
    char job_id[STORE_ID_SIZE]; /* its job */
    int variant;                /* 0-based index in the job */
    int attempt;                /* 1 on the first claim, +1 per reclaim */
    char *airfoil;              /* airfoil JSON text */
    char *recipe;               /* recipe JSON text */
};

/* One variant's stored state and texts. Strings owned, NULL when absent. */
struct store_variant {
    enum store_variant_state state; /* see enum */
    int attempts;                   /* claims so far */
    char *parameters;               /* parameters JSON ("{}") */
    char *summary;                  /* summary row JSON (succeeded) */
    char *document;                 /* result document JSON (succeeded) */
    char *error;                    /* problem JSON (failed) */
};

/* One finished variant for finish_batch. Everything borrowed. */
struct store_finish {
    const char *job_id;  /* its job */
    int variant;         /* 0-based index */
    const char *owner;   /* the lease holder writing it */
    bool succeeded;      /* outcome */
    const char *summary; /* summary row JSON (succeeded) */
    const char *document; /* result document JSON (succeeded), or NULL
                           * when packed is given */
    const char *error;   /* problem JSON (failed) */
    const unsigned char *packed; /* NULL, or the document already
                                  * deflated by store_z_pack (so the
                                  * caller's thread pays for it) */
    size_t packed_len;   /* its bytes */
    size_t document_len; /* the document's bytes (with packed) */
    int attempt;         /* fencing token: the claim's attempt number; a
                          * result of an older claim of the variant (its
                          * lease expired and it was claimed again, even
                          * by the same owner) is refused. 0 = not
                          * checked (finish_variant) */
};

/* Called by each_variant once per variant in index order with the
 * variant's state and texts (document always NULL), borrowed for the call
 * only. The store's lock is held: the callback must not call the store.
 * A status other than CF_OK stops the walk and is returned. */
typedef enum cf_status (*store_variant_fn)(void *ctx, int k,
                                           const struct store_variant *v);

/* Most variants one claim_batch call takes. */
#define STORE_CLAIM_BATCH_MAX 128
/* Most variants one finish_batch call writes. */
#define STORE_FINISH_BATCH_MAX 256

/* Counts for metrics and admission control. */
struct store_counts {
    long jobs[STORE_JOB_STATE_COUNT];         /* jobs by state */
    long variants[STORE_VARIANT_STATE_COUNT]; /* variants by state */
};

/* Settings of a store. */
struct store_settings {
    int busy_timeout_ms; /* wait on a locked database (default 5000) */
    int max_attempts;    /* claims before a variant is failed (default 3) */
    int64_t retention_ms; /* keep finished jobs this long (default 7 d) */
    int64_t retry_base_ms; /* a variant queued again after its lease
                            * expired waits this long before the next
                            * claim, doubled per attempt (default 1 s) */
    int64_t retry_cap_ms;  /* ... up to this (default 30 s) */
};

struct store; /* opaque; one per daemon, shared by all threads */

/* The operations of one backend. Every op returns CF_OK or an error code
 * and fills err (may be NULL); out-params are defined on failure (empty
 * strings, NULL pointers, found = false). */
struct store_ops {
    const char *name; /* "sqlite" */

    /* Opens (creating if missing) the store at location (for SQLite a file
     * path) and its schema. Allocates; close with close_store. */
    enum cf_status (*open_store)(const char *location,
                                 const struct store_settings *s,
                                 struct store **out, struct cf_error *err);
    /* Closes; NULL is a no-op. */
    void (*close_store)(struct store *st);

    /* Inserts a job and its variants (all queued) in one durable
     * transaction (committed to disk before returning). With an
     * idem_key already stored for the same principal (keys of different
     * principals never meet): same request text -> *replayed = true and
     * *out is the existing job; other text -> CF_EINVAL with message
     * "idempotency key reused with another body" and *conflict = true.
     * Otherwise, when j->max_queued > 0 and the queued variants plus j's
     * would pass it, nothing is inserted and *full = true (CF_OK). */
    enum cf_status (*put_job)(struct store *st, const struct store_new_job *j,
                              struct store_job *out, bool *replayed,
                              bool *conflict, bool *full,
                              struct cf_error *err);

    /* Looks a job up; *found false (CF_OK) when it does not exist. */
    enum cf_status (*get_job)(struct store *st, const char *id,
                              struct store_job *out, bool *found,
                              struct cf_error *err);

    /* Up to limit (1..STORE_LIST_MAX) jobs, newest first (created_ms, then
     * id, descending), strictly after cursor (NULL/"" = from the newest;
     * the cursor is the id of the last job of the previous page), only
     * those in state when state_filter >= 0, and only those of principal
     * when it is not NULL (a cursor must then be one of its jobs, else
     * CF_EINVAL as for an unknown one). *count jobs written to out[];
     * *more true when further jobs follow. */
    enum cf_status (*list_jobs)(struct store *st, const char *principal,
                                const char *cursor, int state_filter,
                                int limit,
                                struct store_job *out, int *count, bool *more,
                                struct cf_error *err);

    /* Claims the oldest queued variant (jobs by created_ms, then variant
     * index) of a job that is not cancelled: marks it running, owned by
     * owner until now + lease_ms, attempts + 1; marks the job running and
     * sets started_ms on its first claim. *claimed false (CF_OK) when
     * nothing is queued. */
    enum cf_status (*claim_next)(struct store *st, const char *owner,
                                 int64_t now_ms, int64_t lease_ms,
                                 struct store_claim *out, bool *claimed,
                                 struct cf_error *err);

    /* claim_next for up to max (1..STORE_CLAIM_BATCH_MAX) variants in one
     * transaction, in claim order, into out[0..*n-1] (each initialized
     * here; the caller clears every one). With started_only, only
     * variants of jobs already running (claiming ahead never starts a
     * job). *n is 0 when nothing is queued. */
    enum cf_status (*claim_batch)(struct store *st, const char *owner,
                                  int64_t now_ms, int64_t lease_ms, int max,
                                  bool started_only, struct store_claim *out,
                                  int *n, struct cf_error *err);

    /* Extends every lease held by owner to now + lease_ms. */
    enum cf_status (*renew_leases)(struct store *st, const char *owner,
                                   int64_t now_ms, int64_t lease_ms,
                                   struct cf_error *err);

    /* Finishes a variant once: succeeded (summary and document given) or
     * failed (error given). Writes only if the variant is running and
     * leased by owner; *written false (CF_OK) otherwise (lease lost,
     * job cancelled). Updates the job's counters; the last variant sets
     * the job's end state, finished_ms and expires_ms. Durable. */
    enum cf_status (*finish_variant)(struct store *st, const char *job_id,
                                     int variant, const char *owner,
                                     bool succeeded, const char *summary,
                                     const char *document, const char *error,
                                     int64_t now_ms, bool *written,
                                     struct cf_error *err);

    /* finish_variant for n (1..STORE_FINISH_BATCH_MAX) variants in one
     * durable transaction: written[i] tells whether items[i] was written
     * (same rule as finish_variant, and the attempt must match when
     * given). On failure nothing is written. */
    enum cf_status (*finish_batch)(struct store *st,
                                   const struct store_finish *items, int n,
                                   int64_t now_ms, bool *written,
                                   struct cf_error *err);

    /* Cancels a job: queued and running variants become cancelled and
     * count as done (done = total), the job cancelled with finished_ms/
     * expires_ms set. *found false when no such
     * job; *was_finished true (nothing changed) when it had already ended.
     * *out is the job afterwards. */
    enum cf_status (*cancel_job)(struct store *st, const char *id,
                                 int64_t now_ms, struct store_job *out,
                                 bool *found, bool *was_finished,
                                 struct cf_error *err);

    /* One variant's state and texts; *found false when the job or the
     * index does not exist. */
    enum cf_status (*get_variant)(struct store *st, const char *job_id,
                                  int variant, bool with_document,
                                  struct store_variant *out, bool *found,
                                  struct cf_error *err);

    /* Every variant of job_id in index order through fn (one query);
     * *found false when the job has no variants (no such job). */
    enum cf_status (*each_variant)(struct store *st, const char *job_id,
                                   store_variant_fn fn, void *ctx,
                                   bool *found, struct cf_error *err);

    /* Running variants whose lease ended before now go back to queued
     * (claimable again after the capped backoff of the settings:
     * retry_base_ms x 2^(attempts - 1), at most retry_cap_ms), or to
     * failed (error: "gave up after N attempts") once attempts reached
     * max_attempts. *reclaimed counts them. */
    enum cf_status (*reclaim_expired)(struct store *st, int64_t now_ms,
                                      int *reclaimed, struct cf_error *err);

    /* Running variants held by owner go back to queued, attempts - 1
     * (a clean shutdown is not an attempt). */
    enum cf_status (*release_owner)(struct store *st, const char *owner,
                                    struct cf_error *err);

    /* Deletes jobs whose expires_ms is set and before now, with their
     * variants and idempotency keys. *purged counts jobs. */
    enum cf_status (*purge_expired)(struct store *st, int64_t now_ms,
                                    int *purged, struct cf_error *err);

    /* Jobs and variants by state. */
    enum cf_status (*counts)(struct store *st, struct store_counts *out,
                             struct cf_error *err);
};

/* The SQLite backend (store_sqlite.c). */
extern const struct store_ops store_sqlite_ops;

/* Fills s with the defaults above. */
void store_settings_default(struct store_settings *s);

/* Sets every member of c empty (NULL strings). */
void store_claim_init(struct store_claim *c);
/* Frees c's strings and re-initializes it. NULL is a no-op. */
void store_claim_clear(struct store_claim *c);
/* Sets every member of v empty. */
void store_variant_init(struct store_variant *v);
/* Frees v's strings and re-initializes it. NULL is a no-op. */
void store_variant_clear(struct store_variant *v);

/* "queued", "running", ...; "unknown" out of range. Static strings. */
const char *store_job_state_name(enum store_job_state s);
const char *store_variant_state_name(enum store_variant_state s);
/* Parses a job state name; -1 when unknown. */
int store_job_state_parse(const char *name);

#endif /* CFACS_SERVER_STORE_H */
