/*
 * bench_inproc.c - `make bench-http`'s in-process baseline: the work of
 * one POST /v1/smooth request, without HTTP, in a loop on T threads.
 *
 *   bench-inproc --body-out FILE [--preset NAME] AIRFOIL
 *       writes the request body {"airfoil":{"text":<AIRFOIL's text>},
 *       "recipe":{"preset":NAME}} (NAME cleanup by default) and exits, so
 *       the HTTP benchmark sends exactly the bytes measured here.
 *   bench-inproc --body FILE [--threads 1,2|none] [--seconds S]
 *                [--doc-out FILE] [--process-loop CFACS --airfoil FILE]
 *       for each thread count T, T threads each run the request's work
 *       over and over for S seconds (5 by default) and the calls per
 *       second, the p50 and p99 of the per-call wall time and the CPU time
 *       per call are printed as a table line and as one machine-readable
 *       "bench-http mode=inproc threads=T rps=... p50_ms=... p99_ms=..."
 *       line (--threads none: no thread setting). --doc-out writes the
 *       result document of one call (to compare with the daemon's
 *       answer). --process-loop runs `CFACS smooth
 *       --preset NAME AIRFOIL -o /dev/null` back to back for S seconds as
 *       a reference (that measures exec and start-up too, not the work).
 *
 * The work of one call is what server/work.c does on a worker for the
 * route: the nesting check, airfoil_json_doc_parse, request_smooth_parse,
 * the steps' wall-time budget (the daemon's default 30 s deadline),
 * run_recipe and document_write, then everything freed.
 */
#include "api/airfoil_json.h"
#include "api/document.h"
#include "api/recipe.h"
#include "api/request.h"
#include "api/run.h"

#include <cJSON.h>
#include <errno.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAX_THREADS 64
#define MAX_BODY ((size_t)16 << 20)
#define DEADLINE_MS 30000.0 /* cfacsd --deadline-ms default */
#define MSG_SIZE 640 /* room for any cf_error or field error */

static double
now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double
cpu_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec * 1e-6 +
           (double)ru.ru_stime.tv_sec + (double)ru.ru_stime.tv_usec * 1e-6;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Nearest-rank percentile q (0..100) of the sorted v[0..n). */
static double
percentile(const double *v, size_t n, double q)
{
    if (n == 0)
        return 0.0;
    size_t rank = (size_t)(q / 100.0 * (double)n + 0.999999);
    if (rank < 1)
        rank = 1;
    if (rank > n)
        rank = n;
    return v[rank - 1];
}

/* Reads a whole file into a malloc'd NUL-terminated buffer. */
static char *
read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "bench-inproc: %s: %s\n", path, strerror(errno));
        return NULL;
    }
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        if (n + 1 >= cap) {
            char *nb = cap < MAX_BODY ? realloc(buf, cap * 2) : NULL;
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - 1 - n, f);
        n += got;
        if (got == 0)
            break;
    }
    if (!buf || ferror(f)) {
        fprintf(stderr, "bench-inproc: %s: cannot read (or above %zu "
                "bytes)\n", path, MAX_BODY);
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    buf[n] = '\0';
    *len = n;
    return buf;
}

/* Writes s[0..n) as a JSON string (quotes included). */
static void
json_string(FILE *out, const char *s, size_t n)
{
    fputc('"', out);
    for (size_t k = 0; k < n; k++) {
        unsigned char c = (unsigned char)s[k];
        switch (c) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\r': fputs("\\r", out); break;
        case '\t': fputs("\\t", out); break;
        default:
            if (c < 0x20)
                fprintf(out, "\\u%04x", c);
            else
                fputc(c, out);
        }
    }
    fputc('"', out);
}

static int
write_body(const char *airfoil, const char *preset, const char *out_path)
{
    size_t n = 0;
    char *text = read_file(airfoil, &n);
    if (!text)
        return 2;
    FILE *out = fopen(out_path, "wb");
    if (!out) {
        fprintf(stderr, "bench-inproc: %s: %s\n", out_path, strerror(errno));
        free(text);
        return 2;
    }
    fputs("{\"airfoil\":{\"text\":", out);
    json_string(out, text, n);
    fputs("},\"recipe\":{\"preset\":", out);
    json_string(out, preset, strlen(preset));
    fputs("}}", out);
    free(text);
    if (fclose(out) != 0) {
        fprintf(stderr, "bench-inproc: %s: write failed\n", out_path);
        return 2;
    }
    return 0;
}

