/*
 * bench_jobs.c - the client of `make bench-jobs` (scripts/bench-jobs.sh):
 * one trade study against a running cfacsd, sent two ways.
 *
 *   job   POST /v1/jobs with the study as a sweep, poll the job until it
 *         ends; the time from the POST to the end is the job path's.
 *         Then GET .../result (the 1000-row table) five times, timed.
 *   sync  the same variants as POST /v1/smooth requests, one recipe
 *         each, from THREADS client threads (each its own keep-alive
 *         connection), timed from the first request to the last answer.
 *
 * The study (the issue's): tests/data/airfoils/sc20714.dat, one upper
 * segment step, 100 epsilons (0.002 to 0.2) x 10 segments ([0.04 + 0.02j,
 * 0.6]), 1000 variants. Prints one line per measurement:
 *   bench-jobs mode=job variants=1000 seconds=... variants_per_s=...
 *       succeeded=... failed=... result_ms_min=... result_ms_median=...
 *       result_bytes=...
 *   bench-jobs mode=sync variants=1000 threads=2 seconds=...
 *       variants_per_s=... ok=... failed=...
 * Usage: bench-jobs URL AIRFOIL_FILE job|sync [THREADS]. Exit 0 when every
 * request was answered (outcomes of the variants do not matter), 1 else.
 */
#include <curl/curl.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define N_EPS 100
#define N_SEG 10
#define N_VAR (N_EPS * N_SEG)
#define MAX_THREADS 16

static const char *base_url;
static char *airfoil_json; /* {"text": "..."} */

static double
now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double
eps_of(int i)
{
    return 0.002 * (i + 1);
}

static double
seg_x0(int j)
{
    return 0.04 + 0.02 * j;
}

/* A growing buffer for answers. */
struct buf {
    char *p;
    size_t n, cap;
};

static size_t
on_data(char *data, size_t size, size_t nmemb, void *ctx)
{
    struct buf *b = ctx;
    size_t add = size * nmemb;
    if (b->n + add + 1 > b->cap) {
        size_t cap = (b->n + add + 1) * 2;
        char *p = realloc(b->p, cap);
        if (!p)
            return 0;
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->n, data, add);
    b->n += add;
    b->p[b->n] = '\0';
    return add;
}

/* One request on handle h; returns the HTTP status (0 on a transport
 * error). The answer is in *out (reset first). */
static long
request(CURL *h, const char *method, const char *path, const char *body,
        struct buf *out)
{
    char url[512];
    snprintf(url, sizeof url, "%s%s", base_url, path);
    out->n = 0;
    if (out->p)
        out->p[0] = '\0';
    struct curl_slist *hdr = NULL;
    hdr = curl_slist_append(hdr, "Content-Type: application/json");
    curl_easy_setopt(h, CURLOPT_URL, url);
    curl_easy_setopt(h, CURLOPT_CUSTOMREQUEST, method);
    curl_easy_setopt(h, CURLOPT_HTTPHEADER, hdr);
    curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, on_data);
    curl_easy_setopt(h, CURLOPT_WRITEDATA, out);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, body);
    if (!body)
        curl_easy_setopt(h, CURLOPT_HTTPGET, 1L);
    long status = 0;
    if (curl_easy_perform(h) == CURLE_OK)
        curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);
    curl_slist_free_all(hdr);
    return status;
}

/* JSON string of a file's text. */
static char *
quoted_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 20, n = 0;
    char *text = malloc(cap), *q = malloc(cap * 2 + 16);
    if (text && q)
        n = fread(text, 1, cap - 1, f);
    fclose(f);
    if (!text || !q) {
        free(text);
        free(q);
        return NULL;
    }
    size_t k = 0;
    q[k++] = '"';
    for (size_t i = 0; i < n; i++) {
        char c = text[i];
        if (c == '\n') {
            q[k++] = '\\';
            q[k++] = 'n';
        } else if (c == '"' || c == '\\') {
            q[k++] = '\\';
            q[k++] = c;
        } else if ((unsigned char)c >= 0x20) {
            q[k++] = c;
        }
    }
    q[k++] = '"';
    q[k] = '\0';
    free(text);
    return q;
}

static char *
recipe_of(int v)
{
    char *r = malloc(160);
    if (r)
        snprintf(r, 160,
                 "{\"steps\":[{\"surface\":\"upper\",\"epsilon\":%.6g,"
                 "\"segment\":[%.6g,0.6]}]}",
                 eps_of(v / N_SEG), seg_x0(v % N_SEG));
    return r;
}

/* Finds "key":"value" in a JSON text (flat enough for our answers). */
static int
find_string(const char *doc, const char *key, char *out, size_t size)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\":\"", key);
    const char *p = doc ? strstr(doc, pat) : NULL;
    if (!p)
        return 0;
    p += strlen(pat);
    size_t n = 0;
    while (p[n] && p[n] != '"' && n + 1 < size)
        n++;
    memcpy(out, p, n);
    out[n] = '\0';
    return 1;
}

