/*
 * data.c - test data and the pure helpers of the HTTP tests (see
 * harness.h): files, request bodies, synthetic airfoils, the in-process
 * reference run, openapi.yaml's operations, metrics and problem checks.
 */
#include "tests/http/harness.h"

#include "api/airfoil_json.h"
#include "api/document.h"
#include "api/request.h"
#include "api/run.h"

#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

void
h_detail(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

char *
h_fmt(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return NULL;
    char *s = malloc((size_t)n + 1);
    if (!s)
        return NULL;
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return s;
}

char *
h_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 65536, n = 0;
    char *s = malloc(cap);
    while (s) {
        size_t r = fread(s + n, 1, cap - n - 1, f);
        n += r;
        if (r == 0)
            break;
        if (n + 1 == cap) {
            char *ns = realloc(s, cap * 2);
            if (!ns) {
                free(s);
                s = NULL;
                break;
            }
            s = ns;
            cap *= 2;
        }
    }
    fclose(f);
    if (!s)
        return NULL;
    s[n] = '\0';
    if (len)
        *len = n;
    return s;
}

char *
h_airfoil_file(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "tests/data/airfoils/%s", name);
    return h_read_file(path, NULL);
}

char *
h_json_string(const char *s)
{
    cJSON *v = cJSON_CreateString(s);
    char *out = v ? cJSON_PrintUnformatted(v) : NULL;
    cJSON_Delete(v);
    return out;
}

char *
h_body_text(const char *file_text, const char *recipe)
{
    char *q = h_json_string(file_text);
    char *body = recipe ? h_fmt("{\"airfoil\":{\"text\":%s},\"recipe\":%s}",
                                q, recipe)
                        : h_fmt("{\"airfoil\":{\"text\":%s}}", q);
    free(q);
    return body;
}

/* xorshift32: the same noise on every machine. */
static double
noise(unsigned *s)
{
    unsigned x = *s;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *s = x;
    return (double)x / 4294967295.0 * 2.0 - 1.0;
}

static double
naca_thickness(double x)
{
    return 5 * 0.12 *
           (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x +
            0.2843 * x * x * x - 0.1015 * x * x * x * x);
}

static void
append_surface(char **p, const char *end, int n, double sign,
               double amplitude, unsigned *s)
{
    for (int i = 0; i < n; i++) {
        double x = (1 - cos(M_PI * i / (n - 1))) / 2;
        double y = sign * naca_thickness(x);
        if (i > 0 && i < n - 1)
            y += amplitude * noise(s);
        if (i == 0)
            x = y = 0;
        *p += snprintf(*p, (size_t)(end - *p), "%s[%.17g,%.17g]", i ? "," : "",
                       x, y);
    }
}

char *
h_synthetic_airfoil(int n, double amplitude, unsigned seed)
{
    size_t cap = (size_t)n * 2 * 56 + 64;
    char *s = malloc(cap);
    if (!s)
        return NULL;
    unsigned state = seed ? seed : 1;
    const char *end = s + cap;
    char *p = s;
    p += snprintf(p, (size_t)(end - p), "{\"upper\":[");
    append_surface(&p, end, n, 1.0, amplitude, &state);
    p += snprintf(p, (size_t)(end - p), "],\"lower\":[");
    append_surface(&p, end, n, -1.0, amplitude, &state);
    snprintf(p, (size_t)(end - p), "]}");
    return s;
}

