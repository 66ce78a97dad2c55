/*
 * store_sqlite.c - the job store on one SQLite file (WAL journal,
 * synchronous=FULL so every commit is on disk before an op returns; only
 * claims relax it, see sq_claim_batch).
 *
 * One connection per store, opened SQLITE_OPEN_NOMUTEX and serialized by
 * the store's own mutex, which is held for the whole of an op. Writing ops
 * run in one BEGIN IMMEDIATE transaction, so they are atomic against other
 * threads and against other processes using the same file (those wait up
 * to busy_timeout_ms for the write lock). Statements are prepared once at
 * open and reset after every use; all data goes through bound parameters.
 */
#include "store.h"
#include "server/store_z.h"

#include <pthread.h>
#include <stdint.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Value of PRAGMA user_version for the schema below; 0 = fresh file. */
#define SCHEMA_VERSION 3
#define SCHEMA_VERSION_STR "3"

/*
 * Jobs and their variants. Every variant copies its job's created_ms, so
 * one index (variants_queue) walks the claim order "oldest job first,
 * then variant index" directly, and the same index answers the per-state
 * counts. Leases are found through partial indexes over running variants
 * only; they lead with state so that the planner, which has no
 * statistics, prefers them to the state prefix of variants_queue.
 * Deleting a job deletes its variants (and, being a column of the job
 * row, its idempotency key).
 *
 * schema_sql is version 1 as it first shipped; a fresh file gets it and
 * then every migration in order, so new and upgraded files have the same
 * shape.
 */
static const char schema_sql[] =
    "CREATE TABLE IF NOT EXISTS jobs ("
    " id TEXT PRIMARY KEY NOT NULL,"
    " name TEXT NOT NULL,"
    " idem_key TEXT UNIQUE,"
    " request TEXT NOT NULL,"
    " airfoil TEXT NOT NULL,"
    " state INTEGER NOT NULL,"
    " total INTEGER NOT NULL,"
    " done INTEGER NOT NULL DEFAULT 0,"
    " succeeded INTEGER NOT NULL DEFAULT 0,"
    " failed INTEGER NOT NULL DEFAULT 0,"
    " created_ms INTEGER NOT NULL,"
    " started_ms INTEGER NOT NULL DEFAULT 0,"
    " finished_ms INTEGER NOT NULL DEFAULT 0,"
    " expires_ms INTEGER NOT NULL DEFAULT 0);"
    "CREATE INDEX IF NOT EXISTS jobs_by_created ON jobs (created_ms, id);"
    "CREATE INDEX IF NOT EXISTS jobs_by_state ON jobs (state, created_ms, id);"
    "CREATE INDEX IF NOT EXISTS jobs_by_expiry ON jobs (expires_ms)"
    " WHERE expires_ms > 0;"
    "CREATE TABLE IF NOT EXISTS variants ("
    " job_id TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,"
    " k INTEGER NOT NULL,"
    " job_created_ms INTEGER NOT NULL,"
    " state INTEGER NOT NULL,"
    " attempts INTEGER NOT NULL DEFAULT 0,"
    " lease_owner TEXT,"
    " lease_expires_ms INTEGER NOT NULL DEFAULT 0,"
    " recipe TEXT NOT NULL,"
    " parameters TEXT NOT NULL,"
    " summary TEXT,"
    " document TEXT,"
    " error TEXT,"
    " PRIMARY KEY (job_id, k));"
    "CREATE INDEX IF NOT EXISTS variants_queue"
    " ON variants (state, job_created_ms, job_id, k);"
    "CREATE INDEX IF NOT EXISTS variants_lease"
    " ON variants (state, lease_expires_ms) WHERE state = 1;"
    "CREATE INDEX IF NOT EXISTS variants_owner"
    " ON variants (state, lease_owner) WHERE state = 1;"
    "PRAGMA user_version = 1;";

/*
 * Version 2: jobs belong to a principal (the bearer token's name; '' for
 * requests without authentication and for jobs stored before), and an
 * idempotency key is unique per principal: the key moves from idem_key
 * (unique across all jobs; from now on always NULL, kept because SQLite
 * cannot drop a UNIQUE column) to idem, unique with the principal.
 */
static const char migrate_v2_sql[] =
    "ALTER TABLE jobs ADD COLUMN principal TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE jobs ADD COLUMN idem TEXT;"
    "UPDATE jobs SET idem = idem_key, idem_key = NULL"
    " WHERE idem_key IS NOT NULL;"
    "CREATE UNIQUE INDEX jobs_by_idem ON jobs (principal, idem)"
    " WHERE idem IS NOT NULL;"
    "CREATE INDEX jobs_by_principal ON jobs (principal, created_ms, id);"
    "PRAGMA user_version = 2;";

/*
 * Version 3: result documents are stored deflated (store_z.h) in
 * document_z with their length in document_len; document stays for rows
 * written before (read as they are) and is NULL for new ones. A variant
 * queued again after its lease expired is not claimed before
 * not_before_ms (the retry backoff).
 */
static const char migrate_v3_sql[] =
    "ALTER TABLE variants ADD COLUMN document_z BLOB;"
    "ALTER TABLE variants ADD COLUMN document_len INTEGER NOT NULL"
    " DEFAULT 0;"
    "ALTER TABLE variants ADD COLUMN not_before_ms INTEGER NOT NULL"
    " DEFAULT 0;"
    "PRAGMA user_version = 3;";

/* The columns job_read() expects, in its order. */
#define JOB_COLS                                                               \
    "id, name, state, total, done, succeeded, failed, created_ms, "            \
    "started_ms, finished_ms, expires_ms, principal"
#define JOB_NCOLS 12

/* State numbers as they appear in the SQL below (the enums' values). */
_Static_assert(STORE_JOB_QUEUED == 0 && STORE_JOB_RUNNING == 1 &&
                   STORE_JOB_SUCCEEDED == 2 && STORE_JOB_FAILED == 3 &&
                   STORE_JOB_CANCELLED == 4,
               "job states are numbered as in the SQL");
_Static_assert(STORE_VARIANT_QUEUED == 0 && STORE_VARIANT_RUNNING == 1 &&
                   STORE_VARIANT_SUCCEEDED == 2 &&
                   STORE_VARIANT_FAILED == 3 && STORE_VARIANT_CANCELLED == 4,
               "variant states are numbered as in the SQL");

enum stmt_id {
    S_BEGIN, S_COMMIT, S_ROLLBACK, S_JOB_GET, S_JOB_BY_KEY, S_JOB_INSERT,
    S_VARIANT_INSERT, S_CURSOR, S_LIST_ALL, S_LIST_STATE, S_CURSOR_MINE,
    S_LIST_MINE, S_LIST_MINE_STATE, S_CLAIM_PICK,
    S_CLAIM_VARIANT, S_CLAIM_JOB, S_RENEW, S_FINISH, S_JOB_TALLY,
    S_CANCEL_VARIANTS, S_CANCEL_JOB, S_VARIANT_GET, S_REQUEUE, S_GIVEUP_PICK,
    S_RELEASE, S_PURGE, S_COUNT_JOBS, S_COUNT_VARIANTS, S_COUNT_QUEUED,
    S_EACH_VARIANT, S_SYNC_NORMAL, S_SYNC_FULL, S_CLAIM_PICK_STARTED,
    STMT_COUNT
};

/* One prepared statement: its text and what it does (for messages). */
struct stmt_def {
    const char *sql;  /* SQL with numbered parameters ?1, ?2, ... */
    const char *what; /* names the step in error messages */
};

