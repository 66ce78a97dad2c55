/*
 * test_store.c - tests for the SQLite job store (server/store.h,
 * server/store_sqlite.c) on real database files in a fresh directory
 * under /tmp, removed at the end. Each scenario opens its own file. The
 * clock is the tests' own (T0 onwards); threads and a forked process
 * claim from the same job to show that no variant is claimed twice.
 */
#include "server/store.h"
#include "tests/check.h"

#include <dirent.h>
#include <pthread.h>
#include <sqlite3.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define T0 ((int64_t)1765432100123) /* an arbitrary start of the clock */
#define LEASE 30000                 /* ms, lease of most claims */
#define RETENTION 3600000           /* ms, retention of the test stores */
#define CONC_N 200                  /* variants of the concurrency jobs */
#define CONC_THREADS 4              /* claiming threads */
#define AIRFOIL "{\"name\":\"NACA 2412\",\"upper\":[[0,0],[1,0.0013]]}"

static const struct store_ops *const ops = &store_sqlite_ops;

static char tmpdir[64];                         /* mkdtemp result */
static char recipe_text[STORE_MAX_VARIANTS][64]; /* recipe of variant k */
static char param_text[STORE_MAX_VARIANTS][48];  /* parameters of k */
static const char *recipe_ptr[STORE_MAX_VARIANTS + 1]; /* into the above */
static const char *param_ptr[STORE_MAX_VARIANTS + 1];  /* into the above */

static void
fill_texts(void)
{
    for (int k = 0; k < STORE_MAX_VARIANTS; k++) {
        snprintf(recipe_text[k], sizeof recipe_text[k],
                 "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":%.4g}]}",
                 0.00125 * (k + 1));
        snprintf(param_text[k], sizeof param_text[k],
                 "{\"/steps/0/epsilon\":%.4g}", 0.00125 * (k + 1));
        recipe_ptr[k] = recipe_text[k];
        param_ptr[k] = param_text[k];
    }
    recipe_ptr[STORE_MAX_VARIANTS] = recipe_text[0];
    param_ptr[STORE_MAX_VARIANTS] = param_text[0];
}

static void
db_path(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", tmpdir, name);
}

static void
make_id(char *buf, unsigned n)
{
    snprintf(buf, STORE_ID_SIZE, "j-%032x", n);
}

static struct store_settings
test_settings(void)
{
    struct store_settings s;
    store_settings_default(&s);
    s.retention_ms = RETENTION;
    return s;
}

/* Opens (creating) the store file `name` in tmpdir with s, or with
 * test_settings() when s is NULL; NULL on failure. */
static struct store *
open_named(const char *name, const struct store_settings *s)
{
    char path[160];
    struct store *st = NULL;
    struct store_settings def = test_settings();
    struct cf_error err;

    cf_error_init(&err);
    db_path(path, sizeof path, name);
    enum cf_status rc = ops->open_store(path, s ? s : &def, &st, &err);
    CHECK(rc == CF_OK && st, "open %s: %s", path, err.msg);
    return st;
}

static struct store_new_job
new_job(const char *id, int n, int64_t now, const char *key,
        const char *request)
{
    return (struct store_new_job){id,        "study",   key,
                                  request,   AIRFOIL,   n,
                                  recipe_ptr, param_ptr, now, 0,
                                  NULL};
}

/* Puts a job without idempotency key; CHECKs success. */
static void
put_simple(struct store *st, const char *id, int n, int64_t now)
{
    struct store_new_job j = new_job(id, n, now, NULL, "{}");
    struct store_job out;
    bool replayed, conflict, full;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc =
        ops->put_job(st, &j, &out, &replayed, &conflict, &full, &err);
    CHECK(rc == CF_OK && !replayed && strcmp(out.id, id) == 0,
          "put %s: %s", id, err.msg);
}

static struct store_job
get_job(struct store *st, const char *id, bool *found)
{
    struct store_job job;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->get_job(st, id, &job, found, &err);
    CHECK(rc == CF_OK, "get %s: %s", id, err.msg);
    return job;
}

/* Claims one variant; CHECKs CF_OK. *claimed tells whether one came. */
static struct store_claim
claim(struct store *st, const char *owner, int64_t now, bool *claimed)
{
    struct store_claim c;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->claim_next(st, owner, now, LEASE, &c, claimed,
                                        &err);
    CHECK(rc == CF_OK, "claim by %s: %s", owner, err.msg);
    return c;
}

/* Finishes a variant as succeeded or failed; returns *written. */
static bool
finish(struct store *st, const char *id, int k, const char *owner,
       bool ok, int64_t now)
{
    bool written = true;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->finish_variant(
        st, id, k, owner, ok, ok ? "{\"all_reached\":true}" : NULL,
        ok ? "{\"document\":1}" : NULL, ok ? NULL : "{\"status\":422}", now,
        &written, &err);
    CHECK(rc == CF_OK, "finish %s/%d: %s", id, k, err.msg);
    return written;
}

static struct store_variant
get_variant(struct store *st, const char *id, int k, bool with_doc,
            bool *found)
{
    struct store_variant v;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->get_variant(st, id, k, with_doc, &v, found,
                                         &err);
    CHECK(rc == CF_OK, "get variant %s/%d: %s", id, k, err.msg);
    return v;
}

static struct store_counts
counts(struct store *st)
{
    struct store_counts c;
    enum cf_status rc = ops->counts(st, &c, NULL);
    CHECK(rc == CF_OK, "counts");
    return c;
}

static int
reclaim(struct store *st, int64_t now)
{
    int n = -1;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->reclaim_expired(st, now, &n, &err);
    CHECK(rc == CF_OK, "reclaim: %s", err.msg);
    return n;
}

/* Reads one integer pragma of a file through its own connection. */
static int
file_pragma(const char *path, const char *sql, char *text, size_t size)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *s = NULL;
    int value = -1;

    if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL) ==
            SQLITE_OK &&
        sqlite3_prepare_v2(db, sql, -1, &s, NULL) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
        value = sqlite3_column_int(s, 0);
        if (text)
            snprintf(text, size, "%s", (const char *)sqlite3_column_text(s, 0));
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return value;
}

