/*
 * auth.c - the token table (auth.h): reading the token file, hashing and
 * constant-time lookup of bearer tokens, scope names, and new tokens.
 *
 * Design: a table is an immutable array of (digest, principal, scopes)
 * made by one read of the file; a reload builds a new one and swaps the
 * pointer under the mutex, so a check sees the old table or the new one,
 * never a mix. A lookup hashes the presented token (outside the lock),
 * then compares the digest with every entry, OR-ing the match into a mask
 * without branching on the bytes, and picks the entry through that mask:
 * the work done is the same for a hit on the first entry, on the last,
 * or a miss. SHA-256 comes from GnuTLS (gnutls_hash_fast), the library
 * the TLS support links anyway.
 */
#include "server/auth.h"

#include <ctype.h>
#include <errno.h>
#include <gnutls/crypto.h>
#include <gnutls/gnutls.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/random.h>

#define LINE_MAX_BYTES 512 /* longest line of a token file */

struct entry {
    uint8_t digest[AUTH_DIGEST_SIZE];       /* SHA-256 of the token */
    char principal[AUTH_PRINCIPAL_MAX + 1]; /* who it is */
    unsigned scopes;                        /* enum auth_scope bits */
};

struct table {
    int n;                 /* entries */
    struct entry *entries; /* [n] */
};

struct auth {
    char path[1024]; /* the token file */
    /* Guards table (the pointer; a table itself is immutable). Leaf lock:
     * held for one lookup or one swap, nothing is locked under it. */
    pthread_mutex_t lock;
    struct table *table;  /* current table */
    atomic_long compares; /* entry comparisons (auth_compares) */
};

static const struct {
    const char *name;
    unsigned bit;
} scope_names[] = {
    {"smooth", SCOPE_SMOOTH},       {"jobs:submit", SCOPE_JOBS_SUBMIT},
    {"jobs:read", SCOPE_JOBS_READ}, {"metrics", SCOPE_METRICS},
    {"admin", SCOPE_ADMIN},
};
#define N_SCOPES (sizeof scope_names / sizeof scope_names[0])

/* The empty asm tells the compiler diff may have changed, so it cannot
 * reason about its value inside the loop (and, say, stop at the first
 * difference); the loop runs all n bytes whatever they hold. */
bool
auth_is_equal_ct(const uint8_t *x, const uint8_t *y, size_t n)
{
    uint64_t diff = 0;
    size_t k = 0;
    for (; k + 8 <= n; k += 8) { /* 8 bytes at a time, then the rest */
        uint64_t a, b;
        memcpy(&a, x + k, 8);
        memcpy(&b, y + k, 8);
        diff |= a ^ b;
        __asm__("" : "+r"(diff));
    }
    for (; k < n; k++) {
        diff |= (uint64_t)(x[k] ^ y[k]);
        __asm__("" : "+r"(diff));
    }
    return diff == 0;
}

enum cf_status
auth_sha256(const void *data, size_t len, uint8_t out[AUTH_DIGEST_SIZE])
{
    if (gnutls_hash_fast(GNUTLS_DIG_SHA256, data, len, out) < 0) {
        memset(out, 0, AUTH_DIGEST_SIZE);
        return CF_EIO;
    }
    return CF_OK;
}

bool
auth_is_principal(const char *name)
{
    size_t n = name ? strlen(name) : 0;
    if (n < 1 || n > AUTH_PRINCIPAL_MAX)
        return false;
    for (size_t k = 0; k < n; k++) {
        unsigned char c = (unsigned char)name[k];
        if (!isalnum(c) && c != '.' && c != '_' && c != '@' && c != '-')
            return false;
    }
    return true;
}

enum cf_status
auth_parse_scopes(const char *list, unsigned *out, struct cf_error *err)
{
    *out = 0;
    const char *p = list;
    while (p && *p) {
        size_t n = strcspn(p, ",");
        bool known = false;
        for (size_t k = 0; k < N_SCOPES && n > 0; k++) {
            if (strlen(scope_names[k].name) == n &&
                !strncmp(scope_names[k].name, p, n)) {
                *out |= scope_names[k].bit;
                known = true;
            }
        }
        if (!known)
            return CF_ERROR(err, CF_EINVAL,
                            "unknown scope '%.*s' (smooth, "
                            "jobs:submit, jobs:read, metrics, admin)",
                            (int)(n < 40 ? n : 40), p);
        p += n;
        if (*p == ',')
            p++;
    }
    if (*out == 0)
        return CF_ERROR(err, CF_EINVAL, "no scope given");
    return CF_OK;
}