/*
 * Job end state (S_JOB_TALLY): a finished variant adds to done and to
 * succeeded or failed (?2 is 1 for success); the last one sets succeeded
 * when any succeeded, else failed, with finished_ms and expires_ms. A
 * cancelled job keeps its state and times. The right-hand sides read the
 * row as it was before the update.
 */
static const struct stmt_def stmt_defs[STMT_COUNT] = {
    [S_BEGIN] = {"BEGIN IMMEDIATE", "begin"},
    [S_COMMIT] = {"COMMIT", "commit"},
    [S_ROLLBACK] = {"ROLLBACK", "rollback"},
    [S_JOB_GET] = {"SELECT " JOB_COLS " FROM jobs WHERE id = ?1", "read job"},
    [S_JOB_BY_KEY] = {"SELECT " JOB_COLS ", request FROM jobs"
                      " WHERE principal = ?1 AND idem = ?2",
                      "look up idempotency key"},
    [S_JOB_INSERT] = {"INSERT INTO jobs (id, name, idem, request,"
                      " airfoil, state, total, created_ms, principal)"
                      " VALUES (?1, ?2, ?3, ?4, ?5, 0, ?6, ?7, ?8)",
                      "insert job"},
    [S_VARIANT_INSERT] = {"INSERT INTO variants (job_id, k, job_created_ms,"
                          " state, recipe, parameters)"
                          " VALUES (?1, ?2, ?3, 0, ?4, ?5)",
                          "insert variant"},
    [S_CURSOR] = {"SELECT created_ms FROM jobs WHERE id = ?1", "read cursor"},
    [S_LIST_ALL] = {"SELECT " JOB_COLS " FROM jobs"
                    " WHERE (created_ms, id) < (?1, ?2)"
                    " ORDER BY created_ms DESC, id DESC LIMIT ?3",
                    "list jobs"},
    [S_LIST_STATE] = {"SELECT " JOB_COLS " FROM jobs"
                      " WHERE state = ?4 AND (created_ms, id) < (?1, ?2)"
                      " ORDER BY created_ms DESC, id DESC LIMIT ?3",
                      "list jobs"},
    [S_CURSOR_MINE] = {"SELECT created_ms FROM jobs WHERE id = ?1"
                       " AND principal = ?2",
                       "read cursor"},
    [S_LIST_MINE] = {"SELECT " JOB_COLS " FROM jobs"
                     " WHERE principal = ?4 AND (created_ms, id) < (?1, ?2)"
                     " ORDER BY created_ms DESC, id DESC LIMIT ?3",
                     "list jobs"},
    [S_LIST_MINE_STATE] = {"SELECT " JOB_COLS " FROM jobs"
                           " WHERE state = ?4 AND principal = ?5"
                           " AND (created_ms, id) < (?1, ?2)"
                           " ORDER BY created_ms DESC, id DESC LIMIT ?3",
                           "list jobs"},
    [S_CLAIM_PICK] = {"SELECT v.job_id, v.k, v.attempts, v.recipe, j.airfoil"
                      " FROM variants AS v JOIN jobs AS j ON j.id = v.job_id"
                      " WHERE v.state = 0 AND j.state <> 4"
                      " AND v.not_before_ms <= ?2"
                      " ORDER BY v.job_created_ms, v.job_id, v.k LIMIT ?1",
                      "pick a queued variant"},
    [S_CLAIM_VARIANT] = {"UPDATE variants SET state = 1,"
                         " attempts = attempts + 1, lease_owner = ?3,"
                         " lease_expires_ms = ?4"
                         " WHERE job_id = ?1 AND k = ?2 AND state = 0",
                         "claim variant"},
    [S_CLAIM_JOB] = {"UPDATE jobs SET"
                     " state = CASE WHEN state = 0 THEN 1 ELSE state END,"
                     " started_ms = CASE WHEN started_ms = 0 THEN ?2"
                     " ELSE started_ms END WHERE id = ?1",
                     "start job"},
    [S_RENEW] = {"UPDATE variants SET lease_expires_ms = ?2"
                 " WHERE state = 1 AND lease_owner = ?1",
                 "renew leases"},
    [S_FINISH] = {"UPDATE variants SET state = ?4, summary = ?5,"
                  " document = NULL, document_z = ?6, document_len = ?8,"
                  " error = ?7, lease_owner = NULL,"
                  " lease_expires_ms = 0 WHERE job_id = ?1 AND k = ?2"
                  " AND state = 1 AND lease_owner = ?3"
                  " AND (?9 = 0 OR attempts = ?9)",
                  "finish variant"},
    [S_JOB_TALLY] = {"UPDATE jobs SET done = done + 1,"
                     " succeeded = succeeded + ?2, failed = failed + 1 - ?2,"
                     " state = CASE WHEN state = 4 OR done + 1 < total"
                     " THEN state WHEN succeeded + ?2 > 0 THEN 2 ELSE 3 END,"
                     " finished_ms = CASE WHEN state = 4 OR done + 1 < total"
                     " THEN finished_ms ELSE ?3 END,"
                     " expires_ms = CASE WHEN state = 4 OR done + 1 < total"
                     " THEN expires_ms ELSE ?4 END WHERE id = ?1",
                     "count finished variant"},
    [S_CANCEL_VARIANTS] = {"UPDATE variants SET state = 4,"
                           " lease_owner = NULL, lease_expires_ms = 0"
                           " WHERE job_id = ?1 AND state IN (0, 1)",
                           "cancel variants"},
    [S_CANCEL_JOB] = {"UPDATE jobs SET state = 4, done = total,"
                      " finished_ms = ?2,"
                      " expires_ms = ?3 WHERE id = ?1",
                      "cancel job"},
    [S_VARIANT_GET] = {"SELECT state, attempts, parameters, summary,"
                       " CASE WHEN ?3 THEN document END, error,"
                       " CASE WHEN ?3 THEN document_z END, document_len"
                       " FROM variants WHERE job_id = ?1 AND k = ?2",
                       "read variant"},
    [S_REQUEUE] = {"UPDATE variants SET state = 0, lease_owner = NULL,"
                   " lease_expires_ms = 0, not_before_ms = ?1 +"
                   " min(?4, ?3 * (1 << min(max(attempts - 1, 0), 30)))"
                   " WHERE state = 1"
                   " AND lease_expires_ms < ?1 AND attempts < ?2",
                   "requeue expired variants"},
    [S_GIVEUP_PICK] = {"SELECT job_id, k, attempts, lease_owner FROM variants"
                       " WHERE state = 1 AND lease_expires_ms < ?1"
                       " AND attempts >= ?2 LIMIT 1",
                       "find exhausted variant"},
    [S_RELEASE] = {"UPDATE variants SET state = 0, lease_owner = NULL,"
                   " lease_expires_ms = 0, attempts = max(attempts - 1, 0)"
                   " WHERE state = 1 AND lease_owner = ?1",
                   "release variants"},
    [S_PURGE] = {"DELETE FROM jobs WHERE expires_ms > 0 AND expires_ms < ?1",
                 "purge jobs"},
    [S_COUNT_JOBS] = {"SELECT state, count(*) FROM jobs GROUP BY state",
                      "count jobs"},
    [S_COUNT_VARIANTS] = {"SELECT state, count(*) FROM variants"
                          " GROUP BY state",
                          "count variants"},
    [S_COUNT_QUEUED] = {"SELECT count(*) FROM variants WHERE state = 0",
                        "count queued variants"},
    [S_EACH_VARIANT] = {"SELECT k, state, attempts, parameters, summary, error"
                        " FROM variants WHERE job_id = ?1 ORDER BY k",
                        "read variants"},
    [S_SYNC_NORMAL] = {"PRAGMA synchronous = NORMAL", "relax sync"},
    [S_SYNC_FULL] = {"PRAGMA synchronous = FULL", "restore sync"},
    [S_CLAIM_PICK_STARTED] = {"SELECT v.job_id, v.k, v.attempts, v.recipe,"
                              " j.airfoil FROM variants AS v"
                              " JOIN jobs AS j ON j.id = v.job_id"
                              " WHERE v.state = 0 AND j.state = 1"
                              " AND v.not_before_ms <= ?2"
                              " ORDER BY v.job_created_ms, v.job_id, v.k"
                              " LIMIT ?1",
                              "pick a queued variant of a running job"},
};