static void
test_open_creates_schema(void)
{
    char path[160], mode[16] = "";
    struct stat sb;
    struct store *st;

    db_path(path, sizeof path, "open.db");
    CHECK(stat(path, &sb) != 0, "%s exists before open", path);
    st = open_named("open.db", NULL);
    CHECK(stat(path, &sb) == 0 && S_ISREG(sb.st_mode), "file created");
    struct store_counts c = counts(st);
    CHECK(c.jobs[STORE_JOB_QUEUED] == 0 && c.variants[0] == 0, "empty");
    ops->close_store(st);

    CHECK(file_pragma(path, "PRAGMA user_version", NULL, 0) == 3,
          "schema version 3");
    file_pragma(path, "PRAGMA journal_mode", mode, sizeof mode);
    CHECK(strcmp(mode, "wal") == 0, "journal mode %s", mode);
    CHECK(file_pragma(path,
                      "SELECT count(*) FROM sqlite_master WHERE type = "
                      "'table' AND name IN ('jobs', 'variants')",
                      NULL, 0) == 2,
          "both tables");
    CHECK(file_pragma(path,
                      "SELECT count(*) FROM sqlite_master WHERE type = "
                      "'index' AND name LIKE 'variants_%'",
                      NULL, 0) == 3,
          "variant indexes");

    st = NULL; /* existing file, same version; NULL settings = defaults */
    CHECK(ops->open_store(path, NULL, &st, NULL) == CF_OK && st, "reopen");
    ops->close_store(st);
}

/* Writes bytes to a file in tmpdir. */
static void
write_file(const char *name, const char *text)
{
    char path[160];
    db_path(path, sizeof path, name);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL, "create %s", path);
    if (!f)
        return;
    for (int i = 0; i < 64; i++)
        fputs(text, f);
    fclose(f);
}

/* Tries to open path; CHECKs the code and that msg contains want. */
static void
open_fails(const char *path, const struct store_settings *s,
           enum cf_status code, const char *want)
{
    struct store *st = (struct store *)&st; /* must come back NULL */
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc = ops->open_store(path, s, &st, &err);
    CHECK(rc == code && st == NULL, "open %s: got %d, want %d (%s)",
          path ? path : "NULL", rc, code, err.msg);
    CHECK(strstr(err.msg, want) != NULL, "message '%s' names '%s'", err.msg,
          want);
    if (rc == CF_OK)
        ops->close_store(st);
}

static void
test_open_errors(void)
{
    char path[160];
    struct store_settings s = test_settings();
    sqlite3 *db = NULL;

    open_fails(NULL, NULL, CF_EINVAL, "location");
    db_path(path, sizeof path, "no-such-dir/x.db");
    open_fails(path, NULL, CF_EIO, path);
    open_fails(tmpdir, NULL, CF_EIO, tmpdir); /* a directory */

    write_file("garbage.db", "this is not an SQLite database\n");
    db_path(path, sizeof path, "garbage.db");
    open_fails(path, NULL, CF_EIO, path);

    db_path(path, sizeof path, "future.db");
    CHECK(sqlite3_open(path, &db) == SQLITE_OK &&
              sqlite3_exec(db, "PRAGMA user_version = 7", NULL, NULL,
                           NULL) == SQLITE_OK,
          "make a version 7 file");
    sqlite3_close(db);
    open_fails(path, NULL, CF_EIO, "schema version 7");

    db_path(path, sizeof path, "settings.db");
    s.max_attempts = 0;
    open_fails(path, &s, CF_EINVAL, "max_attempts");
    s = test_settings();
    s.busy_timeout_ms = -1;
    open_fails(path, &s, CF_EINVAL, "busy_timeout_ms");
    s = test_settings();
    s.retention_ms = -5;
    open_fails(path, &s, CF_EINVAL, "retention_ms");
}

static void
test_put_get_durable(void)
{
    struct store_settings s = test_settings();
    struct store *st = open_named("put.db", &s);
    char id[STORE_ID_SIZE];
    bool found, claimed;

    make_id(id, 0x5f0c);
    put_simple(st, id, 3, T0);
    struct store_job job = get_job(st, id, &found);
    CHECK(found && strcmp(job.id, id) == 0 && strcmp(job.name, "study") == 0,
          "job %s name '%s'", job.id, job.name);
    CHECK(job.state == STORE_JOB_QUEUED && job.total == 3 && job.done == 0 &&
              job.succeeded == 0 && job.failed == 0,
          "fresh counters");
    CHECK(job.created_ms == T0 && job.started_ms == 0 &&
              job.finished_ms == 0 && job.expires_ms == 0,
          "fresh times");
    get_job(st, "j-unknown", &found);
    CHECK(!found, "unknown id not found");

    struct store_variant v = get_variant(st, id, 1, true, &found);
    CHECK(found && v.state == STORE_VARIANT_QUEUED && v.attempts == 0,
          "variant 1 queued");
    CHECK(v.parameters && strcmp(v.parameters, param_text[1]) == 0,
          "parameters %s", v.parameters ? v.parameters : "NULL");
    CHECK(!v.summary && !v.document && !v.error, "no texts yet");
    store_variant_clear(&v);
    v = get_variant(st, id, 3, true, &found);
    CHECK(!found && !v.parameters, "variant 3 does not exist");
    v = get_variant(st, id, -1, true, &found);
    CHECK(!found, "variant -1 does not exist");

    struct store_claim c = claim(st, "w1", T0 + 10, &claimed);
    CHECK(claimed && finish(st, id, c.variant, "w1", true, T0 + 20),
          "finish variant 0");
    store_claim_clear(&c);
    ops->close_store(st);

    st = open_named("put.db", &s); /* what was committed is still there */
    job = get_job(st, id, &found);
    CHECK(found && job.done == 1 && job.succeeded == 1 &&
              job.state == STORE_JOB_RUNNING && job.started_ms == T0 + 10,
          "after reopen: done %d state %d", job.done, job.state);
    v = get_variant(st, id, 0, true, &found);
    CHECK(found && v.state == STORE_VARIANT_SUCCEEDED && v.attempts == 1 &&
              v.document && strcmp(v.document, "{\"document\":1}") == 0 &&
              v.summary && strcmp(v.summary, "{\"all_reached\":true}") == 0,
          "variant 0 document kept");
    store_variant_clear(&v);
    v = get_variant(st, id, 0, false, &found);
    CHECK(found && !v.document && v.summary, "document left out on request");
    store_variant_clear(&v);
    ops->close_store(st);
}

