/*
 * test_store_principal.c - jobs that belong to principals in the SQLite
 * job store (server/store_sqlite.c, schema version 2): the submitter is
 * stored and read back, lists keep to one principal (and a cursor of
 * another principal's job is refused like an unknown one), idempotency
 * keys of two principals never meet, and a version 1 file made by the
 * first released schema is migrated in place with its jobs and keys kept.
 * Real files in a fresh folder under /tmp, removed at the end.
 */
#include "server/store.h"
#include "tests/check.h"

#include <sqlite3.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define T0 ((int64_t)1765432100123)
#define AIRFOIL "{\"upper\":[[0,0],[1,0.0013]]}"

static const struct store_ops *const ops = &store_sqlite_ops;
static char tmpdir[64];
static const char *const recipes[2] = {"{\"steps\":[]}", "{\"steps\":[]}"};
static const char *const params[2] = {"{}", "{}"};

static struct store *
open_file(const char *name)
{
    char path[160];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    struct store *st = NULL;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(ops->open_store(path, NULL, &st, &err) == CF_OK && st, "open %s: %s",
          path, err.msg);
    return st;
}

/* Puts job id of principal with key (NULL: none) and request text; the
 * status, with the flags and the stored (or replayed) job. */
static enum cf_status
put(struct store *st, const char *id, const char *principal, const char *key,
    const char *request, int64_t now, struct store_job *out, bool *replayed,
    bool *conflict)
{
    struct store_new_job j = {id,      "",     key, request, AIRFOIL,  2,
                              recipes, params, now, 0,       principal};
    bool full = false;
    return ops->put_job(st, &j, out, replayed, conflict, &full, NULL);
}

static void
test_owner_and_lists(void)
{
    struct store *st = open_file("owner.db");
    if (!st)
        return;
    struct store_job out;
    bool rep, con, found;
    CHECK(put(st, "j-a1", "alice", NULL, "{}", T0, &out, &rep, &con) == CF_OK,
          "alice 1");
    CHECK(!strcmp(out.principal, "alice"), "put returns the principal %s",
          out.principal);
    CHECK(put(st, "j-b1", "bob", NULL, "{}", T0 + 1, &out, &rep, &con) == CF_OK,
          "bob 1");
    CHECK(put(st, "j-a2", "alice", NULL, "{}", T0 + 2, &out, &rep, &con) ==
              CF_OK,
          "alice 2");
    CHECK(put(st, "j-n1", NULL, NULL, "{}", T0 + 3, &out, &rep, &con) == CF_OK,
          "anonymous");
    CHECK(ops->get_job(st, "j-b1", &out, &found, NULL) == CF_OK && found &&
              !strcmp(out.principal, "bob"),
          "get_job reads the principal: %s", out.principal);
    CHECK(ops->get_job(st, "j-n1", &out, &found, NULL) == CF_OK && found &&
              out.principal[0] == '\0',
          "no principal is the empty one");

    struct store_job page[8];
    int n = 0;
    bool more = false;
    CHECK(ops->list_jobs(st, "alice", NULL, -1, 8, page, &n, &more, NULL) ==
                  CF_OK &&
              n == 2 && !strcmp(page[0].id, "j-a2") &&
              !strcmp(page[1].id, "j-a1"),
          "alice lists her 2 jobs, newest first (%d)", n);
    CHECK(ops->list_jobs(st, "alice", NULL, STORE_JOB_QUEUED, 1, page, &n,
                         &more, NULL) == CF_OK &&
              n == 1 && more && !strcmp(page[0].id, "j-a2"),
          "state filter and paging within one principal");
    CHECK(ops->list_jobs(st, "alice", "j-a2", -1, 8, page, &n, &more, NULL) ==
                  CF_OK &&
              n == 1 && !strcmp(page[0].id, "j-a1"),
          "alice's cursor continues her list");
    struct cf_error err;
    cf_error_init(&err);
    CHECK(ops->list_jobs(st, "alice", "j-b1", -1, 8, page, &n, &more, &err) ==
                  CF_EINVAL &&
              n == 0,
          "bob's job as alice's cursor is an unknown cursor");
    CHECK(ops->list_jobs(st, NULL, NULL, -1, 8, page, &n, &more, NULL) ==
                  CF_OK &&
              n == 4,
          "NULL principal lists all %d", n);
    CHECK(ops->list_jobs(st, "carol", NULL, -1, 8, page, &n, &more, NULL) ==
                  CF_OK &&
              n == 0,
          "a principal without jobs lists none");
    ops->close_store(st);
}

