/*
 * test_http_static.c - the dashboard's files as a running build/cfacsd
 * serves them (server/static_files.c): GET / and every file of web/dist
 * at /assets/{name}, byte for byte, with the Content-Type of its
 * extension, Cache-Control: no-cache, a strong ETag and the security
 * headers; conditional requests (304 for a matching If-None-Match, weak
 * or "*"); names that are not in the embedded table, including traversal
 * attempts sent raw so that no client normalizes them, answered 404;
 * other methods 405; the page's own references all served. The browser
 * tests of the page itself are web/test/e2e.mjs.
 *
 * Each scenario returns a bit-coded failure value (bit k = step k red);
 * the x-req ids of openapi.yaml a step covers are cited in its comment.
 */
#include "../check.h"
#include "tests/http/harness.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static struct hdaemon *D;
static char why[512];

static bool
is_etag(const char *v)
{
    if (!v || strlen(v) != 26 || v[0] != '"' || v[25] != '"')
        return false;
    for (int k = 1; k < 25; k++)
        if (!strchr("0123456789abcdef", v[k]))
            return false;
    return true;
}

static const char *
type_of(const char *name)
{
    const char *dot = strrchr(name, '.');
    if (dot && !strcmp(dot, ".html"))
        return "text/html; charset=utf-8";
    if (dot && !strcmp(dot, ".js"))
        return "text/javascript; charset=utf-8";
    if (dot && !strcmp(dot, ".css"))
        return "text/css; charset=utf-8";
    return NULL;
}

/* One file: path answers 200 with the bytes of web/dist/name.
 * R-WEB-001, R-WEB-002, R-WEB-003, R-WEB-004 */
static unsigned
check_file(const char *path, const char *name)
{
    unsigned f = 0;
    char file[512];
    snprintf(file, sizeof file, "web/dist/%s", name);
    size_t len = 0;
    char *want = h_read_file(file, &len);
    struct hresp r;
    hc_get(D, path, &r);
    STEP(f, 0,
         want && r.status == 200 && r.len == len && !memcmp(r.body, want, len),
         "GET %s: status %ld, %zu bytes; %s has %zu", path, r.status, r.len,
         file, len);
    const char *type = type_of(name);
    STEP(f, 1, type && h_header_is(&r, "content-type", type),
         "GET %s: Content-Type %s", path, hc_header(&r, "content-type"));
    STEP(f, 2,
         h_header_is(&r, "cache-control", "no-cache") &&
             is_etag(hc_header(&r, "etag")),
         "GET %s: Cache-Control %s, ETag %s", path,
         hc_header(&r, "cache-control"), hc_header(&r, "etag"));
    const char *csp = hc_header(&r, "content-security-policy");
    STEP(f, 3,
         h_header_is(&r, "x-content-type-options", "nosniff") && csp &&
             strstr(csp, "default-src 'self'") &&
             strstr(csp, "script-src 'self'"),
         "GET %s: nosniff and a self-only policy (CSP %s)", path,
         csp ? csp : "(none)");
    free(want);
    hc_clear(&r);
    return f;
}

/* Every file of web/dist at /assets/{name}; index.html also at /. */
static unsigned
scenario_files(void)
{
    unsigned f = 0;
    f |= check_file("/", "index.html");
    DIR *dir = opendir("web/dist");
    int n = 0;
    struct dirent *e;
    while (dir && (e = readdir(dir))) {
        if (e->d_name[0] == '.')
            continue;
        char path[300];
        snprintf(path, sizeof path, "/assets/%s", e->d_name);
        f |= check_file(path, e->d_name);
        n++;
    }
    if (dir)
        closedir(dir);
    STEP(f, 4, n >= 3,
         "web/dist holds %d files (index.html, app.js, "
         "app.css at least)",
         n);
    /* the query string is not part of the name */
    struct hresp r;
    hc_get(D, "/assets/app.js?v=1", &r);
    STEP(f, 5, r.status == 200, "GET /assets/app.js?v=1: %ld", r.status);
    hc_clear(&r);
    return f;
}

