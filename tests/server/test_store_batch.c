/*
 * test_store_batch.c - tests for the grouped paths of the job store
 * (server/store.h): claim_batch (several variants in one transaction, in
 * claim order, across jobs), finish_batch (many results in one
 * transaction, each written only by its lease holder), each_variant (the
 * whole result table in one query) and the compact storage of result
 * documents (deflated, schema version 3; a plain-text document of an
 * older row still reads). Real SQLite files in a fresh folder under /tmp,
 * removed at the end; the clock is the test's own.
 */
#include "server/store.h"
#include "server/store_z.h"
#include "tests/check.h"

#include <sqlite3.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define T0 ((int64_t)1765432100123)
#define LEASE 30000
#define AIRFOIL "{\"name\":\"NACA 2412\",\"upper\":[[0,0],[1,0.0013]]}"
#define NV 20 /* variants of the test jobs */

static const struct store_ops *const ops = &store_sqlite_ops;
static char tmpdir[64];
static char recipe_text[NV][64];
static const char *recipe_ptr[NV];
static const char *param_ptr[NV];

static void
make_id(char *buf, unsigned n)
{
    snprintf(buf, STORE_ID_SIZE, "j-%032x", n);
}

static struct store *
open_file(const char *name, char *path, size_t size)
{
    struct store *st = NULL;
    struct cf_error err;
    cf_error_init(&err);
    snprintf(path, size, "%s/%s", tmpdir, name);
    CHECK(ops->open_store(path, NULL, &st, &err) == CF_OK && st, "open %s: %s",
          path, err.msg);
    return st;
}

static void
put(struct store *st, const char *id, int n, int64_t now)
{
    struct store_new_job j = {id,         "",        NULL, "{}", AIRFOIL, n,
                              recipe_ptr, param_ptr, now,  0,    NULL};
    struct store_job out;
    bool rep, con, full;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(ops->put_job(st, &j, &out, &rep, &con, &full, &err) == CF_OK,
          "put %s: %s", id, err.msg);
}

/* A result document of about 30 KB like a real one: numbers with many
 * digits in a repeated structure. */
static char *
big_document(int k)
{
    size_t cap = 64 * 1024, len = 0;
    char *d = malloc(cap);
    if (!d)
        return NULL;
    len += (size_t)snprintf(d + len, cap - len, "{\"variant\":%d,\"x\":[", k);
    for (int i = 0; i < 1500 && len + 40 < cap; i++)
        len += (size_t)snprintf(d + len, cap - len, "%s%.17g", i ? "," : "",
                                0.5 - 0.5 * cos(3.14159265358979 * i / 1499.0));
    snprintf(d + len, cap - len, "]}");
    return d;
}

