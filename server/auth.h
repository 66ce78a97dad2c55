/*
 * auth.h - bearer tokens and scopes. The token file (--tokens) holds one
 * line per token: the SHA-256 of the token (64 hex digits), the principal
 * name and a comma-separated list of scopes. Only hashes are stored, so
 * the file is not a credential. A request's token is hashed and compared
 * in constant time with every entry of the table (no early exit), so the
 * time taken says nothing about which entry, or how much of one, matched.
 *
 * Thread safety: an auth object is shared by every libmicrohttpd thread;
 * auth_reload (SIGHUP, main thread) swaps the table under the object's
 * mutex, and auth_check reads it under the same mutex. Nothing else is
 * locked while it is held (a leaf lock).
 */
#ifndef CFACS_SERVER_AUTH_H
#define CFACS_SERVER_AUTH_H

#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Scopes (bits). admin holds every other one and sees every job. */
enum auth_scope {
    SCOPE_SMOOTH = 1u << 0,      /* the synchronous routes */
    SCOPE_JOBS_SUBMIT = 1u << 1, /* POST /v1/jobs, DELETE own jobs */
    SCOPE_JOBS_READ = 1u << 2,   /* list and read own jobs */
    SCOPE_METRICS = 1u << 3,     /* GET /metrics */
    SCOPE_ADMIN = 1u << 4,       /* all of the above, on every job */
};
#define SCOPE_ALL 0x1fu

/* What a route needs (routes.c's table): AUTH_OPEN for no token at all,
 * AUTH_ANY for any valid token, or scope bits (any token holding all of
 * them, or admin). */
#define AUTH_ANY 0u
#define AUTH_OPEN 0x100u

#define AUTH_PRINCIPAL_MAX 64 /* bytes of a principal name */
#define AUTH_MAX_TOKENS 10000 /* lines of a token file, at most */
#define AUTH_DIGEST_SIZE 32   /* SHA-256 */
#define AUTH_TOKEN_PREFIX "cfacs_"
/* Bytes of a token made by auth_token_new: prefix + 64 hex digits. */
#define AUTH_TOKEN_LEN (sizeof AUTH_TOKEN_PREFIX - 1 + 64)

/* Who a request is. Without --tokens every request is the anonymous
 * principal "" with every scope. */
struct auth_identity {
    char principal[AUTH_PRINCIPAL_MAX + 1]; /* name from the file */
    unsigned scopes;                        /* enum auth_scope bits */
};

/* The outcome of auth_check. */
enum auth_result {
    AUTH_OK = 0,        /* identity filled, scopes suffice */
    AUTH_MISSING = 1,   /* no bearer token (401) */
    AUTH_INVALID = 2,   /* a token no line matches (401) */
    AUTH_FORBIDDEN = 3, /* a valid token without the scope (403) */
};

typedef struct auth auth;

/* Loads the token file at path. Allocates; free with auth_destroy.
 * NULL with err (CF_EIO unreadable, CF_EINVAL naming the line) on
 * failure. */
auth *auth_create(const char *path, struct cf_error *err);

/* NULL-safe. */
void auth_destroy(auth *a);

/* Reads the file again and swaps the table in; on any error the old table
 * stays and err says why. *count receives the entries now in use. */
enum cf_status auth_reload(auth *a, int *count,
                           struct cf_error *err) CF_WARN_UNUSED;

/* Entries in the table now. */
int auth_count(auth *a);

/* Checks an Authorization header value (NULL when absent) against the
 * table and need (AUTH_ANY or scope bits). Fills *id on AUTH_OK and
 * AUTH_FORBIDDEN. Never logs; the token is only hashed. */
enum auth_result auth_check(auth *a, const char *authorization, unsigned need,
                            struct auth_identity *id);

/* Entry comparisons made by auth_check so far (every check compares with
 * every entry: tests read it to see that no lookup exits early). */
long auth_compares(auth *a);

/* Constant-time equality of n bytes: the same instructions run whatever
 * the contents. */
bool auth_is_equal_ct(const uint8_t *x, const uint8_t *y, size_t n);

/* SHA-256 of len bytes into out (GnuTLS). CF_EIO when the library fails. */
enum cf_status auth_sha256(const void *data, size_t len,
                           uint8_t out[AUTH_DIGEST_SIZE]) CF_WARN_UNUSED;

/* Parses "smooth,jobs:read" into scope bits. CF_EINVAL naming the unknown
 * scope. An empty list is an error. */
enum cf_status auth_parse_scopes(const char *list, unsigned *out,
                                 struct cf_error *err) CF_WARN_UNUSED;

/* Writes scope names ("smooth,jobs:submit") into buf (size >= 64). */
void auth_scope_names(unsigned scopes, char *buf, size_t size);

/* Whether name is a valid principal: 1 to AUTH_PRINCIPAL_MAX of
 * [A-Za-z0-9._@-]. */
bool auth_is_principal(const char *name);

/* A fresh token (AUTH_TOKEN_LEN characters + NUL into token, from
 * getrandom: 256 random bits) and its file line "HASH NAME SCOPES" (into
 * line, size >= 256). CF_EINVAL for a bad name or scopes, CF_EIO when no
 * randomness is available. */
enum cf_status auth_token_new(const char *name, const char *scopes, char *token,
                              char *line, size_t size,
                              struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_SERVER_AUTH_H */