struct store {
    /* Guards db, every statement in stmt[] and the connection's error
     * state (sqlite3_errmsg is read before it is released). Held for the
     * whole of one op; a leaf lock: nothing else is locked under it. */
    pthread_mutex_t lock;
    sqlite3 *db;                     /* the one connection */
    sqlite3_stmt *stmt[STMT_COUNT];  /* prepared at open, by stmt_id */
    struct store_settings set;       /* copied at open */
};

/* One use of a prepared statement: parameters are bound in order (1, 2,
 * ...), the first bind failure is kept and reported by the step. */
struct query {
    struct store *st; /* owner of the connection */
    sqlite3_stmt *s;  /* the statement */
    enum stmt_id id;  /* which one, for messages */
    int next;         /* index of the next parameter to bind */
    int rc;           /* first bind failure; SQLITE_OK if none */
    int changes;      /* rows changed by the last completed step */
};

static struct query
q_start(struct store *st, enum stmt_id id)
{
    return (struct query){st, st->stmt[id], id, 1, SQLITE_OK, 0};
}

/* Binds text (NULL binds SQL NULL); borrowed until q_end. */
static void
q_text(struct query *q, const char *v)
{
    if (q->rc == SQLITE_OK)
        q->rc = sqlite3_bind_text(q->s, q->next, v, -1, SQLITE_STATIC);
    q->next++;
}

static void
q_int(struct query *q, int64_t v)
{
    if (q->rc == SQLITE_OK)
        q->rc = sqlite3_bind_int64(q->s, q->next, (sqlite3_int64)v);
    q->next++;
}

/* Steps once: *row true on a result row, false when done. */
static enum cf_status
q_step(struct query *q, bool *row, struct cf_error *err)
{
    *row = false;
    if (q->rc != SQLITE_OK)
        return CF_ERROR(err, CF_EIO, "sqlite: %s: bind: %s",
                        stmt_defs[q->id].what, sqlite3_errstr(q->rc));
    int rc = sqlite3_step(q->s);
    if (rc == SQLITE_ROW) {
        *row = true;
        return CF_OK;
    }
    if (rc == SQLITE_DONE) {
        q->changes = sqlite3_changes(q->st->db);
        return CF_OK;
    }
    return CF_ERROR(err, CF_EIO, "sqlite: %s: %s", stmt_defs[q->id].what,
                    sqlite3_errmsg(q->st->db));
}

/* Resets the statement and drops its bindings (ends any read on it). */
static void
q_end(struct query *q)
{
    sqlite3_reset(q->s);
    sqlite3_clear_bindings(q->s);
}

/* Runs a statement that returns no rows, then ends it. */
static enum cf_status
q_exec(struct query *q, struct cf_error *err)
{
    bool row;
    enum cf_status rc = q_step(q, &row, err);
    q_end(q);
    return rc;
}

static void
store_lock(struct store *st)
{
    pthread_mutex_lock(&st->lock);
}

static void
store_unlock(struct store *st)
{
    pthread_mutex_unlock(&st->lock);
}

static enum cf_status
tx_begin(struct store *st, struct cf_error *err)
{
    struct query q = q_start(st, S_BEGIN);
    return q_exec(&q, err);
}

/* Commits when rc is CF_OK, else rolls back; returns the op's status. */
static enum cf_status
tx_end(struct store *st, enum cf_status rc, struct cf_error *err)
{
    if (rc == CF_OK) {
        struct query q = q_start(st, S_COMMIT);
        rc = q_exec(&q, err);
    }
    if (rc != CF_OK && !sqlite3_get_autocommit(st->db)) {
        struct query q = q_start(st, S_ROLLBACK);
        (void)q_exec(&q, NULL);
    }
    return rc;
}

/* Copies a text column into a fixed buffer ("" for NULL), truncating. */
static void
col_copy(sqlite3_stmt *s, int i, char *dst, size_t size)
{
    const unsigned char *t = sqlite3_column_text(s, i);
    snprintf(dst, size, "%s", t ? (const char *)t : "");
}

/* Allocates a copy of a text column; NULL for SQL NULL. */
static enum cf_status
col_dup(sqlite3_stmt *s, int i, char **out, struct cf_error *err)
{
    *out = NULL;
    if (sqlite3_column_type(s, i) == SQLITE_NULL)
        return CF_OK;
    const unsigned char *t = sqlite3_column_text(s, i);
    size_t n = (size_t)sqlite3_column_bytes(s, i);
    if (t)
        *out = malloc(n + 1);
    if (!*out)
        return CF_ERROR(err, CF_ENOMEM, "cannot copy a %zu-byte text", n);
    memcpy(*out, t, n);
    (*out)[n] = '\0';
    return CF_OK;
}

/* Reads the JOB_COLS of the current row. */
static void
job_read(sqlite3_stmt *s, struct store_job *out)
{
    memset(out, 0, sizeof *out);
    col_copy(s, 0, out->id, sizeof out->id);
    col_copy(s, 1, out->name, sizeof out->name);
    out->state = (enum store_job_state)sqlite3_column_int(s, 2);
    out->total = sqlite3_column_int(s, 3);
    out->done = sqlite3_column_int(s, 4);
    out->succeeded = sqlite3_column_int(s, 5);
    out->failed = sqlite3_column_int(s, 6);
    out->created_ms = sqlite3_column_int64(s, 7);
    out->started_ms = sqlite3_column_int64(s, 8);
    out->finished_ms = sqlite3_column_int64(s, 9);
    out->expires_ms = sqlite3_column_int64(s, 10);
    col_copy(s, 11, out->principal, sizeof out->principal);
}

/* Purge time of a job finishing at now_ms (saturating). */
static int64_t
expiry(const struct store *st, int64_t now_ms)
{
    if (now_ms > INT64_MAX - st->set.retention_ms)
        return INT64_MAX;
    return now_ms + st->set.retention_ms;
}

static bool
is_text(const char *s, size_t max)
{
    return s && s[0] && strlen(s) <= max;
}

/* ---- open and close ---------------------------------------------------- */

static void
sq_close_store(struct store *st)
{
    if (!st)
        return;
    for (int i = 0; i < STMT_COUNT; i++)
        sqlite3_finalize(st->stmt[i]);
    sqlite3_close(st->db);
    pthread_mutex_destroy(&st->lock);
    free(st);
}

/* Runs constant SQL (pragmas, schema) during open. */
static enum cf_status
open_exec(struct store *st, const char *path, const char *sql,
          struct cf_error *err)
{
    if (sqlite3_exec(st->db, sql, NULL, NULL, NULL) != SQLITE_OK)
        return CF_ERROR(err, CF_EIO, "store %s: %s", path,
                        sqlite3_errmsg(st->db));
    return CF_OK;
}