/* put_job with a key; returns the status and fills the flags. */
static enum cf_status
put_keyed(struct store *st, const char *id, const char *key,
          const char *request, struct store_job *out, bool *replayed,
          bool *conflict, struct cf_error *err)
{
    struct store_new_job j = new_job(id, 2, T0, key, request);
    cf_error_init(err);
    bool full = false;
    return ops->put_job(st, &j, out, replayed, conflict, &full, err);
}

static void
test_idempotency(void)
{
    struct store *st = open_named("idem.db", NULL);
    char a[STORE_ID_SIZE], b[STORE_ID_SIZE], c[STORE_ID_SIZE];
    struct store_job out;
    bool replayed, conflict, found;
    struct cf_error err;

    make_id(a, 1);
    make_id(b, 2);
    make_id(c, 3);
    enum cf_status rc =
        put_keyed(st, a, "key-1", "{\"r\":1}", &out, &replayed, &conflict,
                  &err);
    CHECK(rc == CF_OK && !replayed && !conflict, "first put: %s", err.msg);
    rc = put_keyed(st, b, "key-1", "{\"r\":1}", &out, &replayed, &conflict,
                   &err);
    CHECK(rc == CF_OK && replayed && !conflict && strcmp(out.id, a) == 0,
          "replay gives %s", out.id);
    CHECK(out.total == 2 && out.state == STORE_JOB_QUEUED, "replayed job");
    rc = put_keyed(st, c, "key-1", "{\"r\":2}", &out, &replayed, &conflict,
                   &err);
    CHECK(rc == CF_EINVAL && conflict && !replayed && out.id[0] == '\0',
          "conflict: rc %d", rc);
    CHECK(strcmp(err.msg, "idempotency key reused with another body") == 0,
          "message '%s'", err.msg);
    get_job(st, b, &found);
    CHECK(!found, "replay stored no job");
    get_job(st, c, &found);
    CHECK(!found, "conflict stored no job");

    rc = put_keyed(st, b, "", "{\"r\":1}", &out, &replayed, &conflict, &err);
    CHECK(rc == CF_OK && !replayed, "empty key is no key");
    rc = put_keyed(st, c, "", "{\"r\":1}", &out, &replayed, &conflict, &err);
    CHECK(rc == CF_OK && !replayed, "empty key twice");
    CHECK(counts(st).jobs[STORE_JOB_QUEUED] == 3, "three jobs");

    rc = put_keyed(st, c, "key-2", "{\"r\":1}", &out, &replayed, &conflict,
                   &err);
    CHECK(rc == CF_EIO && !replayed && !conflict, "duplicate id: rc %d", rc);
    CHECK(strstr(err.msg, "insert job") != NULL, "message '%s'", err.msg);
    ops->close_store(st);
}

/* Admission inside put_job: a job whose variants would pass max_queued is
 * refused (nothing stored), a replay of a stored key is answered even
 * when the queue is full, and claimed variants free their places. */
static void
test_admission(void)
{
    struct store *st = open_named("admit.db", NULL);
    char a[STORE_ID_SIZE], b[STORE_ID_SIZE], c[STORE_ID_SIZE];
    make_id(a, 11);
    make_id(b, 12);
    make_id(c, 13);
    struct store_job out;
    bool replayed, conflict, full, found;
    struct cf_error err;
    cf_error_init(&err);
    struct store_new_job j = new_job(a, 2, T0, "adm-1", "{\"r\":1}");
    j.max_queued = 3;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, &err) ==
                  CF_OK && !full,
          "2 of 3 places: %s", err.msg);
    j = new_job(b, 2, T0 + 1, NULL, "{}");
    j.max_queued = 3;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, &err) ==
                  CF_OK && full,
          "2 more would make 4 > 3: refused");
    get_job(st, b, &found);
    CHECK(!found, "a refused job is not stored");
    j = new_job(c, 2, T0 + 2, "adm-1", "{\"r\":1}");
    j.max_queued = 3;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, &err) ==
                  CF_OK && replayed && !full && !strcmp(out.id, a),
          "a replay is answered with the queue full");
    bool claimed = false;
    struct store_claim cl = claim(st, "w1", T0 + 3, &claimed);
    store_claim_clear(&cl);
    j = new_job(b, 2, T0 + 4, NULL, "{}");
    j.max_queued = 3;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, &err) ==
                  CF_OK && !full,
          "a claimed variant frees its place");
    ops->close_store(st);
}

/* Lists pages of `limit` until the end; returns the jobs seen. */
static int
list_all(struct store *st, int state, int limit, char ids[][STORE_ID_SIZE],
         int max, int *pages)
{
    struct store_job page[STORE_LIST_MAX];
    char cursor[STORE_ID_SIZE] = "";
    int total = 0, count;
    bool more = true;

    *pages = 0;
    while (more && *pages < 100) {
        enum cf_status rc =
            ops->list_jobs(st, NULL, cursor, state, limit, page, &count, &more, NULL);
        CHECK(rc == CF_OK && count <= limit, "page %d", *pages);
        CHECK(!more || count == limit, "short page %d with more", *pages);
        for (int i = 0; i < count && total < max; i++)
            memcpy(ids[total++], page[i].id, STORE_ID_SIZE);
        if (count > 0)
            memcpy(cursor, page[count - 1].id, sizeof cursor);
        (*pages)++;
    }
    return total;
}