static void
test_keys_per_principal(void)
{
    struct store *st = open_file("keys.db");
    if (!st)
        return;
    struct store_job out;
    bool rep = false, con = false;
    CHECK(put(st, "j-1", "alice", "k", "{\"r\":1}", T0, &out, &rep, &con) ==
                  CF_OK &&
              !rep && !con,
          "alice's key");
    CHECK(put(st, "j-2", "bob", "k", "{\"r\":2}", T0, &out, &rep, &con) ==
                  CF_OK &&
              !rep && !con && !strcmp(out.id, "j-2"),
          "bob's same key, other body: a new job, no conflict");
    CHECK(put(st, "j-3", "bob", "k", "{\"r\":1}", T0, &out, &rep, &con) ==
                  CF_EINVAL &&
              con,
          "bob with alice's body under his key: his key's conflict");
    CHECK(put(st, "j-4", "carol", "k", "{\"r\":1}", T0, &out, &rep, &con) ==
                  CF_OK &&
              !rep && !strcmp(out.id, "j-4"),
          "carol with alice's exact key and body: not alice's job");
    CHECK(put(st, "j-5", "alice", "k", "{\"r\":1}", T0, &out, &rep, &con) ==
                  CF_OK &&
              rep && !strcmp(out.id, "j-1"),
          "alice replays her own: %s", out.id);
    char longname[STORE_PRINCIPAL_MAX + 2];
    memset(longname, 'x', sizeof longname - 1);
    longname[sizeof longname - 1] = '\0';
    CHECK(put(st, "j-6", longname, NULL, "{}", T0, &out, &rep, &con) ==
              CF_EINVAL,
          "a principal over %d bytes is refused", STORE_PRINCIPAL_MAX);
    ops->close_store(st);
}

/* The schema of version 1 as it shipped (server/store_sqlite.c before
 * principals), to make an old file. */
static const char v1_sql[] =
    "CREATE TABLE jobs (id TEXT PRIMARY KEY NOT NULL, name TEXT NOT NULL,"
    " idem_key TEXT UNIQUE, request TEXT NOT NULL, airfoil TEXT NOT NULL,"
    " state INTEGER NOT NULL, total INTEGER NOT NULL,"
    " done INTEGER NOT NULL DEFAULT 0, succeeded INTEGER NOT NULL DEFAULT 0,"
    " failed INTEGER NOT NULL DEFAULT 0, created_ms INTEGER NOT NULL,"
    " started_ms INTEGER NOT NULL DEFAULT 0,"
    " finished_ms INTEGER NOT NULL DEFAULT 0,"
    " expires_ms INTEGER NOT NULL DEFAULT 0);"
    "CREATE INDEX jobs_by_created ON jobs (created_ms, id);"
    "CREATE INDEX jobs_by_state ON jobs (state, created_ms, id);"
    "CREATE INDEX jobs_by_expiry ON jobs (expires_ms) WHERE expires_ms > 0;"
    "CREATE TABLE variants (job_id TEXT NOT NULL REFERENCES jobs (id)"
    " ON DELETE CASCADE, k INTEGER NOT NULL,"
    " job_created_ms INTEGER NOT NULL, state INTEGER NOT NULL,"
    " attempts INTEGER NOT NULL DEFAULT 0, lease_owner TEXT,"
    " lease_expires_ms INTEGER NOT NULL DEFAULT 0, recipe TEXT NOT NULL,"
    " parameters TEXT NOT NULL, summary TEXT, document TEXT, error TEXT,"
    " PRIMARY KEY (job_id, k));"
    "CREATE INDEX variants_queue ON variants (state, job_created_ms, job_id,"
    " k);"
    "CREATE INDEX variants_lease ON variants (state, lease_expires_ms)"
    " WHERE state = 1;"
    "CREATE INDEX variants_owner ON variants (state, lease_owner)"
    " WHERE state = 1;"
    "INSERT INTO jobs (id, name, idem_key, request, airfoil, state, total,"
    " created_ms) VALUES ('j-old', 'legacy', 'old-key', '{\"r\":9}', '{}', 0,"
    " 1, 1765432000000);"
    "INSERT INTO variants (job_id, k, job_created_ms, state, recipe,"
    " parameters) VALUES ('j-old', 0, 1765432000000, 0, '{}', '{}');"
    "PRAGMA user_version = 1;";