/* The work of one request (server/work.c run_sync for /v1/smooth):
 * returns the document (malloc'd, *len bytes) or NULL with a message. */
static char *
one_call(const char *body, size_t body_len, size_t *len, char *msg,
         size_t msg_size)
{
    struct cf_error err;
    cf_error_init(&err);
    *len = 0;
    cJSON *doc = NULL;
    if (airfoil_json_check_depth(body, body_len, AIRFOIL_JSON_MAX_DEPTH,
                                 &err) != CF_OK ||
        airfoil_json_doc_parse(body, body_len, &doc, &err) != CF_OK) {
        snprintf(msg, msg_size, "body: %s", err.msg);
        return NULL;
    }
    struct request_smooth req;
    request_smooth_init(&req);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    enum cf_status st = request_smooth_parse(doc, false, &req, &errs);
    cJSON_Delete(doc);
    if (st != CF_OK) {
        snprintf(msg, msg_size, "request: %d field errors, first %s: %s",
                 recipe_errors_total(&errs),
                 errs.count ? errs.e[0].pointer : "",
                 errs.count ? errs.e[0].message : "");
        request_smooth_clear(&req);
        return NULL;
    }
    for (int k = 0; k < req.recipe.n_steps; k++) {
        if (req.recipe.steps[k].surface == RECIPE_LE)
            req.recipe.steps[k].le.time_limit_ms = DEADLINE_MS;
        else
            req.recipe.steps[k].surf.time_limit_ms = DEADLINE_MS;
    }
    struct run_result r;
    run_result_init(&r);
    char *out = NULL;
    st = run_recipe(&req.airfoil.data, req.airfoil.normalize, &req.recipe,
                    &r, &err);
    if (st == CF_OK) {
        const char *name = req.airfoil.data.name ? req.airfoil.data.name : "";
        st = document_write(&r, &req.recipe, name, &out, len, &err);
    }
    if (st != CF_OK) {
        snprintf(msg, msg_size, "run: %s", err.msg);
        free(out);
        out = NULL;
    }
    run_result_clear(&r);
    request_smooth_clear(&req);
    return out;
}

struct worker {
    pthread_t thread;
    const char *body;
    size_t body_len;
    pthread_barrier_t *start;
    double seconds;
    double *lat; /* per-call wall time, s */
    size_t n, cap;
    double t_end;  /* when this thread's last call ended */
    int failed;
    char msg[MSG_SIZE];
};

static void *
worker_main(void *arg)
{
    struct worker *w = arg;
    pthread_barrier_wait(w->start);
    double t_start = now_s(), stop = t_start + w->seconds, t = t_start;
    while (t < stop) {
        size_t len = 0;
        char *doc = one_call(w->body, w->body_len, &len, w->msg,
                             sizeof w->msg);
        double t1 = now_s();
        if (!doc) {
            w->failed = 1;
            break;
        }
        free(doc);
        if (w->n == w->cap) {
            size_t cap = w->cap ? 2 * w->cap : 4096;
            double *nl = realloc(w->lat, cap * sizeof *nl);
            if (!nl) {
                snprintf(w->msg, sizeof w->msg, "out of memory");
                w->failed = 1;
                break;
            }
            w->lat = nl;
            w->cap = cap;
        }
        w->lat[w->n++] = t1 - t;
        t = t1;
    }
    w->t_end = t;
    return NULL;
}

struct result {
    size_t calls;
    double wall_s, rps, p50_ms, p99_ms, mean_ms, cpu_ms_per_call;
};

static void
summarize(double *lat, size_t n, double wall, double cpu, struct result *res)
{
    qsort(lat, n, sizeof *lat, cmp_double);
    double sum = 0.0;
    for (size_t k = 0; k < n; k++)
        sum += lat[k];
    res->calls = n;
    res->wall_s = wall;
    res->rps = wall > 0.0 ? (double)n / wall : 0.0;
    res->p50_ms = percentile(lat, n, 50.0) * 1e3;
    res->p99_ms = percentile(lat, n, 99.0) * 1e3;
    res->mean_ms = n ? sum / (double)n * 1e3 : 0.0;
    res->cpu_ms_per_call = n ? cpu / (double)n * 1e3 : 0.0;
}