/* Runs a constant one-row pragma during open and reads its first column
 * as text into buf. */
static enum cf_status
open_pragma(struct store *st, const char *path, const char *sql, char *buf,
            size_t size, struct cf_error *err)
{
    sqlite3_stmt *s = NULL;
    int rc = sqlite3_prepare_v2(st->db, sql, -1, &s, NULL);
    if (rc == SQLITE_OK)
        rc = sqlite3_step(s);
    if (rc == SQLITE_ROW)
        col_copy(s, 0, buf, size);
    else
        CF_ERROR(err, CF_EIO, "store %s: %s", path, sqlite3_errmsg(st->db));
    sqlite3_finalize(s);
    return rc == SQLITE_ROW ? CF_OK : CF_EIO;
}

/* Opens the connection and sets its pragmas. */
static enum cf_status
open_db(struct store *st, const char *path, struct cf_error *err)
{
    const int flags =
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
    char mode[16];
    enum cf_status rc;

    int src = sqlite3_open_v2(path, &st->db, flags, NULL);
    if (src != SQLITE_OK)
        return CF_ERROR(err, CF_EIO, "cannot open store %s: %s", path,
                        st->db ? sqlite3_errmsg(st->db) : sqlite3_errstr(src));
    if (sqlite3_db_readonly(st->db, "main") == 1) /* write-protected file */
        return CF_ERROR(err, CF_EIO, "store %s is read-only", path);
    sqlite3_busy_timeout(st->db, st->set.busy_timeout_ms);
    rc = open_pragma(st, path, "PRAGMA journal_mode = WAL", mode, sizeof mode,
                     err);
    if (rc != CF_OK)
        return rc;
    if (strcmp(mode, "wal") != 0)
        return CF_ERROR(err, CF_EIO,
                        "store %s: cannot use the WAL journal (mode %s)", path,
                        mode);
    return open_exec(st, path,
                     "PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;",
                     err);
}

/* Creates the schema in a fresh file and migrates an older one to the
 * current version; refuses a newer version. One write transaction, so two
 * processes opening a file do not race, and a failed migration leaves
 * the file as it was. */
static enum cf_status
open_schema(struct store *st, const char *path, struct cf_error *err)
{
    char version[24];
    enum cf_status rc = open_exec(st, path, "BEGIN IMMEDIATE", err);
    if (rc != CF_OK)
        return rc;
    rc = open_pragma(st, path, "PRAGMA user_version", version,
                     sizeof version, err);
    bool known = !strcmp(version, "0") || !strcmp(version, "1") ||
                 !strcmp(version, "2") ||
                 !strcmp(version, SCHEMA_VERSION_STR);
    if (rc == CF_OK && !known)
        rc = CF_ERROR(err, CF_EIO,
                      "store %s has schema version %s; this build knows "
                      "versions up to %d",
                      path, version, SCHEMA_VERSION);
    if (rc == CF_OK && strcmp(version, "0") == 0)
        rc = open_exec(st, path, schema_sql, err);
    if (rc == CF_OK && (!strcmp(version, "0") || !strcmp(version, "1")))
        rc = open_exec(st, path, migrate_v2_sql, err);
    if (rc == CF_OK && strcmp(version, SCHEMA_VERSION_STR) != 0)
        rc = open_exec(st, path, migrate_v3_sql, err);
    if (rc == CF_OK)
        return open_exec(st, path, "COMMIT", err);
    (void)sqlite3_exec(st->db, "ROLLBACK", NULL, NULL, NULL);
    return rc;
}

static enum cf_status
open_prepare(struct store *st, const char *path, struct cf_error *err)
{
    for (int i = 0; i < STMT_COUNT; i++) {
        int rc = sqlite3_prepare_v3(st->db, stmt_defs[i].sql, -1,
                                    SQLITE_PREPARE_PERSISTENT, &st->stmt[i],
                                    NULL);
        if (rc != SQLITE_OK)
            return CF_ERROR(err, CF_EIO, "store %s: prepare %s: %s", path,
                            stmt_defs[i].what, sqlite3_errmsg(st->db));
    }
    return CF_OK;
}

static enum cf_status
check_settings(const struct store_settings *s, struct cf_error *err)
{
    if (s->busy_timeout_ms < 0)
        return CF_ERROR(err, CF_EINVAL, "busy_timeout_ms %d is negative",
                        s->busy_timeout_ms);
    if (s->max_attempts < 1)
        return CF_ERROR(err, CF_EINVAL, "max_attempts %d is below 1",
                        s->max_attempts);
    if (s->retention_ms < 0)
        return CF_ERROR(err, CF_EINVAL, "retention_ms is negative");
    if (s->retry_base_ms < 0 || s->retry_cap_ms < 0 ||
        s->retry_cap_ms > (int64_t)86400000 * 365)
        return CF_ERROR(err, CF_EINVAL, "retry backoff out of range");
    return CF_OK;
}

/* s may be NULL for the defaults. */
static enum cf_status
sq_open_store(const char *location, const struct store_settings *s,
              struct store **out, struct cf_error *err)
{
    struct store *st;
    enum cf_status rc;

    if (out)
        *out = NULL;
    if (!location || !location[0] || !out)
        return CF_ERROR(err, CF_EINVAL, "store location and out are required");
    if (s && check_settings(s, err) != CF_OK)
        return CF_EINVAL;
    st = calloc(1, sizeof *st);
    if (!st)
        return CF_ERROR(err, CF_ENOMEM, "cannot allocate the store");
    if (s)
        st->set = *s;
    else
        store_settings_default(&st->set);
    if (pthread_mutex_init(&st->lock, NULL) != 0) {
        free(st);
        return CF_ERROR(err, CF_ENOMEM, "cannot create the store lock");
    }
    rc = open_db(st, location, err);
    if (rc == CF_OK)
        rc = open_schema(st, location, err);
    if (rc == CF_OK)
        rc = open_prepare(st, location, err);
    if (rc != CF_OK) {
        sq_close_store(st);
        return rc;
    }
    *out = st;
    return CF_OK;
}

/* ---- jobs -------------------------------------------------------------- */

static enum cf_status
check_new_job(const struct store_new_job *j, struct cf_error *err)
{
    if (!is_text(j->id, STORE_ID_SIZE - 1))
        return CF_ERROR(err, CF_EINVAL, "job id must be 1 to %d bytes",
                        STORE_ID_SIZE - 1);
    if (j->name && strlen(j->name) > STORE_NAME_MAX)
        return CF_ERROR(err, CF_EINVAL, "job name longer than %d bytes",
                        STORE_NAME_MAX);
    if (j->principal && strlen(j->principal) > STORE_PRINCIPAL_MAX)
        return CF_ERROR(err, CF_EINVAL, "principal longer than %d bytes",
                        STORE_PRINCIPAL_MAX);
    if (j->idem_key && strlen(j->idem_key) > STORE_IDEM_KEY_MAX)
        return CF_ERROR(err, CF_EINVAL, "idempotency key longer than %d bytes",
                        STORE_IDEM_KEY_MAX);
    if (!j->request || !j->airfoil)
        return CF_ERROR(err, CF_EINVAL, "job request and airfoil required");
    if (j->n_variants < 1 || j->n_variants > STORE_MAX_VARIANTS)
        return CF_ERROR(err, CF_EINVAL, "n_variants %d not in 1..%d",
                        j->n_variants, STORE_MAX_VARIANTS);
    if (!j->recipes || !j->parameters)
        return CF_ERROR(err, CF_EINVAL, "job recipes and parameters required");
    for (int k = 0; k < j->n_variants; k++) {
        if (!j->recipes[k] || !j->parameters[k])
            return CF_ERROR(err, CF_EINVAL,
                            "variant %d has no recipe or parameters", k);
    }
    if (j->now_ms < 0 || j->now_ms == INT64_MAX)
        return CF_ERROR(err, CF_EINVAL, "job time out of range");
    return CF_OK;
}