void
auth_scope_names(unsigned scopes, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < N_SCOPES; k++) {
        if (!(scopes & scope_names[k].bit))
            continue;
        int w = snprintf(buf + used, size - used, "%s%s", used ? "," : "",
                         scope_names[k].name);
        if (w < 0 || (size_t)w >= size - used)
            return;
        used += (size_t)w;
    }
}

static int
hex_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/* 64 hex digits into 32 bytes. */
static bool
parse_digest(const char *hex, size_t n, uint8_t *out)
{
    if (n != 2 * AUTH_DIGEST_SIZE)
        return false;
    for (size_t k = 0; k < AUTH_DIGEST_SIZE; k++) {
        int hi = hex_value(hex[2 * k]), lo = hex_value(hex[2 * k + 1]);
        if (hi < 0 || lo < 0)
            return false;
        out[k] = (uint8_t)(hi << 4 | lo);
    }
    return true;
}

/* The next blank-separated word of *p (length into *n), or NULL. */
static const char *
next_word(const char **p, size_t *n)
{
    const char *s = *p;
    while (*s == ' ' || *s == '\t')
        s++;
    if (!*s) {
        *p = s;
        return NULL;
    }
    *n = strcspn(s, " \t");
    *p = s + *n;
    return s;
}

/* One non-comment line "HASH PRINCIPAL SCOPES" into e. */
static enum cf_status
parse_line(const char *line, int lineno, struct entry *e, struct cf_error *err)
{
    const char *p = line;
    size_t n[3] = {0, 0, 0};
    const char *w[3];
    for (int k = 0; k < 3; k++) {
        w[k] = next_word(&p, &n[k]);
        if (!w[k])
            return CF_ERROR(err, CF_EINVAL,
                            "line %d: expected SHA256HEX "
                            "PRINCIPAL SCOPES",
                            lineno);
    }
    size_t extra = 0;
    if (next_word(&p, &extra))
        return CF_ERROR(err, CF_EINVAL, "line %d: more than three fields",
                        lineno);
    if (!parse_digest(w[0], n[0], e->digest))
        return CF_ERROR(err, CF_EINVAL,
                        "line %d: the first field must be "
                        "the token's SHA-256 in 64 hex digits (the token "
                        "itself never goes in this file)",
                        lineno);
    char buf[LINE_MAX_BYTES];
    snprintf(buf, sizeof buf, "%.*s", (int)n[1], w[1]);
    if (!auth_is_principal(buf))
        return CF_ERROR(err, CF_EINVAL,
                        "line %d: principal must be 1-%d "
                        "of A-Z a-z 0-9 . _ @ -",
                        lineno, AUTH_PRINCIPAL_MAX);
    memcpy(e->principal, buf, strlen(buf) + 1);
    snprintf(buf, sizeof buf, "%.*s", (int)n[2], w[2]);
    struct cf_error serr;
    cf_error_init(&serr);
    if (auth_parse_scopes(buf, &e->scopes, &serr) != CF_OK)
        return CF_ERROR(err, CF_EINVAL, "line %d: %s", lineno, serr.msg);
    return CF_OK;
}

static void
table_free(struct table *t)
{
    if (!t)
        return;
    free(t->entries);
    free(t);
}

/* Whether line (after trimming) is blank or a comment. */
static bool
is_blank(const char *line)
{
    while (*line == ' ' || *line == '\t')
        line++;
    return *line == '\0' || *line == '#';
}