static int
user_version(const char *path)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *s = NULL;
    int v = -1;
    if (sqlite3_open(path, &db) == SQLITE_OK &&
        sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &s, NULL) ==
            SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW)
        v = sqlite3_column_int(s, 0);
    sqlite3_finalize(s);
    sqlite3_close(db);
    return v;
}

static void
test_migrate_v1(void)
{
    char path[160];
    snprintf(path, sizeof path, "%s/v1.db", tmpdir);
    sqlite3 *db = NULL;
    CHECK(sqlite3_open(path, &db) == SQLITE_OK &&
              sqlite3_exec(db, v1_sql, NULL, NULL, NULL) == SQLITE_OK,
          "make a version 1 file: %s", db ? sqlite3_errmsg(db) : "");
    sqlite3_close(db);
    CHECK(user_version(path) == 1, "it is version 1");
    struct store *st = open_file("v1.db");
    if (!st)
        return;
    CHECK(user_version(path) == 3, "migrated to version 3 (through 2)");
    struct store_job out;
    bool found = false, rep = false, con = false;
    CHECK(ops->get_job(st, "j-old", &out, &found, NULL) == CF_OK && found &&
              !strcmp(out.name, "legacy") && out.principal[0] == '\0' &&
              out.total == 1,
          "the old job is kept, with the empty principal");
    struct store_variant v;
    store_variant_init(&v);
    CHECK(ops->get_variant(st, "j-old", 0, false, &v, &found, NULL) == CF_OK &&
              found && v.state == STORE_VARIANT_QUEUED,
          "its variant too");
    store_variant_clear(&v);
    CHECK(put(st, "j-new", NULL, "old-key", "{\"r\":9}", T0, &out, &rep,
              &con) == CF_OK &&
              rep && !strcmp(out.id, "j-old"),
          "its idempotency key still replays (anonymous principal)");
    CHECK(put(st, "j-new", "alice", "old-key", "{\"r\":9}", T0, &out, &rep,
              &con) == CF_OK &&
              !rep && !strcmp(out.id, "j-new"),
          "and is not alice's");
    ops->close_store(st);
    st = open_file("v1.db"); /* the current version opens as it is */
    CHECK(user_version(path) == 3, "still version 3");
    int n = 0;
    bool more = false;
    struct store_job page[4];
    CHECK(st &&
              ops->list_jobs(st, NULL, NULL, -1, 4, page, &n, &more, NULL) ==
                  CF_OK &&
              n == 2,
          "both jobs after reopening (%d)", n);
    ops->close_store(st);
}

static void
remove_tmp(void)
{
    static const char *const names[] = {"owner.db", "keys.db", "v1.db"};
    static const char *const tails[] = {"", "-wal", "-shm"};
    char path[200];
    for (size_t k = 0; k < 3; k++)
        for (size_t t = 0; t < 3; t++) {
            snprintf(path, sizeof path, "%s/%s%s", tmpdir, names[k], tails[t]);
            unlink(path);
        }
    rmdir(tmpdir);
}

int
main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/cfacs-store-principal-XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 2;
    }
    test_owner_and_lists();
    test_keys_per_principal();
    test_migrate_v1();
    remove_tmp();
    return check_summary("test_store_principal");
}