static enum cf_status
job_get_locked(struct store *st, const char *id, struct store_job *out,
               bool *found, struct cf_error *err)
{
    struct query q = q_start(st, S_JOB_GET);
    q_text(&q, id);
    enum cf_status rc = q_step(&q, found, err);
    if (*found)
        job_read(q.s, out);
    q_end(&q);
    return rc;
}

/* An existing job under j's idempotency key: *found, and either replayed
 * (same request, *out is it) or a conflict. */
static enum cf_status
job_by_key(struct store *st, const struct store_new_job *j,
           struct store_job *out, bool *found, bool *replayed,
           bool *conflict, struct cf_error *err)
{
    struct query q = q_start(st, S_JOB_BY_KEY);
    q_text(&q, j->principal ? j->principal : "");
    q_text(&q, j->idem_key);
    enum cf_status rc = q_step(&q, found, err);
    if (*found) {
        const unsigned char *req = sqlite3_column_text(q.s, JOB_NCOLS);
        job_read(q.s, out);
        *replayed = req && strcmp((const char *)req, j->request) == 0;
        *conflict = !*replayed;
    }
    q_end(&q);
    if (rc == CF_OK && *conflict)
        return CF_ERROR(err, CF_EINVAL,
                        "idempotency key reused with another body");
    return rc;
}

/* *full when the queue cannot take j's variants within j->max_queued
 * (checked inside put_job's transaction, so admission is atomic). */
static enum cf_status
admit_locked(struct store *st, const struct store_new_job *j, bool *full,
             struct cf_error *err)
{
    struct query q = q_start(st, S_COUNT_QUEUED);
    bool row = false;
    enum cf_status rc = q_step(&q, &row, err);
    long queued = row ? (long)sqlite3_column_int64(q.s, 0) : 0;
    q_end(&q);
    *full = rc == CF_OK && queued + j->n_variants > j->max_queued;
    return rc;
}

static enum cf_status
put_locked(struct store *st, const struct store_new_job *j,
           struct store_job *out, bool *replayed, bool *conflict, bool *full,
           struct cf_error *err)
{
    bool has_key = j->idem_key && j->idem_key[0];
    bool found = false;
    enum cf_status rc = CF_OK;

    if (has_key)
        rc = job_by_key(st, j, out, &found, replayed, conflict, err);
    if (rc != CF_OK || found)
        return rc;
    if (j->max_queued > 0) {
        rc = admit_locked(st, j, full, err);
        if (rc != CF_OK || *full)
            return rc;
    }
    struct query q = q_start(st, S_JOB_INSERT);
    q_text(&q, j->id);
    q_text(&q, j->name ? j->name : "");
    q_text(&q, has_key ? j->idem_key : NULL);
    q_text(&q, j->request);
    q_text(&q, j->airfoil);
    q_int(&q, j->n_variants);
    q_int(&q, j->now_ms);
    q_text(&q, j->principal ? j->principal : "");
    rc = q_exec(&q, err);
    for (int k = 0; rc == CF_OK && k < j->n_variants; k++) {
        q = q_start(st, S_VARIANT_INSERT);
        q_text(&q, j->id);
        q_int(&q, k);
        q_int(&q, j->now_ms);
        q_text(&q, j->recipes[k]);
        q_text(&q, j->parameters[k]);
        rc = q_exec(&q, err);
    }
    if (rc == CF_OK)
        rc = job_get_locked(st, j->id, out, &found, err);
    return rc;
}

static enum cf_status
sq_put_job(struct store *st, const struct store_new_job *j,
           struct store_job *out, bool *replayed, bool *conflict, bool *full,
           struct cf_error *err)
{
    enum cf_status rc;

    if (!st || !j || !out || !replayed || !conflict || !full) {
        if (out)
            memset(out, 0, sizeof *out);
        return CF_ERROR(err, CF_EINVAL, "put_job: missing argument");
    }
    memset(out, 0, sizeof *out);
    *replayed = *conflict = *full = false;
    if (check_new_job(j, err) != CF_OK)
        return CF_EINVAL;
    store_lock(st);
    rc = tx_begin(st, err);
    if (rc == CF_OK)
        rc = tx_end(st, put_locked(st, j, out, replayed, conflict, full, err),
                    err);
    store_unlock(st);
    if (rc != CF_OK) {
        memset(out, 0, sizeof *out);
        *replayed = false;
    }
    return rc;
}

static enum cf_status
sq_get_job(struct store *st, const char *id, struct store_job *out,
           bool *found, struct cf_error *err)
{
    enum cf_status rc;

    if (out)
        memset(out, 0, sizeof *out);
    if (found)
        *found = false;
    if (!st || !id || !out || !found)
        return CF_ERROR(err, CF_EINVAL, "get_job: missing argument");
    store_lock(st);
    rc = job_get_locked(st, id, out, found, err);
    store_unlock(st);
    if (rc != CF_OK) {
        memset(out, 0, sizeof *out);
        *found = false;
    }
    return rc;
}

/* Fills one page; the query asks for limit + 1 rows to learn *more. */
static enum cf_status
list_locked(struct store *st, const char *principal, const char *cursor,
            int state_filter, int limit, struct store_job *out, int *count,
            bool *more, struct cf_error *err)
{
    int64_t after_ms = INT64_MAX; /* no cursor: before every job */
    bool row = false;
    struct query q = q_start(st, principal ? S_CURSOR_MINE : S_CURSOR);
    enum cf_status rc = CF_OK;
    enum stmt_id list = principal
                            ? (state_filter >= 0 ? S_LIST_MINE_STATE
                                                 : S_LIST_MINE)
                            : (state_filter >= 0 ? S_LIST_STATE : S_LIST_ALL);

    if (cursor && cursor[0]) {
        q_text(&q, cursor);
        if (principal)
            q_text(&q, principal);
        rc = q_step(&q, &row, err);
        if (row)
            after_ms = sqlite3_column_int64(q.s, 0);
        q_end(&q);
        if (rc == CF_OK && !row)
            return CF_ERROR(err, CF_EINVAL, "unknown cursor");
    }
    q = q_start(st, list);
    q_int(&q, after_ms);
    q_text(&q, cursor && cursor[0] ? cursor : "");
    q_int(&q, limit + 1);
    if (state_filter >= 0)
        q_int(&q, state_filter);
    if (principal)
        q_text(&q, principal);
    while (rc == CF_OK) {
        rc = q_step(&q, &row, err);
        if (!row)
            break;
        if (*count == limit) {
            *more = true;
            break;
        }
        job_read(q.s, &out[(*count)++]);
    }
    q_end(&q);
    return rc;
}