static int
run_threads(const char *body, size_t body_len, int threads, double seconds,
            struct result *res)
{
    struct worker w[MAX_THREADS];
    memset(w, 0, sizeof w);
    pthread_barrier_t start;
    pthread_barrier_init(&start, NULL, (unsigned)threads + 1);
    int started = 0;
    for (int k = 0; k < threads; k++) {
        w[k].body = body;
        w[k].body_len = body_len;
        w[k].start = &start;
        w[k].seconds = seconds;
        if (pthread_create(&w[k].thread, NULL, worker_main, &w[k]) != 0)
            break;
        started++;
    }
    if (started < threads) {
        /* the barrier would never open: leave without joining */
        fprintf(stderr, "bench-inproc: cannot start %d threads\n", threads);
        exit(3);
    }
    double cpu0 = cpu_s();
    pthread_barrier_wait(&start);
    double t0 = now_s();
    double t_end = t0;
    size_t total = 0;
    int failed = 0;
    for (int k = 0; k < threads; k++) {
        pthread_join(w[k].thread, NULL);
        if (w[k].t_end > t_end)
            t_end = w[k].t_end;
        total += w[k].n;
        if (w[k].failed) {
            fprintf(stderr, "bench-inproc: thread %d: %s\n", k, w[k].msg);
            failed = 1;
        }
    }
    double cpu = cpu_s() - cpu0;
    pthread_barrier_destroy(&start);
    double *all = malloc((total ? total : 1) * sizeof *all);
    size_t n = 0;
    for (int k = 0; k < threads; k++) {
        if (all && w[k].n)
            memcpy(all + n, w[k].lat, w[k].n * sizeof *all);
        n += w[k].n;
        free(w[k].lat);
    }
    if (!all) {
        fprintf(stderr, "bench-inproc: out of memory\n");
        return 3;
    }
    summarize(all, n, t_end - t0, cpu, res);
    free(all);
    return failed ? 3 : 0;
}

/* Runs `cfacs smooth --preset P AIRFOIL -o /dev/null` back to back. */
static int
run_process_loop(const char *cfacs, const char *airfoil, const char *preset,
                 double seconds, struct result *res)
{
    size_t cap = 1024, n = 0;
    double *lat = malloc(cap * sizeof *lat);
    if (!lat)
        return 3;
    struct rusage ru0;
    getrusage(RUSAGE_CHILDREN, &ru0);
    double t0 = now_s(), stop = t0 + seconds, t = t0;
    while (t < stop) {
        pid_t pid = fork();
        if (pid < 0) {
            free(lat);
            fprintf(stderr, "bench-inproc: fork: %s\n", strerror(errno));
            return 3;
        }
        if (pid == 0) {
            execl(cfacs, cfacs, "smooth", "--preset", preset, "-o",
                  "/dev/null", airfoil, (char *)NULL);
            fprintf(stderr, "bench-inproc: exec %s: %s\n", cfacs,
                    strerror(errno));
            _exit(127);
        }
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
            ;
        double t1 = now_s();
        /* 0: every step met; 1: a step did not do what its recipe
         * asked (still a result, the daemon answers 200 for it too) */
        if (!WIFEXITED(status) || WEXITSTATUS(status) > 1) {
            free(lat);
            fprintf(stderr, "bench-inproc: %s smooth failed (status %d)\n",
                    cfacs, status);
            return 3;
        }
        if (n == cap) {
            double *nl = realloc(lat, 2 * cap * sizeof *nl);
            if (!nl) {
                free(lat);
                return 3;
            }
            lat = nl;
            cap *= 2;
        }
        lat[n++] = t1 - t;
        t = t1;
    }
    struct rusage ru1;
    getrusage(RUSAGE_CHILDREN, &ru1);
    double cpu =
        (double)(ru1.ru_utime.tv_sec - ru0.ru_utime.tv_sec) +
        (double)(ru1.ru_utime.tv_usec - ru0.ru_utime.tv_usec) * 1e-6 +
        (double)(ru1.ru_stime.tv_sec - ru0.ru_stime.tv_sec) +
        (double)(ru1.ru_stime.tv_usec - ru0.ru_stime.tv_usec) * 1e-6;
    summarize(lat, n, t - t0, cpu, res);
    free(lat);
    return 0;
}