static void
test_list(void)
{
    struct store *st = open_named("list.db", NULL);
    char ids[30][STORE_ID_SIZE], id[STORE_ID_SIZE];
    int pages, ok = 1;
    struct store_job job, page[3];
    bool found, more;
    int count;

    for (int i = 0; i < 25; i++) { /* pairs share created_ms: id breaks ties */
        make_id(id, (unsigned)(1000 + i));
        put_simple(st, id, 1, T0 + (i / 2) * 1000);
    }
    int n = list_all(st, -1, 10, ids, 30, &pages);
    CHECK(n == 25 && pages == 3, "%d jobs in %d pages", n, pages);
    for (int i = 0; i < n; i++) { /* newest first: i = 24 down to 0 */
        make_id(id, (unsigned)(1000 + 24 - i));
        ok &= strcmp(ids[i], id) == 0;
    }
    CHECK(ok, "newest first, no repeats");

    for (int i = 3; i < 12; i += 4) { /* 3, 7, 11 */
        make_id(id, (unsigned)(1000 + i));
        enum cf_status rc =
            ops->cancel_job(st, id, T0 + 50000, &job, &found, &more, NULL);
        CHECK(rc == CF_OK && found, "cancel %s", id);
    }
    n = list_all(st, STORE_JOB_CANCELLED, 2, ids, 30, &pages);
    CHECK(n == 3 && pages == 2, "cancelled: %d in %d pages", n, pages);
    make_id(id, 1011);
    CHECK(n == 3 && strcmp(ids[0], id) == 0, "newest cancelled first");
    make_id(id, 1003);
    CHECK(n == 3 && strcmp(ids[2], id) == 0, "oldest cancelled last");
    n = list_all(st, STORE_JOB_QUEUED, 200, ids, 30, &pages);
    CHECK(n == 22 && pages == 1, "queued: %d in %d pages", n, pages);
    n = list_all(st, STORE_JOB_SUCCEEDED, 5, ids, 30, &pages);
    CHECK(n == 0 && pages == 1, "no succeeded jobs");

    CHECK(ops->list_jobs(st, NULL, NULL, -1, 0, page, &count, &more, NULL) ==
              CF_EINVAL,
          "limit 0");
    CHECK(ops->list_jobs(st, NULL, NULL, -1, STORE_LIST_MAX + 1, page, &count,
                         &more, NULL) == CF_EINVAL,
          "limit 201");
    CHECK(ops->list_jobs(st, NULL, NULL, STORE_JOB_STATE_COUNT, 3, page, &count,
                         &more, NULL) == CF_EINVAL,
          "unknown state");
    CHECK(ops->list_jobs(st, NULL, "j-gone", -1, 3, page, &count, &more, NULL) ==
                  CF_EINVAL &&
              count == 0 && !more,
          "unknown cursor");
    CHECK(ops->list_jobs(st, NULL, NULL, -1, 3, NULL, &count, &more, NULL) ==
              CF_EINVAL,
          "NULL out");
    ops->close_store(st);
}

static void
test_claim_order(void)
{
    struct store *st = open_named("claim.db", NULL);
    char a[STORE_ID_SIZE], b[STORE_ID_SIZE];
    const char *want_job[4];
    bool claimed, found;

    make_id(a, 0xa);
    make_id(b, 0xb);
    put_simple(st, b, 2, T0 + 2000); /* inserted first, created later */
    put_simple(st, a, 2, T0 + 1000);
    want_job[0] = want_job[1] = a;
    want_job[2] = want_job[3] = b;
    for (int i = 0; i < 4; i++) {
        struct store_claim c = claim(st, "w1", T0 + 5000 + i, &claimed);
        CHECK(claimed && strcmp(c.job_id, want_job[i]) == 0 &&
                  c.variant == i % 2 && c.attempt == 1,
              "claim %d: %s/%d attempt %d", i, c.job_id, c.variant, c.attempt);
        CHECK(c.recipe && strcmp(c.recipe, recipe_text[i % 2]) == 0 &&
                  c.airfoil && strcmp(c.airfoil, AIRFOIL) == 0,
              "claim %d texts", i);
        store_claim_clear(&c);
        if (i == 0) {
            struct store_job job = get_job(st, a, &found);
            CHECK(job.state == STORE_JOB_RUNNING &&
                      job.started_ms == T0 + 5000,
                  "first claim starts the job");
            job = get_job(st, b, &found);
            CHECK(job.state == STORE_JOB_QUEUED && job.started_ms == 0,
                  "other job still queued");
        }
    }
    struct store_job job = get_job(st, a, &found);
    CHECK(job.started_ms == T0 + 5000, "started_ms set once");
    struct store_claim c = claim(st, "w1", T0 + 6000, &claimed);
    CHECK(!claimed && !c.recipe && !c.airfoil && c.job_id[0] == '\0',
          "nothing left to claim");
    struct store_counts n = counts(st);
    CHECK(n.variants[STORE_VARIANT_RUNNING] == 4 &&
              n.variants[STORE_VARIANT_QUEUED] == 0 &&
              n.jobs[STORE_JOB_RUNNING] == 2,
          "counts after claims");
    ops->close_store(st);
}

static void
test_finish(void)
{
    struct store *st = open_named("finish.db", NULL);
    char id[STORE_ID_SIZE], id2[STORE_ID_SIZE];
    bool claimed, found, written;

    make_id(id, 0xf1);
    put_simple(st, id, 3, T0);
    for (int k = 0; k < 3; k++) {
        struct store_claim c = claim(st, "w1", T0 + 100, &claimed);
        CHECK(claimed && c.variant == k, "claim %d", k);
        store_claim_clear(&c);
    }
    CHECK(finish(st, id, 0, "w1", true, T0 + 200), "first finish writes");
    CHECK(!finish(st, id, 0, "w1", true, T0 + 201), "second finish does not");
    CHECK(!finish(st, id, 1, "w2", true, T0 + 202), "other owner does not");
    struct store_job job = get_job(st, id, &found);
    CHECK(job.done == 1 && job.succeeded == 1 && job.failed == 0 &&
              job.state == STORE_JOB_RUNNING && job.finished_ms == 0,
          "one result counted once: done %d", job.done);
    CHECK(finish(st, id, 1, "w1", false, T0 + 300), "failure written");
    CHECK(finish(st, id, 2, "w1", true, T0 + 400), "last written");
    job = get_job(st, id, &found);
    CHECK(job.state == STORE_JOB_SUCCEEDED && job.done == 3 &&
              job.succeeded == 2 && job.failed == 1,
          "end state %d done %d", job.state, job.done);
    CHECK(job.finished_ms == T0 + 400 &&
              job.expires_ms == T0 + 400 + RETENTION,
          "finished %lld expires %lld", (long long)job.finished_ms,
          (long long)job.expires_ms);
    struct store_variant v = get_variant(st, id, 1, true, &found);
    CHECK(v.state == STORE_VARIANT_FAILED && v.error &&
              strcmp(v.error, "{\"status\":422}") == 0 && !v.document &&
              !v.summary,
          "failed variant keeps its error");
    store_variant_clear(&v);
    CHECK(!finish(st, "j-none", 0, "w1", true, T0), "unknown job");

    make_id(id2, 0xf2);
    put_simple(st, id2, 2, T0 + 1);
    for (int k = 0; k < 2; k++) {
        struct store_claim c = claim(st, "w1", T0 + 500, &claimed);
        CHECK(claimed && finish(st, id2, c.variant, "w1", false, T0 + 600),
              "fail %d", k);
        store_claim_clear(&c);
    }
    job = get_job(st, id2, &found);
    CHECK(job.state == STORE_JOB_FAILED && job.failed == 2 &&
              job.succeeded == 0 && job.expires_ms == T0 + 600 + RETENTION,
          "all failed: state %d", job.state);

    CHECK(ops->finish_variant(st, id, 0, "w1", true, "{}", NULL, NULL, T0,
                              &written, NULL) == CF_EINVAL &&
              !written,
          "success without document");
    CHECK(ops->finish_variant(st, id, 0, "w1", false, NULL, NULL, NULL, T0,
                              &written, NULL) == CF_EINVAL,
          "failure without error");
    ops->close_store(st);
}