static enum cf_status
sq_list_jobs(struct store *st, const char *principal, const char *cursor,
             int state_filter, int limit, struct store_job *out, int *count,
             bool *more, struct cf_error *err)
{
    enum cf_status rc;

    if (count)
        *count = 0;
    if (more)
        *more = false;
    if (!st || !out || !count || !more)
        return CF_ERROR(err, CF_EINVAL, "list_jobs: missing argument");
    if (limit < 1 || limit > STORE_LIST_MAX)
        return CF_ERROR(err, CF_EINVAL, "limit %d not in 1..%d", limit,
                        STORE_LIST_MAX);
    if (state_filter >= STORE_JOB_STATE_COUNT)
        return CF_ERROR(err, CF_EINVAL, "unknown job state %d", state_filter);
    store_lock(st);
    rc = list_locked(st, principal, cursor, state_filter, limit, out, count,
                     more, err);
    store_unlock(st);
    if (rc != CF_OK) {
        *count = 0;
        *more = false;
    }
    return rc;
}

/* ---- variants ---------------------------------------------------------- */

/* Claims up to max queued variants: the pick is read to the end first
 * (its strings copied), then every row is updated, so no statement
 * writes the table while another still walks it. */
static enum cf_status
claim_locked(struct store *st, const char *owner, int64_t now_ms,
             int64_t lease_ms, int max, bool started_only,
             struct store_claim *out, int *n, struct cf_error *err)
{
    struct query q =
        q_start(st, started_only ? S_CLAIM_PICK_STARTED : S_CLAIM_PICK);
    enum cf_status rc = CF_OK;
    bool row = true;

    q_int(&q, max);
    q_int(&q, now_ms);
    while (rc == CF_OK && *n < max) {
        rc = q_step(&q, &row, err);
        if (rc != CF_OK || !row)
            break;
        struct store_claim *c = &out[(*n)++];
        col_copy(q.s, 0, c->job_id, sizeof c->job_id);
        c->variant = sqlite3_column_int(q.s, 1);
        c->attempt = sqlite3_column_int(q.s, 2) + 1;
        rc = col_dup(q.s, 3, &c->recipe, err);
        if (rc == CF_OK)
            rc = col_dup(q.s, 4, &c->airfoil, err);
    }
    q_end(&q);
    int64_t until =
        lease_ms > INT64_MAX - now_ms ? INT64_MAX : now_ms + lease_ms;
    for (int i = 0; rc == CF_OK && i < *n; i++) {
        q = q_start(st, S_CLAIM_VARIANT);
        q_text(&q, out[i].job_id);
        q_int(&q, out[i].variant);
        q_text(&q, owner);
        q_int(&q, until);
        rc = q_exec(&q, err);
        if (rc == CF_OK && q.changes != 1)
            rc = CF_ERROR(err, CF_EINTERNAL,
                          "claimed variant was not queued");
        if (rc == CF_OK && (i == 0 ||
                            strcmp(out[i].job_id, out[i - 1].job_id) != 0)) {
            q = q_start(st, S_CLAIM_JOB);
            q_text(&q, out[i].job_id);
            q_int(&q, now_ms);
            rc = q_exec(&q, err);
        }
    }
    return rc;
}

/* A claim commits without waiting for the disk (synchronous = NORMAL
 * for its transaction only): if the machine loses power before the next
 * full commit, the claim is undone and the variant is simply queued
 * again, which is what an expired lease leads to as well. Every result
 * is written by a full commit, which syncs the claims before it. */
static enum cf_status
sq_claim_batch(struct store *st, const char *owner, int64_t now_ms,
               int64_t lease_ms, int max, bool started_only,
               struct store_claim *out, int *n, struct cf_error *err)
{
    enum cf_status rc;

    if (n)
        *n = 0;
    if (!st || !out || !n || !is_text(owner, STORE_OWNER_SIZE - 1))
        return CF_ERROR(err, CF_EINVAL,
                        "claim: missing argument or bad owner");
    if (max < 1 || max > STORE_CLAIM_BATCH_MAX)
        return CF_ERROR(err, CF_EINVAL, "claim: max %d not in 1..%d", max,
                        STORE_CLAIM_BATCH_MAX);
    if (lease_ms <= 0)
        return CF_ERROR(err, CF_EINVAL, "lease_ms must be positive");
    for (int i = 0; i < max; i++)
        store_claim_init(&out[i]);
    store_lock(st);
    struct query q = q_start(st, S_SYNC_NORMAL);
    rc = q_exec(&q, err);
    if (rc == CF_OK)
        rc = tx_begin(st, err);
    if (rc == CF_OK)
        rc = tx_end(st,
                    claim_locked(st, owner, now_ms, lease_ms, max,
                                 started_only, out, n, err),
                    err);
    q = q_start(st, S_SYNC_FULL);
    enum cf_status back = q_exec(&q, rc == CF_OK ? err : NULL);
    if (rc == CF_OK)
        rc = back;
    store_unlock(st);
    if (rc != CF_OK) {
        for (int i = 0; i < *n; i++)
            store_claim_clear(&out[i]);
        *n = 0;
    }
    return rc;
}

static enum cf_status
sq_claim_next(struct store *st, const char *owner, int64_t now_ms,
              int64_t lease_ms, struct store_claim *out, bool *claimed,
              struct cf_error *err)
{
    int n = 0;
    store_claim_init(out);
    if (claimed)
        *claimed = false;
    if (!out || !claimed) {
        return CF_ERROR(err, CF_EINVAL, "claim_next: missing argument");
    }
    enum cf_status rc =
        sq_claim_batch(st, owner, now_ms, lease_ms, 1, false, out, &n, err);
    *claimed = rc == CF_OK && n == 1;
    return rc;
}

static enum cf_status
sq_renew_leases(struct store *st, const char *owner, int64_t now_ms,
                int64_t lease_ms, struct cf_error *err)
{
    enum cf_status rc;

    if (!st || !is_text(owner, STORE_OWNER_SIZE - 1) || lease_ms <= 0)
        return CF_ERROR(err, CF_EINVAL, "renew_leases: bad argument");
    store_lock(st);
    struct query q = q_start(st, S_RENEW);
    q_text(&q, owner);
    q_int(&q, lease_ms > INT64_MAX - now_ms ? INT64_MAX : now_ms + lease_ms);
    rc = q_exec(&q, err);
    store_unlock(st);
    return rc;
}

/* A finish with its document already deflated (packed outside the
 * lock). */
struct packed_finish {
    const struct store_finish *f;
    unsigned char *z; /* deflated here; NULL for a failure or when the
                       * caller packed it (f->packed) */
    size_t z_len, len; /* its bytes, the document's */
};

/* The deflated bytes of p (the caller's or our own). */
static const unsigned char *
packed_bytes(const struct packed_finish *p)
{
    return p->f->packed && p->f->succeeded ? p->f->packed : p->z;
}

/* The exactly-once write: only the lease holder of a running variant
 * changes it, then the job is tallied in the same transaction. */
static enum cf_status
finish_locked(struct store *st, const struct packed_finish *p, int64_t now_ms,
              bool *written, struct cf_error *err)
{
    const struct store_finish *f = p->f;
    struct query q = q_start(st, S_FINISH);
    enum cf_status rc;

    *written = false;
    q_text(&q, f->job_id);
    q_int(&q, f->variant);
    q_text(&q, f->owner);
    q_int(&q, f->succeeded ? STORE_VARIANT_SUCCEEDED : STORE_VARIANT_FAILED);
    q_text(&q, f->succeeded ? f->summary : NULL);
    if (q.rc == SQLITE_OK)
        q.rc = packed_bytes(p) ? sqlite3_bind_blob64(q.s, q.next,
                                                     packed_bytes(p),
                                          (sqlite3_uint64)p->z_len,
                                          SQLITE_STATIC)
                    : sqlite3_bind_null(q.s, q.next);
    q.next++;
    q_text(&q, f->succeeded ? NULL : f->error);
    q_int(&q, (int64_t)p->len);
    q_int(&q, f->attempt > 0 ? f->attempt : 0);
    rc = q_exec(&q, err);
    if (rc != CF_OK || q.changes == 0)
        return rc;
    q = q_start(st, S_JOB_TALLY);
    q_text(&q, f->job_id);
    q_int(&q, f->succeeded ? 1 : 0);
    q_int(&q, now_ms);
    q_int(&q, expiry(st, now_ms));
    rc = q_exec(&q, err);
    *written = rc == CF_OK;
    return rc;
}