/* Appends e to t, refusing a digest already present. */
static enum cf_status
table_add(struct table *t, int *cap, const struct entry *e, int lineno,
          struct cf_error *err)
{
    for (int k = 0; k < t->n; k++)
        if (!memcmp(t->entries[k].digest, e->digest, AUTH_DIGEST_SIZE))
            return CF_ERROR(err, CF_EINVAL,
                            "line %d: the same token hash "
                            "is already on an earlier line",
                            lineno);
    if (t->n == AUTH_MAX_TOKENS)
        return CF_ERROR(err, CF_ELIMIT, "more than %d tokens", AUTH_MAX_TOKENS);
    if (t->n == *cap) {
        int nc = *cap ? 2 * *cap : 16;
        struct entry *ne = realloc(t->entries, (size_t)nc * sizeof *ne);
        if (!ne)
            return CF_ERROR(err, CF_ENOMEM, "token table");
        t->entries = ne;
        *cap = nc;
    }
    t->entries[t->n++] = *e;
    return CF_OK;
}

/* Reads every line of f into t. */
static enum cf_status
read_lines(FILE *f, struct table *t, struct cf_error *err)
{
    char line[LINE_MAX_BYTES + 2];
    int lineno = 0, cap = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        size_t len = strlen(line);
        if (len > 0 && line[len - 1] == '\n')
            line[--len] = '\0';
        else if (!feof(f))
            return CF_ERROR(err, CF_EINVAL, "line %d: longer than %d bytes",
                            lineno, LINE_MAX_BYTES);
        if (len > 0 && line[len - 1] == '\r')
            line[--len] = '\0';
        if (is_blank(line))
            continue;
        struct entry e;
        memset(&e, 0, sizeof e);
        enum cf_status st = parse_line(line, lineno, &e, err);
        if (st == CF_OK)
            st = table_add(t, &cap, &e, lineno, err);
        if (st != CF_OK)
            return st;
    }
    if (ferror(f))
        return CF_ERROR(err, CF_EIO, "read error");
    return CF_OK;
}

static struct table *
table_read(const char *path, struct cf_error *err)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        CF_ERROR(err, CF_EIO, "token file %s: %s", path, strerror(errno));
        return NULL;
    }
    struct table *t = calloc(1, sizeof *t);
    struct cf_error lerr;
    cf_error_init(&lerr);
    enum cf_status st =
        t ? read_lines(f, t, &lerr) : CF_ERROR(&lerr, CF_ENOMEM, "token table");
    fclose(f);
    if (st != CF_OK) {
        CF_ERROR(err, st, "token file %s: %s", path, lerr.msg);
        table_free(t);
        return NULL;
    }
    return t;
}

auth *
auth_create(const char *path, struct cf_error *err)
{
    if (!path || !*path || strlen(path) >= sizeof((auth *)0)->path) {
        CF_ERROR(err, CF_EINVAL, "--tokens: path empty or too long");
        return NULL;
    }
    auth *a = calloc(1, sizeof *a);
    if (!a) {
        CF_ERROR(err, CF_ENOMEM, "auth");
        return NULL;
    }
    memcpy(a->path, path, strlen(path) + 1);
    atomic_init(&a->compares, 0);
    if (pthread_mutex_init(&a->lock, NULL) != 0) {
        free(a);
        CF_ERROR(err, CF_ENOMEM, "auth lock");
        return NULL;
    }
    a->table = table_read(path, err);
    if (!a->table) {
        auth_destroy(a);
        return NULL;
    }
    return a;
}

void
auth_destroy(auth *a)
{
    if (!a)
        return;
    table_free(a->table);
    pthread_mutex_destroy(&a->lock);
    free(a);
}

enum cf_status
auth_reload(auth *a, int *count, struct cf_error *err)
{
    struct table *t = table_read(a->path, err);
    if (!t) {
        *count = auth_count(a);
        return err && err->code != CF_OK ? err->code : CF_EIO;
    }
    pthread_mutex_lock(&a->lock);
    struct table *old = a->table;
    a->table = t;
    pthread_mutex_unlock(&a->lock);
    table_free(old); /* no lookup holds it: they run under the lock */
    *count = t->n;
    return CF_OK;
}

int
auth_count(auth *a)
{
    pthread_mutex_lock(&a->lock);
    int n = a->table ? a->table->n : 0;
    pthread_mutex_unlock(&a->lock);
    return n;
}

long
auth_compares(auth *a)
{
    return atomic_load(&a->compares);
}

/* The token of "Bearer <token>" (scheme case-insensitive), or NULL. Its
 * length is bounded by libmicrohttpd's header memory
 * (--connection-memory). */