static void
test_lease_and_reclaim(void)
{
    struct store_settings s = test_settings();
    struct store *st;
    char id[STORE_ID_SIZE];
    bool claimed, found;
    int64_t t = T0;

    s.max_attempts = 3;
    st = open_named("lease.db", &s);
    make_id(id, 0x1ea5e);
    put_simple(st, id, 1, t);
    struct store_claim c = claim(st, "w1", t, &claimed);
    CHECK(claimed && c.attempt == 1, "first attempt");
    store_claim_clear(&c);
    CHECK(reclaim(st, t + LEASE - 1) == 0, "lease still held");
    CHECK(reclaim(st, t + LEASE) == 0, "lease ends after its expiry");
    CHECK(reclaim(st, t + LEASE + 1) == 1, "expired lease reclaimed");
    struct store_variant v = get_variant(st, id, 0, false, &found);
    CHECK(v.state == STORE_VARIANT_QUEUED && v.attempts == 1, "requeued");
    store_variant_clear(&v);
    CHECK(get_job(st, id, &found).state == STORE_JOB_RUNNING,
          "job stays running");

    c = claim(st, "w2", t + 40000, &claimed);
    CHECK(claimed && c.attempt == 2 && c.variant == 0, "attempt %d",
          c.attempt);
    store_claim_clear(&c);
    CHECK(!finish(st, id, 0, "w1", true, t + 40001), "old owner lost it");
    CHECK(ops->renew_leases(st, "w2", t + 60000, LEASE, NULL) == CF_OK,
          "renew");
    CHECK(reclaim(st, t + 40000 + LEASE + 1) == 0, "renewed lease holds");
    CHECK(reclaim(st, t + 60000 + LEASE + 1) == 1, "renewed lease ends");
    c = claim(st, "w3", t + 100000, &claimed);
    CHECK(claimed && c.attempt == 3, "attempt %d", c.attempt);
    store_claim_clear(&c);
    CHECK(finish(st, id, 0, "w3", true, t + 100000 + 2 * LEASE),
          "expired but not reclaimed: the holder still writes");
    CHECK(get_job(st, id, &found).state == STORE_JOB_SUCCEEDED, "succeeded");
    ops->close_store(st);
}

static void
test_give_up(void)
{
    struct store_settings s = test_settings();
    struct store *st;
    char id2[STORE_ID_SIZE];
    bool claimed, found;
    int64_t t = T0;

    s.max_attempts = 3;
    st = open_named("giveup.db", &s);
    make_id(id2, 0x91e);
    put_simple(st, id2, 1, t);
    struct store_claim c;
    for (int a = 1; a <= 3; a++) {
        t += 100000;
        c = claim(st, "w1", t, &claimed);
        CHECK(claimed && c.attempt == a, "attempt %d of 3", c.attempt);
        store_claim_clear(&c);
        CHECK(reclaim(st, t + LEASE + 1) == 1, "reclaim %d", a);
    }
    struct store_variant v = get_variant(st, id2, 0, true, &found);
    CHECK(v.state == STORE_VARIANT_FAILED && v.attempts == 3 && v.error &&
              strcmp(v.error,
                     "{\"type\":\"urn:cfacs:problem:internal\","
                     "\"title\":\"Internal error\",\"status\":500,"
                     "\"detail\":\"gave up after 3 attempts\"}") == 0,
          "gave up: %s", v.error ? v.error : "NULL");
    store_variant_clear(&v);
    struct store_job job = get_job(st, id2, &found);
    CHECK(job.state == STORE_JOB_FAILED && job.done == 1 &&
              job.failed == 1 && job.finished_ms == t + LEASE + 1 &&
              job.expires_ms == t + LEASE + 1 + RETENTION,
          "job failed after give-up: state %d", job.state);
    c = claim(st, "w1", t + 200000, &claimed);
    CHECK(!claimed, "nothing left after give-up");
    CHECK(!finish(st, id2, 0, "w1", true, t + 200000), "too late to finish");
    store_claim_clear(&c);
    ops->close_store(st);
}

static void
test_release_owner(void)
{
    struct store *st = open_named("release.db", NULL);
    char id[STORE_ID_SIZE];
    const char *owners[3] = {"w1", "w1", "w2"};
    bool claimed, found;

    make_id(id, 0x2e1);
    put_simple(st, id, 3, T0);
    for (int k = 0; k < 3; k++) {
        struct store_claim c = claim(st, owners[k], T0, &claimed);
        store_claim_clear(&c);
    }
    CHECK(ops->release_owner(st, "w1", NULL) == CF_OK, "release w1");
    for (int k = 0; k < 3; k++) {
        struct store_variant v = get_variant(st, id, k, false, &found);
        CHECK(k < 2 ? v.state == STORE_VARIANT_QUEUED && v.attempts == 0
                    : v.state == STORE_VARIANT_RUNNING && v.attempts == 1,
              "variant %d state %d attempts %d", k, v.state, v.attempts);
        store_variant_clear(&v);
    }
    CHECK(!finish(st, id, 0, "w1", true, T0 + 1), "released lease is gone");
    struct store_claim c = claim(st, "w3", T0 + 2, &claimed);
    CHECK(claimed && c.variant == 0 && c.attempt == 1,
          "re-claim is attempt %d", c.attempt);
    store_claim_clear(&c);
    CHECK(ops->release_owner(st, "nobody", NULL) == CF_OK, "no-op release");
    CHECK(counts(st).variants[STORE_VARIANT_RUNNING] == 2, "two running");
    ops->close_store(st);
}

static struct store_job
cancel(struct store *st, const char *id, int64_t now, bool *found,
       bool *was_finished)
{
    struct store_job job;
    struct cf_error err;

    cf_error_init(&err);
    enum cf_status rc =
        ops->cancel_job(st, id, now, &job, found, was_finished, &err);
    CHECK(rc == CF_OK, "cancel %s: %s", id, err.msg);
    return job;
}