static enum cf_status
check_finish(const struct store_finish *f, struct cf_error *err)
{
    if (!f->job_id || !f->owner || f->variant < 0)
        return CF_ERROR(err, CF_EINVAL, "finish: bad argument");
    if (f->succeeded
            ? !f->summary || (!f->document && (!f->packed || !f->packed_len))
            : !f->error)
        return CF_ERROR(err, CF_EINVAL,
                        f->succeeded ? "a success needs summary and document"
                                     : "a failure needs its error");
    return CF_OK;
}

static enum cf_status
sq_finish_batch(struct store *st, const struct store_finish *items, int n,
                int64_t now_ms, bool *written, struct cf_error *err)
{
    enum cf_status rc = CF_OK;

    if (!st || !items || !written || n < 1 || n > STORE_FINISH_BATCH_MAX)
        return CF_ERROR(err, CF_EINVAL, "finish_batch: bad argument");
    for (int i = 0; i < n; i++)
        written[i] = false;
    for (int i = 0; i < n && rc == CF_OK; i++)
        rc = check_finish(&items[i], err);
    if (rc != CF_OK)
        return rc;
    struct packed_finish *p = calloc((size_t)n, sizeof *p);
    if (!p)
        return CF_ERROR(err, CF_ENOMEM, "finish_batch: out of memory");
    for (int i = 0; i < n && rc == CF_OK; i++) {
        p[i].f = &items[i];
        if (items[i].succeeded && items[i].packed) {
            p[i].len = items[i].document_len;
            p[i].z_len = items[i].packed_len;
        } else if (items[i].succeeded) {
            p[i].len = strlen(items[i].document);
            rc = store_z_pack(items[i].document, p[i].len, &p[i].z,
                              &p[i].z_len, err);
        }
    }
    if (rc == CF_OK) {
        store_lock(st);
        rc = tx_begin(st, err);
        enum cf_status in = rc;
        for (int i = 0; i < n && in == CF_OK; i++)
            in = finish_locked(st, &p[i], now_ms, &written[i], err);
        if (rc == CF_OK)
            rc = tx_end(st, in, err);
        store_unlock(st);
    }
    for (int i = 0; i < n; i++) {
        free(p[i].z);
        if (rc != CF_OK)
            written[i] = false;
    }
    free(p);
    return rc;
}

static enum cf_status
sq_finish_variant(struct store *st, const char *job_id, int variant,
                  const char *owner, bool succeeded, const char *summary,
                  const char *document, const char *error, int64_t now_ms,
                  bool *written, struct cf_error *err)
{
    if (written)
        *written = false;
    if (!written)
        return CF_ERROR(err, CF_EINVAL, "finish_variant: bad argument");
    struct store_finish f = {job_id, variant,  owner, succeeded, summary,
                             document, error, NULL,  0,         0, 0};
    return sq_finish_batch(st, &f, 1, now_ms, written, err);
}

static enum cf_status
cancel_locked(struct store *st, const char *id, int64_t now_ms,
              struct store_job *out, bool *found, bool *was_finished,
              struct cf_error *err)
{
    enum cf_status rc = job_get_locked(st, id, out, found, err);
    if (rc != CF_OK || !*found)
        return rc;
    if (out->state != STORE_JOB_QUEUED && out->state != STORE_JOB_RUNNING) {
        *was_finished = true;
        return CF_OK;
    }
    struct query q = q_start(st, S_CANCEL_VARIANTS);
    q_text(&q, id);
    rc = q_exec(&q, err);
    if (rc != CF_OK)
        return rc;
    q = q_start(st, S_CANCEL_JOB);
    q_text(&q, id);
    q_int(&q, now_ms);
    q_int(&q, expiry(st, now_ms));
    rc = q_exec(&q, err);
    return rc == CF_OK ? job_get_locked(st, id, out, found, err) : rc;
}

static enum cf_status
sq_cancel_job(struct store *st, const char *id, int64_t now_ms,
              struct store_job *out, bool *found, bool *was_finished,
              struct cf_error *err)
{
    enum cf_status rc;

    if (out)
        memset(out, 0, sizeof *out);
    if (found)
        *found = false;
    if (was_finished)
        *was_finished = false;
    if (!st || !id || !out || !found || !was_finished)
        return CF_ERROR(err, CF_EINVAL, "cancel_job: missing argument");
    store_lock(st);
    rc = tx_begin(st, err);
    if (rc == CF_OK)
        rc = tx_end(st,
                    cancel_locked(st, id, now_ms, out, found, was_finished,
                                  err),
                    err);
    store_unlock(st);
    if (rc != CF_OK) {
        memset(out, 0, sizeof *out);
        *found = *was_finished = false;
    }
    return rc;
}

static enum cf_status
variant_locked(struct store *st, const char *job_id, int variant,
               bool with_document, struct store_variant *out, bool *found,
               struct cf_error *err)
{
    struct query q = q_start(st, S_VARIANT_GET);
    q_text(&q, job_id);
    q_int(&q, variant);
    q_int(&q, with_document ? 1 : 0);
    enum cf_status rc = q_step(&q, found, err);
    if (*found) {
        out->state = (enum store_variant_state)sqlite3_column_int(q.s, 0);
        out->attempts = sqlite3_column_int(q.s, 1);
        rc = col_dup(q.s, 2, &out->parameters, err);
        if (rc == CF_OK)
            rc = col_dup(q.s, 3, &out->summary, err);
        if (rc == CF_OK)
            rc = col_dup(q.s, 4, &out->document, err);
        if (rc == CF_OK)
            rc = col_dup(q.s, 5, &out->error, err);
        if (rc == CF_OK && !out->document &&
            sqlite3_column_type(q.s, 6) == SQLITE_BLOB)
            rc = store_z_unpack(sqlite3_column_blob(q.s, 6),
                                (size_t)sqlite3_column_bytes(q.s, 6),
                                (size_t)sqlite3_column_int64(q.s, 7),
                                &out->document, err);
    }
    q_end(&q);
    return rc;
}

/* Borrowed text of a column (NULL for SQL NULL). */
static char *
col_peek(sqlite3_stmt *s, int i)
{
    if (sqlite3_column_type(s, i) == SQLITE_NULL)
        return NULL;
    return (char *)(uintptr_t)sqlite3_column_text(s, i);
}

static enum cf_status
sq_each_variant(struct store *st, const char *job_id, store_variant_fn fn,
                void *ctx, bool *found, struct cf_error *err)
{
    if (found)
        *found = false;
    if (!st || !job_id || !fn || !found)
        return CF_ERROR(err, CF_EINVAL, "each_variant: missing argument");
    store_lock(st);
    struct query q = q_start(st, S_EACH_VARIANT);
    q_text(&q, job_id);
    bool row = true;
    enum cf_status rc = CF_OK;
    while (rc == CF_OK) {
        rc = q_step(&q, &row, err);
        if (rc != CF_OK || !row)
            break;
        *found = true;
        struct store_variant v;
        store_variant_init(&v);
        v.state = (enum store_variant_state)sqlite3_column_int(q.s, 1);
        v.attempts = sqlite3_column_int(q.s, 2);
        v.parameters = col_peek(q.s, 3);
        v.summary = col_peek(q.s, 4);
        v.error = col_peek(q.s, 5);
        rc = fn(ctx, sqlite3_column_int(q.s, 0), &v);
    }
    q_end(&q);
    store_unlock(st);
    return rc;
}