static void
test_claim_batch(void)
{
    char path[160], a[STORE_ID_SIZE], b[STORE_ID_SIZE];
    struct store *st = open_file("claim.db", path, sizeof path);
    if (!st)
        return;
    make_id(a, 1);
    make_id(b, 2);
    put(st, a, 5, T0);
    put(st, b, NV, T0 + 1);
    struct store_claim c[STORE_CLAIM_BATCH_MAX];
    int n = -1;
    struct cf_error err;
    cf_error_init(&err);
    CHECK(ops->claim_batch(st, "w1", T0 + 10, LEASE, 8, false, c, &n, &err) ==
                  CF_OK &&
              n == 8,
          "8 claimed in one call (%d): %s", n, err.msg);
    bool order = n == 8;
    for (int i = 0; i < n; i++) {
        const char *want = i < 5 ? a : b;
        int k = i < 5 ? i : i - 5;
        order = order && !strcmp(c[i].job_id, want) && c[i].variant == k &&
                c[i].attempt == 1 && c[i].airfoil &&
                !strcmp(c[i].airfoil, AIRFOIL) && c[i].recipe &&
                !strcmp(c[i].recipe, recipe_text[k]);
    }
    CHECK(order, "claim order: the older job's 5, then the next job's 0..2");
    for (int i = 0; i < n; i++)
        store_claim_clear(&c[i]);
    struct store_job ja, jb;
    bool found = false;
    CHECK(ops->get_job(st, a, &ja, &found, NULL) == CF_OK && found &&
              ops->get_job(st, b, &jb, &found, NULL) == CF_OK && found &&
              ja.state == STORE_JOB_RUNNING && jb.state == STORE_JOB_RUNNING &&
              ja.started_ms == T0 + 10 && jb.started_ms == T0 + 10,
          "both jobs started by the batch");
    struct store_counts cnt;
    CHECK(ops->counts(st, &cnt, NULL) == CF_OK &&
              cnt.variants[STORE_VARIANT_RUNNING] == 8 &&
              cnt.variants[STORE_VARIANT_QUEUED] == NV + 5 - 8,
          "8 running, the rest queued");
    CHECK(ops->claim_batch(st, "w1", T0, LEASE, 0, false, c, &n, NULL) ==
                  CF_EINVAL &&
              n == 0,
          "max 0 refused");
    CHECK(ops->claim_batch(st, "w1", T0, LEASE, STORE_CLAIM_BATCH_MAX + 1,
                           false, c, &n, NULL) == CF_EINVAL,
          "max past the limit refused");
    CHECK(ops->claim_batch(st, "w2", T0 + 20, LEASE, STORE_CLAIM_BATCH_MAX,
                           false, c, &n, NULL) == CF_OK &&
              n == NV + 5 - 8,
          "the rest in one call (%d)", n);
    for (int i = 0; i < n; i++)
        store_claim_clear(&c[i]);
    CHECK(ops->claim_batch(st, "w2", T0 + 30, LEASE, 4, false, c, &n, NULL) ==
                  CF_OK &&
              n == 0,
          "nothing left: 0");
    ops->close_store(st);
}

/* Claiming ahead (started_only) takes variants of running jobs only. */
static void
test_claim_started_only(void)
{
    char path[160], x[STORE_ID_SIZE], y[STORE_ID_SIZE];
    struct store *st = open_file("ahead.db", path, sizeof path);
    if (!st)
        return;
    make_id(x, 4);
    make_id(y, 5);
    put(st, x, 3, T0);
    put(st, y, 3, T0 + 1);
    struct store_claim c[8];
    int n = -1;
    CHECK(ops->claim_batch(st, "w1", T0 + 5, LEASE, 8, true, c, &n, NULL) ==
                  CF_OK &&
              n == 0,
          "no job running: nothing claimed ahead (%d)", n);
    CHECK(ops->claim_batch(st, "w1", T0 + 6, LEASE, 1, false, c, &n, NULL) ==
                  CF_OK &&
              n == 1 && !strcmp(c[0].job_id, x),
          "a plain claim starts the older job");
    store_claim_clear(&c[0]);
    CHECK(ops->claim_batch(st, "w1", T0 + 7, LEASE, 8, true, c, &n, NULL) ==
                  CF_OK &&
              n == 2 && !strcmp(c[0].job_id, x) && !strcmp(c[1].job_id, x),
          "ahead: the running job's other 2 only (%d)", n);
    for (int i = 0; i < n; i++)
        store_claim_clear(&c[i]);
    struct store_job jy;
    bool found = false;
    CHECK(ops->get_job(st, y, &jy, &found, NULL) == CF_OK && found &&
              jy.state == STORE_JOB_QUEUED && jy.started_ms == 0,
          "the job behind it is still queued");
    ops->close_store(st);
}

/* Records the rows each_variant reports. */
struct walk {
    int n;
    int k[NV];
    enum store_variant_state state[NV];
    bool summary_ok[NV], error_ok[NV], params_ok[NV], no_document;
};

static enum cf_status
walk_row(void *ctx, int k, const struct store_variant *v)
{
    struct walk *w = ctx;
    if (w->n >= NV)
        return CF_EINTERNAL;
    int i = w->n++;
    w->k[i] = k;
    w->state[i] = v->state;
    w->summary_ok[i] = v->summary && !strcmp(v->summary, "{\"ok\":1}");
    w->error_ok[i] = v->error && !strcmp(v->error, "{\"status\":422}");
    w->params_ok[i] = v->parameters && !strcmp(v->parameters, "{}");
    if (v->document)
        w->no_document = false;
    return CF_OK;
}