/* The page's own references (src= and href= under /assets/) are served. */
static unsigned
scenario_references(void)
{
    unsigned f = 0;
    struct hresp page;
    hc_get(D, "/", &page);
    int refs = 0;
    for (const char *p = page.body; (p = strstr(p, "\"/assets/")); p++) {
        char path[128];
        const char *end = strchr(p + 1, '"');
        if (!end || (size_t)(end - p) >= sizeof path)
            break;
        snprintf(path, sizeof path, "%.*s", (int)(end - p - 1), p + 1);
        struct hresp r;
        hc_get(D, path, &r);
        STEP(f, 0, r.status == 200 && r.len > 0, "the page's %s: %ld", path,
             r.status);
        hc_clear(&r);
        refs++;
    }
    STEP(f, 1, refs >= 2,
         "the page references %d files under /assets/ "
         "(app.js and app.css)",
         refs);
    STEP(f, 2,
         !strstr(page.body, "src=\"http") && !strstr(page.body, "href=\"http"),
         "the page loads nothing from another host");
    hc_clear(&page);
    return f;
}

/* If-None-Match: the ETag (strong or weak, in a list) or "*" is 304
 * without a body and with the same ETag; another tag is 200. R-WEB-005 */
static unsigned
scenario_conditional(void)
{
    unsigned f = 0;
    struct hresp r;
    hc_get(D, "/assets/app.js", &r);
    char etag[64];
    snprintf(etag, sizeof etag, "%s",
             hc_header(&r, "etag") ? hc_header(&r, "etag") : "");
    hc_clear(&r);
    const char *prefix[] = {"", "W/", "\"0000\", ", "*"};
    for (int k = 0; k < 4; k++) {
        char line[128], value[96];
        snprintf(value, sizeof value, "%s%s", prefix[k], k < 3 ? etag : "");
        snprintf(line, sizeof line, "If-None-Match: %s", value);
        struct hreq rq = {
            .method = "GET", .path = "/assets/app.js", .headers = {line, NULL}};
        hc_do(D, &rq, &r);
        STEP(f, 0,
             r.status == 304 && r.len == 0 && h_header_is(&r, "etag", etag) &&
                 h_header_is(&r, "cache-control", "no-cache"),
             "If-None-Match: %s: status %ld, %zu bytes, ETag %s", value,
             r.status, r.len, hc_header(&r, "etag"));
        hc_clear(&r);
    }
    struct hreq other = {.method = "GET",
                         .path = "/assets/app.js",
                         .headers = {"If-None-Match: \"0123\"", NULL}};
    hc_do(D, &other, &r);
    STEP(f, 1, r.status == 200 && r.len > 0,
         "If-None-Match of another tag: %ld", r.status);
    hc_clear(&r);
    /* / and /assets/index.html are the same file, the same tag */
    struct hresp a, b;
    hc_get(D, "/", &a);
    hc_get(D, "/assets/index.html", &b);
    STEP(f, 2,
         hc_header(&a, "etag") &&
             h_header_is(&b, "etag", hc_header(&a, "etag")),
         "ETag of / %s, of /assets/index.html %s", hc_header(&a, "etag"),
         hc_header(&b, "etag"));
    hc_clear(&a);
    hc_clear(&b);
    return f;
}

/* A raw request line, so that dot segments reach the daemon as sent; the
 * status of the answer (0 when none). */
static int
raw_status(const char *target)
{
    int fd = raw_connect(D);
    if (fd < 0)
        return 0;
    char req[512], buf[4096];
    snprintf(req, sizeof req,
             "GET %s HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
             "\r\n",
             target);
    int status = 0;
    bool closed = false;
    double secs = 0;
    if (raw_send(fd, req, strlen(req)) == 0 &&
        raw_read(fd, buf, sizeof buf, 3000, &closed, &secs) > 12)
        sscanf(buf, "HTTP/1.1 %d", &status);
    close(fd);
    return status;
}

/* Names outside the table are 404 problems, whatever they hold; no
 * request reaches a file of the source tree or of the system.
 * R-HTTP-003, R-WEB-002 */