char *
h_inproc_smooth(const char *body, char *err)
{
    struct cf_error ce;
    cf_error_init(&ce);
    cJSON *doc = NULL;
    char *out = NULL;
    size_t len = 0;
    h_detail(err, 256, "ok");
    if (airfoil_json_doc_parse(body, strlen(body), &doc, &ce) != CF_OK) {
        h_detail(err, 256, "parse: %s", ce.msg);
        return NULL;
    }
    struct request_smooth req;
    request_smooth_init(&req);
    struct recipe_errors errs;
    recipe_errors_init(&errs);
    enum cf_status st = request_smooth_parse(doc, false, &req, &errs);
    cJSON_Delete(doc);
    struct run_result r;
    run_result_init(&r);
    if (st != CF_OK) {
        h_detail(err, 256, "request: %s %s",
                 errs.count ? errs.e[0].pointer : "",
                 errs.count ? errs.e[0].message : "");
    } else if (run_recipe(&req.airfoil.data, req.airfoil.normalize,
                          &req.recipe, &r, &ce) != CF_OK) {
        h_detail(err, 256, "run: %s", ce.msg);
    } else if (document_write(&r, &req.recipe,
                              req.airfoil.data.name ? req.airfoil.data.name
                                                    : "",
                              &out, &len, &ce) != CF_OK) {
        h_detail(err, 256, "document: %s", ce.msg);
        out = NULL;
    }
    run_result_clear(&r);
    request_smooth_clear(&req);
    return out;
}

char *
h_masked(const char *doc)
{
    static const char key[] = "\"elapsed_ms\":";
    size_t n = strlen(doc);
    char *out = malloc(n + 1);
    if (!out)
        return NULL;
    char *o = out;
    const char *p = doc;
    for (;;) {
        const char *k = strstr(p, key);
        if (!k) {
            memcpy(o, p, strlen(p) + 1);
            break;
        }
        k += sizeof key - 1;
        memcpy(o, p, (size_t)(k - p));
        o += k - p;
        *o++ = '0';
        p = k;
        if (!strncmp(p, "null", 4))
            p += 4;
        else
            p += strspn(p, "-+0123456789.eE");
    }
    return out;
}

double
h_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

void
h_sleep_ms(int ms)
{
    struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
    while (nanosleep(&ts, &ts) != 0) {
    }
}

/* ---------------------------------------------------------- openapi.yaml */

static bool
is_http_method(const char *m)
{
    static const char *const all[] = {"get",     "put",  "post",  "delete",
                                      "options", "head", "patch", "trace"};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
        if (!strcmp(m, all[k]))
            return true;
    return false;
}

/* "  /path:" or "    method:" at exactly `indent` spaces: the name. */
static bool
key_at(const char *line, int indent, char *name, size_t size)
{
    for (int k = 0; k < indent; k++)
        if (line[k] != ' ')
            return false;
    const char *s = line + indent;
    if (*s == ' ' || *s == '\0' || *s == '#' || *s == '-')
        return false;
    size_t n = strcspn(s, ":");
    if (s[n] != ':' || n == 0 || n >= size)
        return false;
    const char *rest = s + n + 1;
    rest += strspn(rest, " \r\n");
    if (*rest && *rest != '#')
        return false; /* "key: value": not a mapping key */
    memcpy(name, s, n);
    name[n] = '\0';
    return true;
}

int
oa_read(const char *file, struct oa_op *ops, int max)
{
    FILE *f = fopen(file, "r");
    if (!f)
        return -1;
    char line[1024], path[128] = "";
    bool in_paths = false;
    int n = 0;
    while (fgets(line, sizeof line, f)) {
        char name[128];
        if (line[0] != ' ' && line[0] != '\n' && line[0] != '#') {
            in_paths = !strncmp(line, "paths:", 6);
            continue;
        }
        if (!in_paths)
            continue;
        if (key_at(line, 2, name, sizeof name)) {
            snprintf(path, sizeof path, "%s", name[0] == '/' ? name : "");
        } else if (path[0] && key_at(line, 4, name, sizeof name) &&
                   is_http_method(name) && n < max) {
            snprintf(ops[n].path, sizeof ops[n].path, "%s", path);
            for (size_t k = 0; name[k] && k + 1 < sizeof ops[n].method; k++)
                ops[n].method[k] = (char)(name[k] - 'a' + 'A');
            ops[n].method[strlen(name) < 8 ? strlen(name) : 7] = '\0';
            n++;
        }
    }
    fclose(f);
    return n;
}