static void
test_finish_batch_and_walk(void)
{
    char path[160], id[STORE_ID_SIZE];
    struct store *st = open_file("finish.db", path, sizeof path);
    if (!st)
        return;
    make_id(id, 3);
    put(st, id, 6, T0);
    struct store_claim c[STORE_CLAIM_BATCH_MAX];
    int n = 0;
    CHECK(ops->claim_batch(st, "w1", T0, LEASE, 6, false, c, &n, NULL) ==
                  CF_OK &&
              n == 6,
          "claim 6");
    for (int i = 0; i < n; i++)
        store_claim_clear(&c[i]);
    char *docs[6];
    struct store_finish f[6];
    for (int k = 0; k < 6; k++) {
        docs[k] = big_document(k);
        bool ok = k != 2;
        f[k] = (struct store_finish){.job_id = id,
                                     .variant = k,
                                     .owner = k == 4 ? "w2" : "w1",
                                     .succeeded = ok,
                                     .summary = "{\"ok\":1}",
                                     .document = docs[k],
                                     .error = "{\"status\":422}"};
    }
    /* variant 5 arrives deflated by the caller, as the daemon sends it */
    unsigned char *z5 = NULL;
    size_t z5_len = 0;
    CHECK(store_z_pack(docs[5], strlen(docs[5]), &z5, &z5_len, NULL) == CF_OK &&
              z5_len > 0 && z5_len < strlen(docs[5]),
          "pack variant 5: %zu bytes", z5_len);
    f[5].document = NULL;
    f[5].packed = z5;
    f[5].packed_len = z5_len;
    f[5].document_len = strlen(docs[5]);
    bool written[6];
    struct cf_error err;
    cf_error_init(&err);
    CHECK(ops->finish_batch(st, f, 6, T0 + 100, written, &err) == CF_OK,
          "finish 6 in one transaction: %s", err.msg);
    CHECK(written[0] && written[1] && written[2] && written[3] && !written[4] &&
              written[5],
          "every lease holder's result written, the stranger's (4) not");
    CHECK(ops->finish_batch(st, f, 1, T0 + 101, written, NULL) == CF_OK &&
              !written[0],
          "a second result for variant 0 is refused");
    struct store_job job;
    bool found = false;
    CHECK(ops->get_job(st, id, &job, &found, NULL) == CF_OK && job.done == 5 &&
              job.succeeded == 4 && job.failed == 1 &&
              job.state == STORE_JOB_RUNNING,
          "tally: done %d, succeeded %d, failed %d", job.done, job.succeeded,
          job.failed);
    f[4].owner = "w1";
    CHECK(ops->finish_batch(st, &f[4], 1, T0 + 200, written, NULL) == CF_OK &&
              written[0],
          "the holder's result for 4");
    CHECK(ops->get_job(st, id, &job, &found, NULL) == CF_OK &&
              job.state == STORE_JOB_SUCCEEDED && job.finished_ms == T0 + 200,
          "the last result ends the job");
    struct store_variant v;
    store_variant_init(&v);
    CHECK(ops->get_variant(st, id, 5, true, &v, &found, NULL) == CF_OK &&
              found && v.document && !strcmp(v.document, docs[5]),
          "the caller-packed document reads back byte for byte");
    store_variant_clear(&v);
    store_variant_init(&v);
    CHECK(ops->get_variant(st, id, 0, true, &v, &found, NULL) == CF_OK &&
              found && v.document && !strcmp(v.document, docs[0]),
          "a document packed by the store reads back byte for byte");
    store_variant_clear(&v);
    free(z5);

    struct walk w;
    memset(&w, 0, sizeof w);
    w.no_document = true;
    CHECK(ops->each_variant(st, id, walk_row, &w, &found, NULL) == CF_OK &&
              found && w.n == 6,
          "each_variant: 6 rows (%d)", w.n);
    bool rows = w.no_document;
    for (int i = 0; i < w.n; i++)
        rows =
            rows && w.k[i] == i && w.params_ok[i] &&
            (i == 2 ? w.state[i] == STORE_VARIANT_FAILED && w.error_ok[i]
                    : w.state[i] == STORE_VARIANT_SUCCEEDED && w.summary_ok[i]);
    CHECK(rows, "rows in index order with states, summaries and errors");
    memset(&w, 0, sizeof w);
    CHECK(ops->each_variant(st, "j-none", walk_row, &w, &found, NULL) ==
                  CF_OK &&
              !found && w.n == 0,
          "unknown job: not found");

    /* compact: the stored bytes against the document's */
    ops->close_store(st);
    sqlite3 *db = NULL;
    sqlite3_stmt *s = NULL;
    long long stored = -1, plain = -1, texts = -1;
    if (sqlite3_open(path, &db) == SQLITE_OK &&
        sqlite3_prepare_v2(db,
                           "SELECT sum(length(document_z)),"
                           " sum(document_len), count(document)"
                           " FROM variants WHERE state = 2",
                           -1, &s, NULL) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
        stored = sqlite3_column_int64(s, 0);
        plain = sqlite3_column_int64(s, 1);
        texts = sqlite3_column_int64(s, 2);
    }
    sqlite3_finalize(s);
    CHECK(texts == 0 && plain > 0 && stored > 0 && stored * 2 < plain,
          "documents stored deflated: %lld bytes for %lld", stored, plain);
    /* a row as version 2 wrote it: plain text, no blob */
    CHECK(sqlite3_exec(db,
                       "UPDATE variants SET document = '{\"old\":true}',"
                       " document_z = NULL, document_len = 0 WHERE k = 1",
                       NULL, NULL, NULL) == SQLITE_OK,
          "make an old row");
    /* a damaged blob */
    CHECK(sqlite3_exec(db,
                       "UPDATE variants SET document_z = x'0102030405'"
                       " WHERE k = 3",
                       NULL, NULL, NULL) == SQLITE_OK,
          "damage a row");
    sqlite3_close(db);
    st = open_file("finish.db", path, sizeof path);
    if (st) {
        store_variant_init(&v);
        CHECK(ops->get_variant(st, id, 1, true, &v, &found, NULL) == CF_OK &&
                  v.document && !strcmp(v.document, "{\"old\":true}"),
              "an old plain-text document still reads");
        store_variant_clear(&v);
        cf_error_init(&err);
        CHECK(ops->get_variant(st, id, 3, true, &v, &found, &err) == CF_EIO &&
                  !v.document && strstr(err.msg, "damaged"),
              "a damaged document is an I/O error: %s", err.msg);
        store_variant_clear(&v);
        ops->close_store(st);
    }
    for (int k = 0; k < 6; k++)
        free(docs[k]);
}