static int
find_int(const char *doc, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *p = doc ? strstr(doc, pat) : NULL;
    return p ? (int)strtol(p + strlen(pat), NULL, 10) : -1;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int
run_job(void)
{
    size_t cap = strlen(airfoil_json) + 4096;
    char *body = malloc(cap);
    if (!body)
        return 1;
    size_t n = (size_t)snprintf(body, cap,
                                "{\"name\":\"bench-jobs\",\"airfoil\":%s,"
                                "\"recipe\":{\"steps\":[{\"surface\":"
                                "\"upper\",\"epsilon\":0.01,\"segment\":"
                                "[0.04,0.6]}]},\"sweep\":{"
                                "\"/steps/0/epsilon\":[",
                                airfoil_json);
    for (int i = 0; i < N_EPS; i++)
        n += (size_t)snprintf(body + n, cap - n, "%s%.6g", i ? "," : "",
                              eps_of(i));
    n += (size_t)snprintf(body + n, cap - n, "],\"/steps/0/segment\":[");
    for (int j = 0; j < N_SEG; j++)
        n += (size_t)snprintf(body + n, cap - n, "%s[%.6g,0.6]", j ? "," : "",
                              seg_x0(j));
    snprintf(body + n, cap - n, "]}}");

    CURL *h = curl_easy_init();
    struct buf b = {0};
    double t0 = now_s();
    long st = request(h, "POST", "/v1/jobs", body, &b);
    char id[80] = "", path[160], state[32] = "";
    if (st != 202 || !find_string(b.p, "id", id, sizeof id)) {
        fprintf(stderr, "bench-jobs: POST /v1/jobs: %ld %s\n", st,
                b.p ? b.p : "");
        free(body);
        free(b.p);
        curl_easy_cleanup(h);
        return 1;
    }
    snprintf(path, sizeof path, "/v1/jobs/%s", id);
    for (;;) {
        st = request(h, "GET", path, NULL, &b);
        if (st != 200 || !find_string(b.p, "state", state, sizeof state))
            break;
        if (strcmp(state, "queued") && strcmp(state, "running"))
            break;
        struct timespec ts = {0, 5 * 1000000L};
        nanosleep(&ts, NULL);
    }
    double secs = now_s() - t0;
    int ok = find_int(b.p, "succeeded"), bad = find_int(b.p, "failed");
    double ms[5];
    size_t bytes = 0;
    snprintf(path, sizeof path, "/v1/jobs/%s/result", id);
    for (int r = 0; r < 5; r++) {
        double r0 = now_s();
        st = request(h, "GET", path, NULL, &b);
        ms[r] = (now_s() - r0) * 1e3;
        bytes = b.n;
        if (st != 200)
            ms[r] = 1e9;
    }
    qsort(ms, 5, sizeof ms[0], cmp_double);
    printf("bench-jobs mode=job variants=%d seconds=%.3f variants_per_s=%.1f"
           " state=%s succeeded=%d failed=%d result_ms_min=%.1f"
           " result_ms_median=%.1f result_bytes=%zu job=%s\n",
           N_VAR, secs, N_VAR / secs, state, ok, bad, ms[0], ms[2], bytes, id);
    free(body);
    free(b.p);
    curl_easy_cleanup(h);
    return strcmp(state, "succeeded") && strcmp(state, "failed") ? 1 : 0;
}

struct sync_thread {
    pthread_t t;
    int first, step; /* variants first, first + step, ... */
    int ok, failed, transport;
};

static void *
sync_main(void *arg)
{
    struct sync_thread *s = arg;
    CURL *h = curl_easy_init();
    struct buf b = {0};
    size_t cap = strlen(airfoil_json) + 512;
    char *body = malloc(cap);
    for (int v = s->first; body && h && v < N_VAR; v += s->step) {
        char *r = recipe_of(v);
        if (!r)
            break;
        snprintf(body, cap, "{\"airfoil\":%s,\"recipe\":%s}", airfoil_json, r);
        free(r);
        long st = request(h, "POST", "/v1/smooth", body, &b);
        if (st == 200)
            s->ok++;
        else if (st == 0)
            s->transport++;
        else
            s->failed++;
    }
    free(body);
    free(b.p);
    curl_easy_cleanup(h);
    return NULL;
}

static int
run_sync(int threads)
{
    struct sync_thread th[MAX_THREADS];
    memset(th, 0, sizeof th);
    double t0 = now_s();
    for (int i = 0; i < threads; i++) {
        th[i].first = i;
        th[i].step = threads;
        pthread_create(&th[i].t, NULL, sync_main, &th[i]);
    }
    int ok = 0, failed = 0, transport = 0;
    for (int i = 0; i < threads; i++) {
        pthread_join(th[i].t, NULL);
        ok += th[i].ok;
        failed += th[i].failed;
        transport += th[i].transport;
    }
    double secs = now_s() - t0;
    printf("bench-jobs mode=sync variants=%d threads=%d seconds=%.3f"
           " variants_per_s=%.1f ok=%d failed=%d transport_errors=%d\n",
           N_VAR, threads, secs, N_VAR / secs, ok, failed, transport);
    return transport ? 1 : 0;
}

int
main(int argc, char **argv)
{
    if (argc < 4 || (strcmp(argv[3], "job") && strcmp(argv[3], "sync"))) {
        fprintf(stderr, "usage: bench-jobs URL AIRFOIL_FILE job|sync "
                        "[THREADS]\n");
        return 2;
    }
    base_url = argv[1];
    char *q = quoted_file(argv[2]);
    if (!q) {
        fprintf(stderr, "bench-jobs: cannot read %s\n", argv[2]);
        return 2;
    }
    size_t alen = strlen(q) + 16;
    airfoil_json = malloc(alen);
    if (!airfoil_json)
        return 2;
    snprintf(airfoil_json, alen, "{\"text\":%s}", q);
    free(q);
    curl_global_init(CURL_GLOBAL_DEFAULT);
    int threads = argc > 4 ? (int)strtol(argv[4], NULL, 10) : 2;
    if (threads < 1 || threads > MAX_THREADS)
        threads = 2;
    int rc = !strcmp(argv[3], "job") ? run_job() : run_sync(threads);
    curl_global_cleanup();
    free(airfoil_json);
    return rc;
}