static struct oa_op spec_ops[128];
static int spec_n;
static pthread_once_t spec_once = PTHREAD_ONCE_INIT;

static void
spec_load(void)
{
    spec_n = oa_read("openapi.yaml", spec_ops, 128);
    if (spec_n < 0)
        spec_n = 0;
}

/* Whether the path's segments (up to end) match template t. */
static bool
template_match(const char *t, const char *p, size_t plen)
{
    const char *pe = p + plen;
    while (*t && p < pe) {
        if (*t != '/' || *p != '/')
            return false;
        t++;
        p++;
        size_t tn = strcspn(t, "/");
        size_t pn = 0;
        while (p + pn < pe && p[pn] != '/')
            pn++;
        if (t[0] == '{') {
            if (pn == 0)
                return false;
        } else if (tn != pn || strncmp(t, p, tn) != 0) {
            return false;
        }
        t += tn;
        p += pn;
    }
    return *t == '\0' && p == pe;
}

const char *
oa_route(const char *path)
{
    pthread_once(&spec_once, spec_load);
    size_t plen = strcspn(path, "?#");
    for (int k = 0; k < spec_n; k++)
        if (template_match(spec_ops[k].path, path, plen))
            return spec_ops[k].path;
    return NULL;
}

bool
oa_methods(const char *template_path, char *buf, size_t size)
{
    pthread_once(&spec_once, spec_load);
    bool found = false;
    buf[0] = '\0';
    for (int k = 0; k < spec_n; k++) {
        if (strcmp(spec_ops[k].path, template_path))
            continue;
        size_t used = strlen(buf);
        snprintf(buf + used, size - used, "%s%s", found ? "," : "",
                 spec_ops[k].method);
        found = true;
    }
    return found;
}

/* ------------------------------------------------------------- checking */

double
h_metric(const char *text, const char *series)
{
    size_t n = strlen(series);
    for (const char *p = text; p && *p;) {
        if (!strncmp(p, series, n) && p[n] == ' ')
            return strtod(p + n + 1, NULL);
        p = strchr(p, '\n');
        if (p)
            p++;
    }
    return NAN;
}

/* The checks of h_problem on the parsed document. */
static bool
problem_fields(const cJSON *doc, const struct hresp *r, int status,
               const char *slug, const char *instance, char *why,
               size_t size)
{
    char type[96];
    snprintf(type, sizeof type, "urn:cfacs:problem:%s", slug);
    const char *t = hj_str(doc, "type"), *rid = hj_str(doc, "request_id");
    const char *hid = hc_header(r, "x-request-id");
    if (!t || strcmp(t, type))
        snprintf(why, size, "type %s, want %s", t ? t : "(none)", type);
    else if (!hj_str(doc, "title") || !hj_str(doc, "title")[0])
        snprintf(why, size, "no title");
    else if (hj_int(doc, "status") != status)
        snprintf(why, size, "body status %d", hj_int(doc, "status"));
    else if (!hj_str(doc, "detail"))
        snprintf(why, size, "no detail");
    else if (instance && (!hj_str(doc, "instance") ||
                          strcmp(hj_str(doc, "instance"), instance)))
        snprintf(why, size, "instance %s, want %s",
                 hj_str(doc, "instance") ? hj_str(doc, "instance") : "-",
                 instance);
    else if (!rid || !hid || strcmp(rid, hid))
        snprintf(why, size, "request_id %s, X-Request-Id %s",
                 rid ? rid : "-", hid ? hid : "-");
    else
        return true;
    return false;
}