/* Cancels of ended jobs (f succeeded, q cancelled) change nothing, and
 * a job put after the cancels is claimed. */
static void
test_cancel_ended(struct store *st, const char *q, const char *f)
{
    char later[STORE_ID_SIZE];
    bool claimed, found, fin;

    make_id(later, 0xc4);
    struct store_job job = cancel(st, f, T0 + 70, &found, &fin);
    CHECK(found && fin && job.state == STORE_JOB_SUCCEEDED &&
              job.finished_ms == T0 + 11,
          "finished job not cancelled");
    job = cancel(st, q, T0 + 80, &found, &fin);
    CHECK(found && fin && job.finished_ms == T0 + 20, "cancel twice");
    job = cancel(st, "j-none", T0, &found, &fin);
    CHECK(!found && !fin && job.id[0] == '\0', "unknown job");

    put_simple(st, later, 1, T0 + 90);
    struct store_claim c = claim(st, "w1", T0 + 100, &claimed);
    CHECK(claimed && strcmp(c.job_id, later) == 0, "new job claimable");
    store_claim_clear(&c);
    struct store_counts n = counts(st);
    CHECK(n.jobs[STORE_JOB_CANCELLED] == 2 &&
              n.jobs[STORE_JOB_SUCCEEDED] == 1 &&
              n.jobs[STORE_JOB_RUNNING] == 1 &&
              n.variants[STORE_VARIANT_CANCELLED] == 5 &&
              n.variants[STORE_VARIANT_SUCCEEDED] == 1 &&
              n.variants[STORE_VARIANT_RUNNING] == 1,
          "counts after cancels");
}

static void
test_cancel(void)
{
    struct store *st = open_named("cancel.db", NULL);
    char q[STORE_ID_SIZE], r[STORE_ID_SIZE], f[STORE_ID_SIZE];
    bool claimed, found, fin;

    make_id(q, 0xc1);
    make_id(r, 0xc2);
    make_id(f, 0xc3);
    put_simple(st, f, 1, T0);
    put_simple(st, q, 2, T0 + 1);
    put_simple(st, r, 3, T0 + 2);
    struct store_claim c = claim(st, "w1", T0 + 10, &claimed);
    CHECK(claimed && strcmp(c.job_id, f) == 0, "claim f");
    CHECK(finish(st, f, 0, "w1", true, T0 + 11), "finish f");
    store_claim_clear(&c);

    struct store_job job = cancel(st, q, T0 + 20, &found, &fin);
    CHECK(found && !fin && job.state == STORE_JOB_CANCELLED &&
              job.finished_ms == T0 + 20 &&
              job.expires_ms == T0 + 20 + RETENTION,
          "queued job cancelled");
    struct store_variant v = get_variant(st, q, 1, false, &found);
    CHECK(v.state == STORE_VARIANT_CANCELLED, "its variants cancelled");
    store_variant_clear(&v);

    c = claim(st, "w1", T0 + 30, &claimed);
    CHECK(claimed && strcmp(c.job_id, r) == 0 && c.variant == 0,
          "claim skips the cancelled job: %s", c.job_id);
    store_claim_clear(&c);
    job = cancel(st, r, T0 + 40, &found, &fin);
    CHECK(found && !fin && job.state == STORE_JOB_CANCELLED &&
              job.done == job.total && job.started_ms == T0 + 30,
          "running job cancelled; its variants count as done");
    CHECK(!finish(st, r, 0, "w1", true, T0 + 50), "no result after cancel");
    job = get_job(st, r, &found);
    CHECK(job.done == job.total && job.succeeded == 0 &&
              job.state == STORE_JOB_CANCELLED,
          "cancelled job unchanged");
    c = claim(st, "w1", T0 + 60, &claimed);
    CHECK(!claimed, "only cancelled jobs left");
    test_cancel_ended(st, q, f);
    ops->close_store(st);
}

static void
test_purge(void)
{
    struct store *st = open_named("purge.db", NULL);
    char p[STORE_ID_SIZE], u[STORE_ID_SIZE], n[STORE_ID_SIZE];
    struct store_job out;
    bool claimed, found, replayed, conflict;
    struct cf_error err;
    int purged = -1;

    make_id(p, 0xd1);
    make_id(u, 0xd2);
    make_id(n, 0xd3);
    CHECK(put_keyed(st, p, "key-p", "{\"p\":1}", &out, &replayed, &conflict,
                    &err) == CF_OK,
          "put p");
    put_simple(st, u, 1, T0 + 1);
    for (int k = 0; k < 2; k++) {
        struct store_claim c = claim(st, "w1", T0 + 5, &claimed);
        CHECK(claimed && finish(st, p, c.variant, "w1", true, T0 + 10),
              "finish p/%d", k);
        store_claim_clear(&c);
    }
    CHECK(ops->purge_expired(st, T0 + 10 + RETENTION, &purged, NULL) ==
                  CF_OK &&
              purged == 0,
          "not yet expired");
    CHECK(ops->purge_expired(st, T0 + 11 + RETENTION, &purged, NULL) ==
                  CF_OK &&
              purged == 1,
          "purged %d", purged);
    get_job(st, p, &found);
    CHECK(!found, "purged job gone");
    struct store_variant v = get_variant(st, p, 0, true, &found);
    CHECK(!found, "its variants gone");
    get_job(st, u, &found);
    CHECK(found, "unfinished job kept");
    struct store_counts c = counts(st);
    CHECK(c.jobs[STORE_JOB_SUCCEEDED] == 0 &&
              c.variants[STORE_VARIANT_SUCCEEDED] == 0 &&
              c.variants[STORE_VARIANT_QUEUED] == 1,
          "counts after purge");
    CHECK(put_keyed(st, n, "key-p", "{\"other\":1}", &out, &replayed,
                    &conflict, &err) == CF_OK &&
              !replayed && !conflict,
          "key free again: %s", err.msg);
    store_variant_clear(&v);
    ops->close_store(st);
}

/* A claiming thread: claims and finishes until nothing is left. */
struct worker {
    struct store *st;              /* shared or own handle */
    char owner[STORE_OWNER_SIZE];  /* lease owner */
    const char *job_id;            /* the only job with queued variants */
    int got[CONC_N];               /* variant of each claim */
    int n;                         /* claims */
    int errors;                    /* failed calls or foreign claims */
    int unwritten;                 /* finishes that did not write */
};