static void
print_result(const char *label, const char *key, int value,
             const struct result *r)
{
    printf("%-22s %8zu %9.1f %9.3f %9.3f %9.3f %11.3f\n", label, r->calls,
           r->rps, r->p50_ms, r->p99_ms, r->mean_ms, r->cpu_ms_per_call);
    printf("bench-http mode=%s %s=%d calls=%zu seconds=%.3f rps=%.1f "
           "p50_ms=%.3f p99_ms=%.3f mean_ms=%.3f cpu_ms_per_call=%.3f\n",
           !strcmp(key, "threads") ? "inproc" : "process", key, value,
           r->calls, r->wall_s, r->rps, r->p50_ms, r->p99_ms, r->mean_ms,
           r->cpu_ms_per_call);
}

static int
usage(void)
{
    fputs("usage: bench-inproc --body-out FILE [--preset NAME] AIRFOIL\n"
          "       bench-inproc --body FILE [--threads 1,2|none] "
          "[--seconds S]\n"
          "                    [--doc-out FILE] [--process-loop CFACS "
          "--airfoil FILE [--preset NAME]]\n",
          stderr);
    return 2;
}

int
main(int argc, char **argv)
{
    const char *body_out = NULL, *body_path = NULL, *doc_out = NULL;
    const char *preset = "cleanup", *threads_list = "1,2";
    const char *cfacs = NULL, *airfoil = NULL;
    double seconds = 5.0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        bool v = i + 1 < argc;
        if (!strcmp(a, "--body-out") && v)
            body_out = argv[++i];
        else if (!strcmp(a, "--body") && v)
            body_path = argv[++i];
        else if (!strcmp(a, "--doc-out") && v)
            doc_out = argv[++i];
        else if (!strcmp(a, "--preset") && v)
            preset = argv[++i];
        else if (!strcmp(a, "--threads") && v)
            threads_list = argv[++i];
        else if (!strcmp(a, "--seconds") && v) {
            char *end;
            seconds = strtod(argv[++i], &end);
            if (*end != '\0' || !(seconds > 0.0))
                return usage();
        }
        else if (!strcmp(a, "--process-loop") && v)
            cfacs = argv[++i];
        else if (!strcmp(a, "--airfoil") && v)
            airfoil = argv[++i];
        else if (a[0] != '-' && !airfoil)
            airfoil = a;
        else
            return usage();
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (body_out) {
        if (!airfoil)
            return usage();
        return write_body(airfoil, preset, body_out);
    }
    if (!body_path || !(seconds > 0.0) || (cfacs && !airfoil))
        return usage();
    size_t body_len = 0;
    char *body = read_file(body_path, &body_len);
    if (!body)
        return 2;

    /* One call first: it must succeed, and its document is the answer
     * the daemon should give byte for byte. */
    char msg[MSG_SIZE];
    size_t doc_len = 0;
    char *doc = one_call(body, body_len, &doc_len, msg, sizeof msg);
    if (!doc) {
        fprintf(stderr, "bench-inproc: %s\n", msg);
        free(body);
        return 2;
    }
    if (doc_out) {
        FILE *f = fopen(doc_out, "wb");
        if (!f || fwrite(doc, 1, doc_len, f) != doc_len || fclose(f) != 0) {
            fprintf(stderr, "bench-inproc: cannot write %s\n", doc_out);
            free(doc);
            free(body);
            return 2;
        }
    }
    free(doc);
    printf("bench-inproc: body %zu bytes, document %zu bytes, %.1f s per "
           "setting\n", body_len, doc_len, seconds);
    printf("%-22s %8s %9s %9s %9s %9s %11s\n", "setting", "calls", "req/s",
           "p50_ms", "p99_ms", "mean_ms", "cpu_ms/call");
    int rc = 0;
    if (!strcmp(threads_list, "none"))
        threads_list = ""; /* only the process loop */
    for (const char *p = threads_list; *p && rc == 0;) {
        char *end = NULL;
        long t = strtol(p, &end, 10);
        if (end == p || t < 1 || t > MAX_THREADS) {
            fprintf(stderr, "bench-inproc: --threads %s: 1..%d, "
                    "comma-separated\n", threads_list, MAX_THREADS);
            rc = 2;
            break;
        }
        struct result r;
        rc = run_threads(body, body_len, (int)t, seconds, &r);
        if (rc == 0) {
            char label[32];
            snprintf(label, sizeof label, "inproc threads=%ld", t);
            print_result(label, "threads", (int)t, &r);
        }
        p = *end == ',' ? end + 1 : end;
    }
    if (rc == 0 && cfacs) {
        struct result r;
        rc = run_process_loop(cfacs, airfoil, preset, seconds, &r);
        if (rc == 0)
            print_result("process loop (cfacs)", "procs", 1, &r);
    }
    free(body);
    return rc;
}