/* The fencing token: a result of an older claim of the variant is
 * refused even from the same owner. */
static void
test_fencing(void)
{
    char path[160], id[STORE_ID_SIZE];
    struct store *st = open_file("fence.db", path, sizeof path);
    if (!st)
        return;
    make_id(id, 6);
    put(st, id, 1, T0);
    struct store_claim c[1];
    int n = 0, reclaimed = 0;
    CHECK(ops->claim_batch(st, "w1", T0, 1000, 1, false, c, &n, NULL) ==
                  CF_OK &&
              n == 1 && c[0].attempt == 1,
          "first claim, attempt 1");
    store_claim_clear(&c[0]);
    CHECK(ops->reclaim_expired(st, T0 + 2000, &reclaimed, NULL) == CF_OK &&
              reclaimed == 1,
          "the lease expires and the variant is queued again");
    CHECK(ops->claim_batch(st, "w1", T0 + 3001, 1000, 1, false, c, &n, NULL) ==
                  CF_OK &&
              n == 1 && c[0].attempt == 2,
          "after the 1 s backoff the same owner claims it again, attempt 2");
    store_claim_clear(&c[0]);
    struct store_finish f = {.job_id = id,
                             .variant = 0,
                             .owner = "w1",
                             .succeeded = true,
                             .summary = "{}",
                             .document = "{\"late\":1}",
                             .attempt = 1};
    bool written = true;
    CHECK(ops->finish_batch(st, &f, 1, T0 + 2002, &written, NULL) == CF_OK &&
              !written,
          "the result of attempt 1 is refused");
    f.attempt = 2;
    f.document = "{\"current\":1}";
    CHECK(ops->finish_batch(st, &f, 1, T0 + 2003, &written, NULL) == CF_OK &&
              written,
          "the result of attempt 2 is written");
    struct store_variant v;
    store_variant_init(&v);
    bool found = false;
    CHECK(ops->get_variant(st, id, 0, true, &v, &found, NULL) == CF_OK &&
              v.document && !strcmp(v.document, "{\"current\":1}"),
          "the stored result is attempt 2's");
    store_variant_clear(&v);
    ops->close_store(st);
}