static void *
worker_run(void *arg)
{
    struct worker *w = arg;
    bool claimed = true, written;
    const struct timespec work = {0, 1000000};

    while (claimed) {
        struct store_claim c;
        if (ops->claim_next(w->st, w->owner, T0, LEASE, &c, &claimed, NULL) !=
            CF_OK) {
            w->errors++;
            break;
        }
        if (!claimed)
            break;
        if (strcmp(c.job_id, w->job_id) != 0 || w->n == CONC_N)
            w->errors++;
        else
            w->got[w->n++] = c.variant;
        /* Stands for the run, outside the store's lock. Without it one
         * process can take every write lock in turn while the other
         * sleeps in SQLite's busy handler. */
        nanosleep(&work, NULL);
        if (ops->finish_variant(w->st, c.job_id, c.variant, w->owner, true,
                                "{}", "{}", NULL, T0 + 1, &written,
                                NULL) != CF_OK)
            w->errors++;
        else if (!written)
            w->unwritten++;
        store_claim_clear(&c);
    }
    return NULL;
}

/* Checks that the claims in seen[] (count per variant) are exactly one
 * each and that the job ended succeeded. */
static void
check_once(struct store *st, const char *id, const int *seen,
           const char *what)
{
    int zero = 0, many = 0;
    bool found;

    for (int k = 0; k < CONC_N; k++) {
        zero += seen[k] == 0;
        many += seen[k] > 1;
    }
    CHECK(zero == 0 && many == 0, "%s: %d never, %d more than once", what,
          zero, many);
    struct store_job job = get_job(st, id, &found);
    CHECK(job.state == STORE_JOB_SUCCEEDED && job.done == CONC_N &&
              job.succeeded == CONC_N,
          "%s: job done %d", what, job.done);
}

/* Runs CONC_THREADS workers, even ones on a, odd ones on b. */
static void
run_workers(struct store *a, struct store *b, const char *id,
            const char *what)
{
    static struct worker w[CONC_THREADS];
    pthread_t th[CONC_THREADS];
    int seen[CONC_N] = {0}, errors = 0, unwritten = 0;

    for (int i = 0; i < CONC_THREADS; i++) {
        memset(&w[i], 0, sizeof w[i]);
        w[i].st = i % 2 ? b : a;
        w[i].job_id = id;
        snprintf(w[i].owner, sizeof w[i].owner, "%s-%d", what, i);
        CHECK(pthread_create(&th[i], NULL, worker_run, &w[i]) == 0,
              "start thread %d", i);
    }
    for (int i = 0; i < CONC_THREADS; i++) {
        pthread_join(th[i], NULL);
        for (int j = 0; j < w[i].n; j++)
            seen[w[i].got[j]]++;
        errors += w[i].errors;
        unwritten += w[i].unwritten;
    }
    CHECK(errors == 0 && unwritten == 0, "%s: %d errors, %d unwritten", what,
          errors, unwritten);
    check_once(a, id, seen, what);
}

/* The child of the two-process test, forked before anyone opened
 * procs.db (SQLite state must not cross a fork): waits for the go byte,
 * opens its own connection, answers ready (one byte), claims, writes the
 * variants it got to out and leaves with _exit (no atexit handlers, no
 * leak check of the copy). */
static void
child_claims(const char *id, int go, int out)
{
    struct worker w;
    struct store *st = NULL;
    char path[160], byte;

    memset(&w, 0, sizeof w);
    if (read(go, &byte, 1) != 1)
        _exit(2);
    db_path(path, sizeof path, "procs.db");
    if (ops->open_store(path, NULL, &st, NULL) != CF_OK)
        _exit(3);
    if (write(out, &byte, 1) != 1) /* ready: start together */
        _exit(4);
    w.st = st;
    w.job_id = id;
    snprintf(w.owner, sizeof w.owner, "child");
    worker_run(&w);
    ops->close_store(st);
    ssize_t want = (ssize_t)(sizeof w.got[0] * (size_t)w.n);
    if (write(out, w.got, (size_t)want) != want || w.errors || w.unwritten)
        _exit(5);
    _exit(0);
}

/* Parent and child process claim from one job of CONC_N variants. */
static void
test_two_processes(void)
{
    int go[2], res[2], seen[CONC_N] = {0}, got, status = -1;
    char id[STORE_ID_SIZE];
    struct worker w;

    make_id(id, 0x7002);
    CHECK(pipe(go) == 0 && pipe(res) == 0, "pipes");
    pid_t pid = fork();
    CHECK(pid >= 0, "fork");
    if (pid == 0) {
        close(go[1]);
        close(res[0]);
        child_claims(id, go[0], res[1]);
    }
    close(go[0]);
    close(res[1]);
    memset(&w, 0, sizeof w);
    w.st = open_named("procs.db", NULL);
    put_simple(w.st, id, CONC_N, T0);
    CHECK(write(go[1], "g", 1) == 1 && read(res[0], &got, 1) == 1,
          "child ready");
    close(go[1]);
    w.job_id = id;
    snprintf(w.owner, sizeof w.owner, "parent");
    worker_run(&w);
    CHECK(w.errors == 0 && w.unwritten == 0, "parent claims");
    for (int j = 0; j < w.n; j++)
        seen[w.got[j]]++;
    while (read(res[0], &got, sizeof got) == (ssize_t)sizeof got) {
        if (got >= 0 && got < CONC_N)
            seen[got]++;
    }
    close(res[0]);
    waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "child status %d",
          status);
    CHECK(w.n > 0 && w.n < CONC_N, "both processes claimed (parent %d)",
          w.n);
    check_once(w.st, id, seen, "two processes");
    ops->close_store(w.st);
}

static void
test_concurrency(void)
{
    struct store *st = open_named("conc.db", NULL);
    struct store *st2 = open_named("conc.db", NULL);
    char id[STORE_ID_SIZE];

    make_id(id, 0x7000);
    put_simple(st, id, CONC_N, T0);
    run_workers(st, st, id, "threads");
    make_id(id, 0x7001);
    put_simple(st, id, CONC_N, T0 + 1);
    run_workers(st, st2, id, "two handles");
    ops->close_store(st2);
    ops->close_store(st);
}