static unsigned
scenario_unknown(void)
{
    unsigned f = 0;
    static const char *const raw[] = {"/assets/../openapi.yaml",
                                      "/assets/..%2fopenapi.yaml",
                                      "/assets/%2e%2e/%2e%2e/etc/passwd",
                                      "/assets/../../etc/passwd",
                                      "/assets//etc/passwd",
                                      "/assets/app.js/../app.js",
                                      "/assets/.",
                                      "/assets/..",
                                      "/assets/app.js%2f",
                                      "/assets/APP.JS",
                                      "/assets/main.js",
                                      "/assets/index.html/"};
    for (size_t k = 0; k < sizeof raw / sizeof raw[0]; k++) {
        int st = raw_status(raw[k]);
        STEP(f, 0, st == 404, "GET %s (raw): %d", raw[k], st);
    }
    char longname[200] = "/assets/";
    memset(longname + 8, 'a', 150);
    longname[158] = '\0';
    static const char *const viacurl[] = {"/assets/nope.js", "/assets/",
                                          "/index.html", "/assets"};
    for (int k = 0; k < 5; k++) {
        const char *path = k < 4 ? viacurl[k] : longname;
        struct hresp r;
        hc_get(D, path, &r);
        STEP(f, 1, h_problem(&r, 404, "not-found", NULL, why, sizeof why),
             "GET %.40s: %s", path, why);
        hc_clear(&r);
    }
    return f;
}

/* Other methods are 405 with Allow; OPTIONS is the 204 preflight.
 * R-HTTP-004 */
static unsigned
scenario_methods(void)
{
    unsigned f = 0;
    static const char *const paths[] = {"/", "/assets/app.js"};
    for (int k = 0; k < 2; k++) {
        struct hreq post = {.method = "POST", .path = paths[k], .body = "{}"};
        struct hresp r;
        hc_do(D, &post, &r);
        STEP(f, 0,
             h_problem(&r, 405, "method-not-allowed", NULL, why, sizeof why) &&
                 h_same_methods(hc_header(&r, "allow"), "GET, OPTIONS"),
             "POST %s: %s; Allow %s", paths[k], why, hc_header(&r, "allow"));
        hc_clear(&r);
        struct hreq del = {.method = "DELETE", .path = paths[k]};
        hc_do(D, &del, &r);
        STEP(f, 1, r.status == 405, "DELETE %s: %ld", paths[k], r.status);
        hc_clear(&r);
        struct hreq opt = {.method = "OPTIONS", .path = paths[k]};
        hc_do(D, &opt, &r);
        STEP(f, 2, r.status == 204, "OPTIONS %s: %ld", paths[k], r.status);
        hc_clear(&r);
    }
    return f;
}

int
main(int argc, char **argv)
{
    (void)argc;
    if (harness_init(argv[0]) != 0)
        return 2;
    const char *flags[] = {"--workers", "1", NULL};
    D = hd_start(flags);
    CHECK(D != NULL, "cfacsd starts");
    if (!D)
        return check_summary("test_http_static");
    unsigned f;
    f = scenario_files();
    CHECK(f == 0, "files: failures 0x%x", f);
    f = scenario_references();
    CHECK(f == 0, "references: failures 0x%x", f);
    f = scenario_conditional();
    CHECK(f == 0, "conditional: failures 0x%x", f);
    f = scenario_unknown();
    CHECK(f == 0, "unknown names: failures 0x%x", f);
    f = scenario_methods();
    CHECK(f == 0, "methods: failures 0x%x", f);
    char last[256];
    int missing = hc_missing_common_headers(last, sizeof last);
    CHECK(missing == 0,
          "%d responses without X-Request-Id or the "
          "Cache-Control of their route; last: %s",
          missing, last);
    CHECK(hd_alive(D), "the daemon is still running");
    CHECK(hd_sanitizer_reports(D) == 0, "no sanitizer report in the log");
    hd_destroy(D);
    return check_summary("test_http_static");
}