static const char *
bearer_token(const char *h, size_t *len)
{
    if (!h)
        return NULL;
    while (*h == ' ')
        h++;
    if (strncasecmp(h, "Bearer ", 7) != 0)
        return NULL;
    h += 7;
    while (*h == ' ')
        h++;
    size_t n = strlen(h);
    while (n > 0 && h[n - 1] == ' ')
        n--;
    if (n == 0)
        return NULL;
    *len = n;
    return h;
}

/* Index of the entry with digest d in t, -1 when none: every entry is
 * compared, and the winner chosen through a mask (no branch on data). */
static int
table_find(const struct table *t, const uint8_t *d, long *compared)
{
    unsigned found = 0;
    int index = -1;
    for (int k = 0; k < t->n; k++) {
        unsigned hit =
            auth_is_equal_ct(t->entries[k].digest, d, AUTH_DIGEST_SIZE);
        unsigned mask = 0u - (hit & ~found); /* all ones on the first hit */
        index = (int)(((unsigned)k & mask) | ((unsigned)index & ~mask));
        found |= hit;
    }
    *compared = t->n;
    return index;
}

enum auth_result
auth_check(auth *a, const char *authorization, unsigned need,
           struct auth_identity *id)
{
    memset(id, 0, sizeof *id);
    size_t len = 0;
    const char *tok = bearer_token(authorization, &len);
    if (!tok)
        return AUTH_MISSING;
    uint8_t d[AUTH_DIGEST_SIZE];
    if (auth_sha256(tok, len, d) != CF_OK)
        return AUTH_INVALID;
    long compared = 0;
    pthread_mutex_lock(&a->lock);
    int k = table_find(a->table, d, &compared);
    if (k >= 0) {
        memcpy(id->principal, a->table->entries[k].principal,
               sizeof id->principal);
        id->scopes = a->table->entries[k].scopes;
    }
    pthread_mutex_unlock(&a->lock);
    atomic_fetch_add(&a->compares, compared);
    if (k < 0)
        return AUTH_INVALID;
    if (id->scopes & SCOPE_ADMIN)
        id->scopes = SCOPE_ALL;
    return (id->scopes & need) == need ? AUTH_OK : AUTH_FORBIDDEN;
}

static enum cf_status
random_bytes(uint8_t *buf, size_t n)
{
    size_t got = 0;
    while (got < n) {
        ssize_t r = getrandom(buf + got, n - got, 0);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return CF_EIO;
        got += (size_t)r;
    }
    return CF_OK;
}

static void
to_hex(const uint8_t *raw, size_t n, char *out)
{
    static const char hex[] = "0123456789abcdef";
    for (size_t k = 0; k < n; k++) {
        out[2 * k] = hex[raw[k] >> 4];
        out[2 * k + 1] = hex[raw[k] & 15];
    }
    out[2 * n] = '\0';
}

enum cf_status
auth_token_new(const char *name, const char *scopes, char *token, char *line,
               size_t size, struct cf_error *err)
{
    token[0] = line[0] = '\0';
    if (!auth_is_principal(name))
        return CF_ERROR(err, CF_EINVAL,
                        "NAME must be 1-%d of A-Z a-z 0-9 "
                        ". _ @ -",
                        AUTH_PRINCIPAL_MAX);
    unsigned bits = 0;
    if (auth_parse_scopes(scopes, &bits, err) != CF_OK)
        return CF_EINVAL;
    uint8_t raw[32], d[AUTH_DIGEST_SIZE];
    if (random_bytes(raw, sizeof raw) != CF_OK)
        return CF_ERROR(err, CF_EIO, "getrandom: %s", strerror(errno));
    memcpy(token, AUTH_TOKEN_PREFIX, sizeof AUTH_TOKEN_PREFIX - 1);
    to_hex(raw, sizeof raw, token + sizeof AUTH_TOKEN_PREFIX - 1);
    if (auth_sha256(token, strlen(token), d) != CF_OK)
        return CF_ERROR(err, CF_EIO, "SHA-256 failed");
    char hex[2 * AUTH_DIGEST_SIZE + 1], names[128];
    to_hex(d, sizeof d, hex);
    auth_scope_names(bits, names, sizeof names);
    snprintf(line, size, "%s %s %s", hex, name, names);
    return CF_OK;
}