static enum cf_status
sq_get_variant(struct store *st, const char *job_id, int variant,
               bool with_document, struct store_variant *out, bool *found,
               struct cf_error *err)
{
    enum cf_status rc;

    store_variant_init(out);
    if (found)
        *found = false;
    if (!st || !job_id || !out || !found)
        return CF_ERROR(err, CF_EINVAL, "get_variant: missing argument");
    if (variant < 0)
        return CF_OK;
    store_lock(st);
    rc = variant_locked(st, job_id, variant, with_document, out, found, err);
    store_unlock(st);
    if (rc != CF_OK) {
        store_variant_clear(out);
        *found = false;
    }
    return rc;
}

/* Fails one running variant whose lease expired after its last allowed
 * attempt, as its lease holder would; *any false when none is left. */
static enum cf_status
give_up_one(struct store *st, int64_t now_ms, bool *any, struct cf_error *err)
{
    char job_id[STORE_ID_SIZE], owner[STORE_OWNER_SIZE], problem[192];
    int variant = 0;
    bool written = false;
    struct query q = q_start(st, S_GIVEUP_PICK);

    q_int(&q, now_ms);
    q_int(&q, st->set.max_attempts);
    enum cf_status rc = q_step(&q, any, err);
    if (*any) {
        col_copy(q.s, 0, job_id, sizeof job_id);
        variant = sqlite3_column_int(q.s, 1);
        snprintf(problem, sizeof problem,
                 "{\"type\":\"urn:cfacs:problem:internal\","
                 "\"title\":\"Internal error\",\"status\":500,"
                 "\"detail\":\"gave up after %d attempts\"}",
                 sqlite3_column_int(q.s, 2));
        col_copy(q.s, 3, owner, sizeof owner);
    }
    q_end(&q);
    if (rc != CF_OK || !*any)
        return rc;
    struct store_finish fin = {job_id, variant, owner, false, NULL,
                               NULL,   problem, NULL,  0,     0, 0};
    struct packed_finish pf = {&fin, NULL, 0, 0};
    rc = finish_locked(st, &pf, now_ms, &written, err);
    if (rc == CF_OK && !written)
        return CF_ERROR(err, CF_EINTERNAL, "cannot fail variant %d of %s",
                        variant, job_id);
    return rc;
}

static enum cf_status
reclaim_locked(struct store *st, int64_t now_ms, int *reclaimed,
               struct cf_error *err)
{
    struct query q = q_start(st, S_REQUEUE);
    bool any = true;

    q_int(&q, now_ms);
    q_int(&q, st->set.max_attempts);
    q_int(&q, st->set.retry_base_ms);
    q_int(&q, st->set.retry_cap_ms);
    enum cf_status rc = q_exec(&q, err);
    if (rc == CF_OK)
        *reclaimed = q.changes;
    while (rc == CF_OK) {
        rc = give_up_one(st, now_ms, &any, err);
        if (rc != CF_OK || !any)
            break;
        (*reclaimed)++;
    }
    return rc;
}

static enum cf_status
sq_reclaim_expired(struct store *st, int64_t now_ms, int *reclaimed,
                   struct cf_error *err)
{
    enum cf_status rc;

    if (reclaimed)
        *reclaimed = 0;
    if (!st || !reclaimed)
        return CF_ERROR(err, CF_EINVAL, "reclaim_expired: missing argument");
    store_lock(st);
    rc = tx_begin(st, err);
    if (rc == CF_OK)
        rc = tx_end(st, reclaim_locked(st, now_ms, reclaimed, err), err);
    store_unlock(st);
    if (rc != CF_OK)
        *reclaimed = 0;
    return rc;
}

/* One statement, so autocommit makes it atomic and durable. */
static enum cf_status
sq_release_owner(struct store *st, const char *owner, struct cf_error *err)
{
    enum cf_status rc;

    if (!st || !is_text(owner, STORE_OWNER_SIZE - 1))
        return CF_ERROR(err, CF_EINVAL, "release_owner: bad argument");
    store_lock(st);
    struct query q = q_start(st, S_RELEASE);
    q_text(&q, owner);
    rc = q_exec(&q, err);
    store_unlock(st);
    return rc;
}

/* One statement; the variants go by ON DELETE CASCADE, which
 * sqlite3_changes does not count, so *purged counts jobs. */
static enum cf_status
sq_purge_expired(struct store *st, int64_t now_ms, int *purged,
                 struct cf_error *err)
{
    enum cf_status rc;

    if (purged)
        *purged = 0;
    if (!st || !purged)
        return CF_ERROR(err, CF_EINVAL, "purge_expired: missing argument");
    store_lock(st);
    struct query q = q_start(st, S_PURGE);
    q_int(&q, now_ms);
    rc = q_exec(&q, err);
    store_unlock(st);
    *purged = rc == CF_OK ? q.changes : 0;
    return rc;
}

/* Adds the (state, count) rows of one GROUP BY query into by_state[n]. */
static enum cf_status
count_rows(struct store *st, enum stmt_id id, long *by_state, int n,
           struct cf_error *err)
{
    struct query q = q_start(st, id);
    bool row = true;
    enum cf_status rc = CF_OK;

    while (rc == CF_OK && row) {
        rc = q_step(&q, &row, err);
        int s = row ? sqlite3_column_int(q.s, 0) : -1;
        if (s >= 0 && s < n)
            by_state[s] = (long)sqlite3_column_int64(q.s, 1);
    }
    q_end(&q);
    return rc;
}

static enum cf_status
sq_counts(struct store *st, struct store_counts *out, struct cf_error *err)
{
    enum cf_status rc;

    if (out)
        memset(out, 0, sizeof *out);
    if (!st || !out)
        return CF_ERROR(err, CF_EINVAL, "counts: missing argument");
    store_lock(st);
    rc = count_rows(st, S_COUNT_JOBS, out->jobs, STORE_JOB_STATE_COUNT, err);
    if (rc == CF_OK)
        rc = count_rows(st, S_COUNT_VARIANTS, out->variants,
                        STORE_VARIANT_STATE_COUNT, err);
    store_unlock(st);
    if (rc != CF_OK)
        memset(out, 0, sizeof *out);
    return rc;
}

const struct store_ops store_sqlite_ops = {
    .name = "sqlite",
    .open_store = sq_open_store,
    .close_store = sq_close_store,
    .put_job = sq_put_job,
    .get_job = sq_get_job,
    .list_jobs = sq_list_jobs,
    .claim_next = sq_claim_next,
    .claim_batch = sq_claim_batch,
    .renew_leases = sq_renew_leases,
    .finish_variant = sq_finish_variant,
    .finish_batch = sq_finish_batch,
    .each_variant = sq_each_variant,
    .cancel_job = sq_cancel_job,
    .get_variant = sq_get_variant,
    .reclaim_expired = sq_reclaim_expired,
    .release_owner = sq_release_owner,
    .purge_expired = sq_purge_expired,
    .counts = sq_counts,
};