/* A variant queued again after its lease expired waits out the capped
 * backoff: 1 s, then 2 s, then the 3 s cap. */
static void
test_backoff(void)
{
    char path[160], id[STORE_ID_SIZE];
    struct store_settings s;
    store_settings_default(&s);
    s.max_attempts = 10;
    s.retry_base_ms = 1000;
    s.retry_cap_ms = 3000;
    struct store *st = NULL;
    snprintf(path, sizeof path, "%s/backoff.db", tmpdir);
    CHECK(ops->open_store(path, &s, &st, NULL) == CF_OK && st, "open");
    if (!st)
        return;
    make_id(id, 7);
    put(st, id, 1, T0);
    static const int64_t wait_ms[] = {1000, 2000, 3000, 3000};
    int64_t t = T0;
    for (int a = 0; a < 4; a++) {
        struct store_claim c[1];
        int n = 0, reclaimed = 0;
        CHECK(ops->claim_batch(st, "w1", t, 100, 1, false, c, &n, NULL) ==
                      CF_OK &&
                  n == 1 && c[0].attempt == a + 1,
              "claim %d at +%lld ms", a + 1, (long long)(t - T0));
        store_claim_clear(&c[0]);
        t += 101;
        CHECK(ops->reclaim_expired(st, t, &reclaimed, NULL) == CF_OK &&
                  reclaimed == 1,
              "lease %d expired", a + 1);
        CHECK(ops->claim_batch(st, "w1", t + wait_ms[a] - 1, 100, 1, false, c,
                               &n, NULL) == CF_OK &&
                  n == 0,
              "not claimable %lld ms after attempt %d",
              (long long)wait_ms[a] - 1, a + 1);
        t += wait_ms[a];
    }
    ops->close_store(st);
}

static void
test_bad_batches(void)
{
    char path[160];
    struct store *st = open_file("bad.db", path, sizeof path);
    if (!st)
        return;
    bool written[2] = {true, true};
    struct store_finish f[2] = {
        {.job_id = "j-x",
         .variant = 0,
         .owner = "w1",
         .succeeded = true,
         .summary = "{}"},
        {.job_id = "j-x", .variant = 1, .owner = "w1", .error = "{}"},
    };
    CHECK(ops->finish_batch(st, f, 2, T0, written, NULL) == CF_EINVAL &&
              !written[0] && !written[1],
          "a success without document refuses the whole batch");
    CHECK(ops->finish_batch(st, f, 0, T0, written, NULL) == CF_EINVAL,
          "an empty batch is refused");
    CHECK(ops->each_variant(st, "j-x", NULL, NULL, written, NULL) == CF_EINVAL,
          "each_variant without a function");
    ops->close_store(st);
}

static void
remove_tmp(void)
{
    static const char *const names[] = {"claim.db", "finish.db", "bad.db",
                                        "ahead.db", "fence.db",  "backoff.db"};
    static const char *const tails[] = {"", "-wal", "-shm"};
    char path[200];
    for (size_t k = 0; k < 6; k++)
        for (size_t t = 0; t < 3; t++) {
            snprintf(path, sizeof path, "%s/%s%s", tmpdir, names[k], tails[t]);
            unlink(path);
        }
    CHECK(rmdir(tmpdir) == 0, "remove %s", tmpdir);
}

int
main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/cfacs-batch-XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 2;
    }
    for (int k = 0; k < NV; k++) {
        snprintf(recipe_text[k], sizeof recipe_text[k],
                 "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":%g}]}",
                 0.001 * (k + 1));
        recipe_ptr[k] = recipe_text[k];
        param_ptr[k] = "{}";
    }
    test_claim_batch();
    test_claim_started_only();
    test_fencing();
    test_backoff();
    test_finish_batch_and_walk();
    test_bad_batches();
    remove_tmp();
    sqlite3_shutdown();
    return check_summary("test_store_batch");
}