/* put_job with NULL and out-of-range inputs stores nothing. */
static void
test_bad_put(void)
{
    struct store *st = open_named("bad.db", NULL);
    struct store_new_job j = new_job("j-bad", 1, T0, NULL, "{}");
    struct store_job out;
    char name[STORE_NAME_MAX + 2], key[STORE_IDEM_KEY_MAX + 2];
    bool replayed = true, conflict = true, full = true;

    memset(&out, 0x55, sizeof out);
    CHECK(ops->put_job(NULL, &j, &out, &replayed, &conflict, &full, NULL) ==
                  CF_EINVAL &&
              out.id[0] == '\0',
          "NULL store");
    CHECK(ops->put_job(st, NULL, &out, &replayed, &conflict, &full, NULL) ==
              CF_EINVAL,
          "NULL job");
    j.n_variants = 0;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) ==
                  CF_EINVAL &&
              !replayed && !conflict,
          "no variants");
    j.n_variants = STORE_MAX_VARIANTS + 1;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "too many variants");
    j = new_job("j-bad", 1, T0, NULL, "{}");
    j.recipes = NULL;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "no recipes");
    j = new_job("", 1, T0, NULL, "{}");
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "empty id");
    j = new_job("j-0123456789abcdef0123456789abcdef0", 1, T0, NULL, "{}");
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "long id");
    memset(name, 'n', sizeof name - 1);
    name[sizeof name - 1] = '\0';
    j = new_job("j-bad", 1, T0, NULL, "{}");
    j.name = name;
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "long name");
    memset(key, 'k', sizeof key - 1);
    key[sizeof key - 1] = '\0';
    j = new_job("j-bad", 1, T0, key, "{}");
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "long key");
    j = new_job("j-bad", 1, -1, NULL, "{}");
    CHECK(ops->put_job(st, &j, &out, &replayed, &conflict, &full, NULL) == CF_EINVAL,
          "negative time");
    CHECK(counts(st).jobs[STORE_JOB_QUEUED] == 0, "nothing stored");
    ops->close_store(st);
}

/* NULL and out-of-range arguments of the other ops; out-params are
 * defined on the way out. */
static void
test_bad_args(void)
{
    struct store *st = open_named("bad.db", NULL);
    struct store_job out;
    struct store_claim c;
    struct store_variant v;
    bool found = true, flag = true;
    int n = 7;

    CHECK(ops->get_job(st, NULL, &out, &found, NULL) == CF_EINVAL && !found,
          "get NULL id");
    CHECK(ops->claim_next(st, NULL, T0, LEASE, &c, &flag, NULL) ==
                  CF_EINVAL &&
              !flag && !c.recipe,
          "claim NULL owner");
    CHECK(ops->claim_next(st, "", T0, LEASE, &c, &flag, NULL) == CF_EINVAL,
          "claim empty owner");
    CHECK(ops->claim_next(st, "w1", T0, 0, &c, &flag, NULL) == CF_EINVAL,
          "claim lease 0");
    CHECK(ops->renew_leases(st, "w1", T0, 0, NULL) == CF_EINVAL, "renew 0");
    flag = true;
    CHECK(ops->finish_variant(st, NULL, 0, "w1", true, "{}", "{}", NULL, T0,
                              &flag, NULL) == CF_EINVAL &&
              !flag,
          "finish NULL job");
    CHECK(ops->cancel_job(st, NULL, T0, &out, &found, &flag, NULL) ==
              CF_EINVAL,
          "cancel NULL id");
    CHECK(ops->get_variant(st, NULL, 0, true, &v, &found, NULL) == CF_EINVAL &&
              !v.parameters,
          "variant NULL job");
    CHECK(ops->reclaim_expired(st, T0, NULL, NULL) == CF_EINVAL,
          "reclaim NULL");
    CHECK(ops->release_owner(st, NULL, NULL) == CF_EINVAL, "release NULL");
    CHECK(ops->purge_expired(NULL, T0, &n, NULL) == CF_EINVAL && n == 0,
          "purge NULL store");
    CHECK(ops->counts(st, NULL, NULL) == CF_EINVAL, "counts NULL");
    ops->close_store(NULL);
    ops->close_store(st);
}

static void
test_helpers(void)
{
    struct store_settings s;
    static const char *const names[] = {"queued", "running", "succeeded",
                                        "failed", "cancelled"};

    store_settings_default(&s);
    CHECK(s.busy_timeout_ms == 5000 && s.max_attempts == 3 &&
              s.retention_ms == (int64_t)7 * 24 * 3600 * 1000,
          "defaults");
    CHECK(strcmp(ops->name, "sqlite") == 0, "backend name");
    for (int i = 0; i < STORE_JOB_STATE_COUNT; i++) {
        CHECK(strcmp(store_job_state_name((enum store_job_state)i),
                     names[i]) == 0 &&
                  strcmp(store_variant_state_name(
                             (enum store_variant_state)i),
                         names[i]) == 0,
              "name of %d", i);
        CHECK(store_job_state_parse(names[i]) == i, "parse %s", names[i]);
    }
    CHECK(strcmp(store_job_state_name(STORE_JOB_STATE_COUNT), "unknown") == 0,
          "out of range");
    CHECK(strcmp(store_variant_state_name((enum store_variant_state)-1),
                 "unknown") == 0,
          "negative");
    CHECK(store_job_state_parse("Queued") == -1 &&
              store_job_state_parse("") == -1 &&
              store_job_state_parse(NULL) == -1,
          "unknown names");
    store_claim_clear(NULL);
    store_variant_clear(NULL);
}

/* Deletes every file in tmpdir, then the directory. */
static void
remove_tmpdir(void)
{
    DIR *d = opendir(tmpdir);
    struct dirent *e;
    char path[400];

    for (;;) {
        e = d ? readdir(d) : NULL;
        if (!e)
            break;
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", tmpdir, e->d_name);
        CHECK(unlink(path) == 0, "remove %s", path);
    }
    if (d)
        closedir(d);
    CHECK(rmdir(tmpdir) == 0, "remove %s", tmpdir);
}

int
main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/cfacs-store-XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 2;
    }
    fill_texts();
    test_helpers();
    test_open_creates_schema();
    test_open_errors();
    test_put_get_durable();
    test_idempotency();
    test_admission();
    test_list();
    test_claim_order();
    test_finish();
    test_lease_and_reclaim();
    test_give_up();
    test_release_owner();
    test_cancel();
    test_purge();
    test_concurrency();
    test_two_processes();
    test_bad_put();
    test_bad_args();
    remove_tmpdir();
    sqlite3_shutdown();
    return check_summary("test_store");
}