bool
h_problem(const struct hresp *r, int status, const char *slug,
          const char *instance, char *why, size_t size)
{
    const char *ct = hc_header(r, "content-type");
    const char *cc = hc_header(r, "cache-control");
    if (r->status != status) {
        snprintf(why, size, "status %ld, want %d (%s%.200s)", r->status,
                 status, r->status ? "" : r->error, r->body ? r->body : "");
        return false;
    }
    if (!ct || strncmp(ct, "application/problem+json", 24)) {
        snprintf(why, size, "content type %s", ct ? ct : "(none)");
        return false;
    }
    if (!cc || strcmp(cc, "no-store")) {
        snprintf(why, size, "Cache-Control %s", cc ? cc : "(none)");
        return false;
    }
    cJSON *doc = hc_json(r);
    if (!doc) {
        snprintf(why, size, "body is not JSON: %.200s", r->body);
        return false;
    }
    bool ok = problem_fields(doc, r, status, slug, instance, why, size);
    cJSON_Delete(doc);
    return ok;
}

static const cJSON *
member(const cJSON *o, const char *path)
{
    char key[128];
    while (o && *path) {
        size_t n = strcspn(path, "/");
        if (n >= sizeof key)
            return NULL;
        memcpy(key, path, n);
        key[n] = '\0';
        if (cJSON_IsArray(o) && n > 0 && strspn(key, "0123456789") == n)
            o = cJSON_GetArrayItem(o, (int)strtol(key, NULL, 10));
        else
            o = cJSON_GetObjectItemCaseSensitive(o, key);
        path += n;
        if (*path == '/')
            path++;
    }
    return o;
}

const char *
hj_str(const cJSON *o, const char *path)
{
    const cJSON *v = member(o, path);
    return cJSON_IsString(v) ? v->valuestring : NULL;
}

