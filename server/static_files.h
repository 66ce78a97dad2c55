/*
 * static_files.h - the dashboard's files (web/dist, embedded at build time
 * by scripts/embed-web.sh into build/gen/web_assets.c) and their answers:
 * GET / is index.html, GET /assets/{name} one of the others. Names are
 * looked up in the embedded table only, so no request reaches the file
 * system (no traversal is possible); the answer carries the file's
 * Content-Type, an ETag and Cache-Control: no-cache, and a matching
 * If-None-Match gets 304 without a body.
 */
#ifndef CFACS_SERVER_STATIC_FILES_H
#define CFACS_SERVER_STATIC_FILES_H

#include <stddef.h>

struct request;

struct static_asset {
    const char *name; /* file name, [A-Za-z0-9._-] */
    const char *data; /* its bytes (NUL-terminated, len bytes) */
    size_t len;       /* byte count */
    const char *etag; /* strong ETag, quoted hex of the SHA-256 */
};

/* The embedded table (generated). */
extern const struct static_asset static_assets[];
extern const size_t static_assets_count;

/* The asset called name, NULL when there is none. */
const struct static_asset *static_files_find(const char *name);

/* The Content-Type for a file name, by its extension
 * (application/octet-stream when unknown). Static string. */
const char *static_files_type(const char *name);

/* Answers GET / (route ROUTE_DASHBOARD) and GET /assets/{name}
 * (ROUTE_ASSET) into rq->reply: 200 with the file, 304 when If-None-Match
 * names its ETag, 404 problem when the name is unknown. */
void static_files_reply(struct request *rq);

#endif /* CFACS_SERVER_STATIC_FILES_H */
