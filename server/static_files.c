/*
 * static_files.c - serves the embedded dashboard (static_files.h): the
 * lookup by exact name in the generated table, the Content-Type by
 * extension, and the conditional answer (ETag / If-None-Match). Runs on
 * the libmicrohttpd thread: a table scan and one copy of the file.
 */
#include "server/static_files.h"

#include "server/http.h"
#include "server/routes.h"
#include "server/server.h"

#include <string.h>
#include <strings.h>

#define ASSET_PREFIX "/assets/"
#define NAME_MAX_LEN 64

/* Headers of every dashboard file, as name, value pairs: no sniffing, and
 * a policy that lets the page load only its own scripts and styles.
 * connect-src allows other origins so that a page can talk to another
 * daemon that lists it in --cors-origins. */
static const char *const file_headers[] = {
    "X-Content-Type-Options", "nosniff", "Content-Security-Policy",
    "default-src 'self'; script-src 'self'; style-src 'self' "
    "'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self' "
    "http: https:; frame-ancestors 'none'; base-uri 'none'; "
    "form-action 'none'",
    NULL};

const struct static_asset *
static_files_find(const char *name)
{
    if (!name || strlen(name) > NAME_MAX_LEN)
        return NULL;
    for (size_t k = 0; k < static_assets_count; k++)
        if (!strcmp(static_assets[k].name, name))
            return &static_assets[k];
    return NULL;
}

const char *
static_files_type(const char *name)
{
    static const struct {
        const char *ext, *type;
    } types[] = {
        {".html", "text/html; charset=utf-8"},
        {".js", "text/javascript; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},
        {".svg", "image/svg+xml"},
        {".png", "image/png"},
        {".json", "application/json"},
        {".txt", "text/plain; charset=utf-8"},
    };
    const char *dot = name ? strrchr(name, '.') : NULL;
    for (size_t k = 0; dot && k < sizeof types / sizeof types[0]; k++)
        if (!strcasecmp(dot, types[k].ext))
            return types[k].type;
    return "application/octet-stream";
}

/* Whether an If-None-Match value lists etag (or is "*"). */
static bool
is_etag_listed(const char *list, const char *etag)
{
    size_t n = strlen(etag);
    while (list && *list) {
        while (*list == ' ' || *list == ',')
            list++;
        if (!strncmp(list, "W/", 2))
            list += 2;
        size_t len = strcspn(list, ",");
        while (len > 0 && list[len - 1] == ' ')
            len--;
        if ((len == 1 && *list == '*') || (len == n && !strncmp(list, etag, n)))
            return true;
        list += strcspn(list, ",");
    }
    return false;
}

void
static_files_reply(struct request *rq)
{
    const char *name = "index.html";
    if (rq->route == ROUTE_ASSET)
        name = rq->url + strlen(ASSET_PREFIX);
    const struct static_asset *a = static_files_find(name);
    if (!a) {
        reply_problem(rq, PROBLEM_NOT_FOUND, NULL, "no dashboard file %s",
                      rq->url);
        return;
    }
    if (is_etag_listed(http_header(rq, "If-None-Match"), a->etag))
        reply_owned(rq, 304, NULL, NULL, 0);
    else
        reply_copy(rq, 200, static_files_type(a->name), a->data, a->len);
    if (rq->reply.status == 503)
        return; /* out of memory: the no-store problem answer */
    rq->reply.cache_control = "no-cache";
    rq->reply.etag = a->etag;
    rq->reply.headers = file_headers;
}