double
hj_num(const cJSON *o, const char *path)
{
    const cJSON *v = member(o, path);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

int
hj_int(const cJSON *o, const char *path)
{
    const cJSON *v = member(o, path);
    return cJSON_IsNumber(v) ? (int)v->valuedouble : -1;
}

int
hj_len(const cJSON *o, const char *path)
{
    const cJSON *v = member(o, path);
    return cJSON_IsArray(v) ? cJSON_GetArraySize(v) : -1;
}

bool
h_job_finished(const cJSON *job)
{
    const char *s = hj_str(job, "state");
    return s && (!strcmp(s, "succeeded") || !strcmp(s, "failed") ||
                 !strcmp(s, "cancelled"));
}

cJSON *
h_wait_job(const struct hdaemon *d, const char *id, int timeout_ms)
{
    char path[128];
    snprintf(path, sizeof path, "/v1/jobs/%s", id);
    double end = h_now() + timeout_ms / 1000.0;
    cJSON *last = NULL;
    for (;;) {
        struct hresp r;
        if (hc_get(d, path, &r) == 0 && r.status == 404) {
            hc_clear(&r);
            return last; /* no such job: nothing to wait for */
        }
        if (r.status == 200) {
            cJSON *j = hc_json(&r);
            if (j) {
                cJSON_Delete(last);
                last = j;
            }
        }
        hc_clear(&r);
        if ((last && h_job_finished(last)) || h_now() >= end)
            return last;
        h_sleep_ms(30);
    }
}

cJSON *
h_get_json(const struct hdaemon *d, const char *path, long *status)
{
    struct hresp r;
    hc_get(d, path, &r);
    if (status)
        *status = r.status;
    cJSON *j = hc_json(&r);
    hc_clear(&r);
    return j;
}

double
h_metric_now(const struct hdaemon *d, const char *series)
{
    struct hresp r;
    double v = NAN;
    if (hc_get(d, "/metrics", &r) == 0 && r.status == 200)
        v = h_metric(r.body, series);
    hc_clear(&r);
    return v;
}

double
h_metric_wait(const struct hdaemon *d, const char *series, double want,
              int timeout_ms)
{
    double end = h_now() + timeout_ms / 1000.0;
    double v = h_metric_now(d, series);
    while (!(v >= want) && h_now() < end) {
        h_sleep_ms(10);
        double now = h_metric_now(d, series);
        if (!isnan(now))
            v = now;
    }
    return v;
}

long long
h_time_ms(const char *s)
{
    int y, mo, dd, h, mi, sec, ms, n = 0;
    if (!s || strlen(s) != 24 ||
        sscanf(s, "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ%n", &y, &mo, &dd, &h, &mi,
               &sec, &ms, &n) != 7 ||
        n != 24)
        return -1;
    struct tm tm;
    memset(&tm, 0, sizeof tm);
    tm.tm_year = y - 1900;
    tm.tm_mon = mo - 1;
    tm.tm_mday = dd;
    tm.tm_hour = h;
    tm.tm_min = mi;
    tm.tm_sec = sec;
    return (long long)timegm(&tm) * 1000 + ms;
}

bool
h_header_is(const struct hresp *r, const char *name, const char *want)
{
    const char *v = hc_header(r, name);
    return v && !strcmp(v, want);
}

bool
h_is_hex32(const char *s)
{
    return s && strlen(s) == 32 && strspn(s, "0123456789abcdef") == 32;
}

/* Whether method m (length n) is a token of list. */
static bool
has_token(const char *list, const char *m, size_t n)
{
    for (const char *p = list; *p;) {
        p += strspn(p, ", ");
        size_t k = strcspn(p, ", ");
        if (k == n && k > 0 && !strncmp(p, m, n))
            return true;
        p += k;
    }
    return false;
}

static int
count_tokens(const char *list, const char *other, bool *all_in)
{
    int n = 0;
    *all_in = true;
    for (const char *p = list; *p;) {
        p += strspn(p, ", ");
        size_t k = strcspn(p, ", ");
        if (k == 0)
            break;
        n++;
        *all_in = *all_in && has_token(other, p, k);
        p += k;
    }
    return n;
}

bool
h_same_methods(const char *a, const char *b)
{
    if (!a || !b)
        return false;
    bool ab = false, ba = false;
    int na = count_tokens(a, b, &ab), nb = count_tokens(b, a, &ba);
    return na > 0 && na == nb && ab && ba;
}

bool
h_has_error_pointer(const struct hresp *r, const char *pointer)
{
    cJSON *doc = hc_json(r);
    const cJSON *it;
    bool found = false;
    cJSON_ArrayForEach(it, cJSON_GetObjectItemCaseSensitive(doc, "errors"))
    {
        const char *p = hj_str(it, "pointer");
        if (p && !strcmp(p, pointer) && hj_str(it, "message"))
            found = true;
    }
    cJSON_Delete(doc);
    return found;
}

void
h_concrete_path(const char *tpl, const char *id, char *out, size_t size)
{
    size_t o = 0;
    for (const char *t = tpl; *t && o + 1 < size;) {
        const char *put = NULL;
        if (!strncmp(t, "{id}", 4)) {
            put = id;
            t += 4;
        } else if (!strncmp(t, "{k}", 3)) {
            put = "0";
            t += 3;
        }
        if (!put) {
            out[o++] = *t++;
            continue;
        }
        while (*put && o + 1 < size)
            out[o++] = *put++;
    }
    out[o] = '\0';
}

long
h_post_job(const struct hdaemon *d, const char *body, const char *key,
           char *id)
{
    char kh[256];
    snprintf(kh, sizeof kh, "Idempotency-Key: %.200s", key ? key : "");
    struct hreq rq = {.path = "/v1/jobs", .body = body};
    if (key)
        rq.headers[0] = kh;
    struct hresp r;
    hc_do(d, &rq, &r);
    cJSON *j = r.status == 202 ? hc_json(&r) : NULL;
    const char *s = hj_str(j, "id");
    snprintf(id, 64, "%s", s ? s : "");
    cJSON_Delete(j);
    long st = r.status;
    hc_clear(&r);
    return st;
}
