/*
 * jsonw.c - streaming compact JSON writer (see jsonw.h).
 *
 * Design. The text lives in one buffer that doubles as it grows (amortized
 * O(1) per byte), capped at max + JSONW_SLACK bytes: the slack lets the
 * number paths format straight into the buffer with numfmt_double (up to
 * 25 bytes with its NUL, plus a comma) before checking the real length
 * against max, so the hot loop in write_doubles does no copying and no
 * per-number calls besides numfmt_double. Exact writes (punctuation,
 * strings) check the limit before copying. The sticky error is w->err.code.
 */
#include "jsonw.h"

#include "numfmt.h"

#include <stdlib.h>
#include <string.h>

/* Room past max for one speculative number: NUMFMT_BUFSIZE and a comma. */
#define JSONW_SLACK ((size_t)NUMFMT_BUFSIZE + 2)
/* First allocation. */
#define JSONW_MIN_CAP ((size_t)256)

/* Bits of jsonw.level[]. */
#define LEVEL_OBJECT 1u /* the container is an object (else an array) */
#define LEVEL_ITEMS 2u  /* it holds at least one member or element */

static void *
default_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void
default_release(void *ctx, void *p)
{
    (void)ctx;
    free(p);
}

void
jsonw_init_with(struct jsonw *w, size_t max_bytes, const struct cf_allocator *a)
{
    if (!w)
        return;
    memset(w, 0, sizeof *w);
    cf_error_init(&w->err);
    if (a && a->alloc && a->release && a->alloc != default_alloc) {
        w->alloc = *a;
    } else {
        w->alloc.alloc = default_alloc;
        w->alloc.release = default_release;
        w->alloc.ctx = NULL;
        w->std_alloc = true;
    }
    w->max = max_bytes ? max_bytes : JSONW_DEFAULT_MAX_BYTES;
    if (w->max > JSONW_MAX_BYTES) {
        /* kept as given so jsonw_clear reproduces the same failure */
        w->max = JSONW_MAX_BYTES + 1;
        CF_ERROR(&w->err, CF_EINVAL, "JSON writer limit %zu exceeds %zu",
                 max_bytes, JSONW_MAX_BYTES);
    }
}

void
jsonw_init(struct jsonw *w, size_t max_bytes)
{
    jsonw_init_with(w, max_bytes, NULL);
}

void
jsonw_clear(struct jsonw *w)
{
    if (!w)
        return;
    struct cf_allocator a = w->alloc;
    size_t max = w->max;

    if (w->buf)
        a.release(a.ctx, w->buf);
    jsonw_init_with(w, max, &a);
}

enum cf_status
jsonw_status(const struct jsonw *w)
{
    return w ? w->err.code : CF_EINVAL;
}

bool
jsonw_is_failed(const struct jsonw *w)
{
    return !w || w->err.code != CF_OK;
}

/* Makes cap at least need (need <= max + JSONW_SLACK by the callers).
 * With malloc/free the buffer grows by realloc, which glibc serves for
 * large blocks by mremap without copying or touching the old pages again;
 * with hooks that have no realloc it is allocate, copy, release. */
static enum cf_status
grow(struct jsonw *w, size_t need)
{
    size_t hard = w->max + JSONW_SLACK;
    size_t cap = w->cap ? w->cap : JSONW_MIN_CAP;
    char *nb;

    while (cap < need)
        cap *= 2; /* no overflow: need <= JSONW_MAX_BYTES + 35 */
    if (cap > hard)
        cap = hard;
    if (cap < need)
        return CF_ERROR(&w->err, CF_EINTERNAL,
                        "JSON buffer request %zu over its cap %zu", need, hard);
    if (w->std_alloc) {
        nb = realloc(w->buf, cap);
    } else {
        nb = w->alloc.alloc(w->alloc.ctx, cap);
        if (nb && w->len)
            memcpy(nb, w->buf, w->len);
    }
    if (!nb)
        return CF_ERROR(&w->err, CF_ENOMEM,
                        "growing the JSON buffer to %zu bytes failed", cap);
    if (!w->std_alloc && w->buf)
        w->alloc.release(w->alloc.ctx, w->buf);
    w->buf = nb;
    w->cap = cap;
    return CF_OK;
}

static enum cf_status
limit_error(struct jsonw *w)
{
    return CF_ERROR(&w->err, CF_ELIMIT, "JSON text exceeds %zu bytes", w->max);
}

/* Appends n bytes exactly, keeping room for the final NUL. */
static enum cf_status
append(struct jsonw *w, const char *p, size_t n)
{
    if (n > w->max - w->len)
        return limit_error(w);
    if (w->cap - w->len < n + 1) {
        enum cf_status st = grow(w, w->len + n + 1);
        if (st != CF_OK)
            return st;
    }
    memcpy(w->buf + w->len, p, n);
    w->len += n;
    return CF_OK;
}

/* Ensures room for one speculative number and a comma at w->len. */
static enum cf_status
reserve_number(struct jsonw *w)
{
    if (w->cap - w->len >= JSONW_SLACK - 1)
        return CF_OK;
    return grow(w, w->len + JSONW_SLACK - 1);
}

/* Accepts n formatted bytes at w->len if they fit under max. */
static enum cf_status
commit(struct jsonw *w, size_t n)
{
    if (n > w->max - w->len)
        return limit_error(w);
    w->len += n;
    return CF_OK;
}

/* Structure check and separator before any value. */
static enum cf_status
begin_value(struct jsonw *w)
{
    unsigned char *lv;

    if (w->err.code != CF_OK)
        return w->err.code;
    if (w->depth == 0) {
        if (w->top_done)
            return CF_ERROR(&w->err, CF_EINVAL,
                            "a second top-level JSON value");
        w->top_done = true;
        return CF_OK;
    }
    lv = &w->level[w->depth - 1];
    if (*lv & LEVEL_OBJECT) {
        if (!w->after_key)
            return CF_ERROR(&w->err, CF_EINVAL,
                            "object member value without a key");
        w->after_key = false;
        return CF_OK;
    }
    if (*lv & LEVEL_ITEMS)
        return append(w, ",", 1);
    *lv |= LEVEL_ITEMS;
    return CF_OK;
}

static enum cf_status
begin_container(struct jsonw *w, unsigned char kind, const char *open)
{
    enum cf_status st = begin_value(w);

    if (st != CF_OK)
        return st;
    if (w->depth >= JSONW_MAX_DEPTH)
        return CF_ERROR(&w->err, CF_ELIMIT, "JSON nesting deeper than %d",
                        JSONW_MAX_DEPTH);
    st = append(w, open, 1);
    if (st != CF_OK)
        return st;
    w->level[w->depth++] = kind;
    return CF_OK;
}

static enum cf_status
end_container(struct jsonw *w, unsigned char kind, const char *close)
{
    enum cf_status st;

    if (w->err.code != CF_OK)
        return w->err.code;
    if (w->depth == 0 || (w->level[w->depth - 1] & LEVEL_OBJECT) != kind)
        return CF_ERROR(&w->err, CF_EINVAL, "'%s' does not close an open %s",
                        close, kind ? "object" : "array");
    if (w->after_key)
        return CF_ERROR(&w->err, CF_EINVAL, "object key without a value");
    st = append(w, close, 1);
    if (st != CF_OK)
        return st;
    w->depth--;
    return CF_OK;
}

enum cf_status
jsonw_begin_object(struct jsonw *w)
{
    return begin_container(w, LEVEL_OBJECT, "{");
}

enum cf_status
jsonw_end_object(struct jsonw *w)
{
    return end_container(w, LEVEL_OBJECT, "}");
}

enum cf_status
jsonw_begin_array(struct jsonw *w)
{
    return begin_container(w, 0, "[");
}

enum cf_status
jsonw_end_array(struct jsonw *w)
{
    return end_container(w, 0, "]");
}

/*
 * Length of the well-formed UTF-8 sequence at s (n >= 1, s[0] >= 0x80), or
 * 0 with *skip set to the length of the maximal ill-formed subpart to
 * replace (Unicode 15, section 3.9, Table 3-7 for the second-byte ranges).
 */
static size_t
utf8_sequence(const unsigned char *s, size_t n, size_t *skip)
{
    unsigned char c = s[0], lo = 0x80, hi = 0xBF;
    size_t len, i;

    if (c >= 0xC2 && c <= 0xDF) {
        len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80; /* no overlongs */
        hi = c == 0xED ? 0x9F : 0xBF; /* no surrogates */
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        lo = c == 0xF0 ? 0x90 : 0x80; /* no overlongs */
        hi = c == 0xF4 ? 0x8F : 0xBF; /* nothing past U+10FFFF */
    } else {
        *skip = 1; /* continuation byte, C0, C1 or F5..FF */
        return 0;
    }
    for (i = 1; i < len && i < n; i++) {
        if (s[i] < lo || s[i] > hi)
            break;
        lo = 0x80;
        hi = 0xBF;
    }
    if (i == len)
        return len;
    *skip = i;
    return 0;
}

/* The escape for byte c < 0x80 that needs one, into e; returns length. */
static size_t
escape_ascii(unsigned char c, char e[6])
{
    static const char hex[] = "0123456789abcdef";
    static const char short_form[32] = {
        ['\b'] = 'b', ['\f'] = 'f', ['\n'] = 'n', ['\r'] = 'r', ['\t'] = 't',
    };

    e[0] = '\\';
    if (c == '"' || c == '\\') {
        e[1] = (char)c;
        return 2;
    }
    if (short_form[c]) {
        e[1] = short_form[c];
        return 2;
    }
    memcpy(e + 1, "u00", 3);
    e[4] = hex[c >> 4];
    e[5] = hex[c & 15];
    return 6;
}

/* Writes s[0..n) as a quoted, escaped JSON string (see jsonw_string_n). */
static enum cf_status
write_string(struct jsonw *w, const unsigned char *s, size_t n)
{
    size_t i = 0, start = 0, skip = 0;
    enum cf_status st = append(w, "\"", 1);
    char e[6];

    while (st == CF_OK && i < n) {
        unsigned char c = s[i];
        size_t k;

        if (c >= 0x20 && c < 0x80 && c != '"' && c != '\\') {
            i++;
            continue;
        }
        if (c >= 0x80) {
            k = utf8_sequence(s + i, n - i, &skip);
            if (k) {
                i += k; /* valid: stays in the copied run */
                continue;
            }
        }
        st = append(w, (const char *)s + start, i - start);
        if (st != CF_OK)
            break;
        if (c < 0x80) {
            st = append(w, e, escape_ascii(c, e));
            i++;
        } else {
            st = append(w, "\xEF\xBF\xBD", 3); /* U+FFFD */
            i += skip;
        }
        start = i;
    }
    if (st == CF_OK)
        st = append(w, (const char *)s + start, i - start);
    if (st == CF_OK)
        st = append(w, "\"", 1);
    return st;
}

enum cf_status
jsonw_key(struct jsonw *w, const char *key)
{
    unsigned char *lv;
    enum cf_status st;

    if (w->err.code != CF_OK)
        return w->err.code;
    if (!key)
        return CF_ERROR(&w->err, CF_EINVAL, "NULL object key");
    if (w->depth == 0 || !(w->level[w->depth - 1] & LEVEL_OBJECT))
        return CF_ERROR(&w->err, CF_EINVAL, "key \"%.40s\" outside an object",
                        key);
    if (w->after_key)
        return CF_ERROR(&w->err, CF_EINVAL,
                        "key \"%.40s\" where a value is due", key);
    lv = &w->level[w->depth - 1];
    if (*lv & LEVEL_ITEMS) {
        st = append(w, ",", 1);
        if (st != CF_OK)
            return st;
    }
    *lv |= LEVEL_ITEMS;
    st = write_string(w, (const unsigned char *)key, strlen(key));
    if (st == CF_OK)
        st = append(w, ":", 1);
    w->after_key = true;
    return st;
}

enum cf_status
jsonw_string_n(struct jsonw *w, const char *s, size_t n)
{
    enum cf_status st;

    if (w->err.code != CF_OK)
        return w->err.code;
    if (!s && n)
        return CF_ERROR(&w->err, CF_EINVAL, "NULL string value");
    st = begin_value(w);
    if (st != CF_OK)
        return st;
    return write_string(w, (const unsigned char *)(s ? s : ""), n);
}

enum cf_status
jsonw_string(struct jsonw *w, const char *s)
{
    if (w->err.code == CF_OK && !s)
        return CF_ERROR(&w->err, CF_EINVAL, "NULL string value");
    return jsonw_string_n(w, s, s ? strlen(s) : 0);
}

static enum cf_status
write_number(struct jsonw *w, double v, bool or_null)
{
    enum cf_status st = begin_value(w);
    size_t n;

    if (st != CF_OK)
        return st;
    st = reserve_number(w);
    if (st != CF_OK)
        return st;
    n = numfmt_double(v, w->buf + w->len);
    if (n == 0) {
        if (!or_null)
            return CF_ERROR(&w->err, CF_EINVAL,
                            "number is not finite (JSON has no NaN or "
                            "infinity)");
        memcpy(w->buf + w->len, "null", 4);
        n = 4;
    }
    return commit(w, n);
}

enum cf_status
jsonw_number(struct jsonw *w, double v)
{
    return write_number(w, v, false);
}

enum cf_status
jsonw_number_or_null(struct jsonw *w, double v)
{
    return write_number(w, v, true);
}

enum cf_status
jsonw_int(struct jsonw *w, long long v)
{
    char d[24];
    size_t i = sizeof d;
    /* negate in unsigned arithmetic, so LLONG_MIN works */
    unsigned long long u =
        v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
    enum cf_status st = begin_value(w);

    if (st != CF_OK)
        return st;
    do {
        d[--i] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        d[--i] = '-';
    return append(w, d + i, sizeof d - i);
}

enum cf_status
jsonw_bool(struct jsonw *w, bool v)
{
    enum cf_status st = begin_value(w);

    if (st != CF_OK)
        return st;
    return v ? append(w, "true", 4) : append(w, "false", 5);
}

enum cf_status
jsonw_null(struct jsonw *w)
{
    enum cf_status st = begin_value(w);

    if (st != CF_OK)
        return st;
    return append(w, "null", 4);
}

/* The hot path: a comma is stored unconditionally and kept from the second
 * element on, so the loop body has no branch on the position. */
static enum cf_status
write_doubles(struct jsonw *w, const double *v, size_t n, bool or_null)
{
    enum cf_status st;

    if (w->err.code != CF_OK)
        return w->err.code;
    if (!v && n)
        return CF_ERROR(&w->err, CF_EINVAL, "NULL array of %zu numbers", n);
    st = begin_value(w);
    if (st == CF_OK)
        st = append(w, "[", 1);
    for (size_t i = 0; i < n && st == CF_OK; i++) {
        char *p;
        size_t comma = i > 0, k;

        if (w->cap - w->len < JSONW_SLACK - 1) {
            st = grow(w, w->len + JSONW_SLACK - 1);
            if (st != CF_OK)
                break;
        }
        p = w->buf + w->len;
        p[0] = ',';
        k = numfmt_double(v[i], p + comma);
        if (k == 0) {
            if (!or_null)
                return CF_ERROR(&w->err, CF_EINVAL,
                                "number [%zu] is not finite (JSON has no NaN "
                                "or infinity)",
                                i);
            memcpy(p + comma, "null", 4);
            k = 4;
        }
        st = commit(w, comma + k);
    }
    if (st == CF_OK)
        st = append(w, "]", 1);
    return st;
}

enum cf_status
jsonw_doubles(struct jsonw *w, const double *v, size_t n)
{
    return write_doubles(w, v, n, false);
}

enum cf_status
jsonw_doubles_or_null(struct jsonw *w, const double *v, size_t n)
{
    return write_doubles(w, v, n, true);
}

enum cf_status
jsonw_take(struct jsonw *w, char **out, size_t *out_len, struct cf_error *err)
{
    enum cf_status st;

    if (out)
        *out = NULL;
    if (out_len)
        *out_len = 0;
    if (!w || !out)
        return CF_ERROR(err, CF_EINVAL, "jsonw_take: NULL argument");
    if (w->err.code == CF_OK && (!w->top_done || w->depth || w->after_key))
        CF_ERROR(&w->err, CF_EINVAL, "incomplete JSON document (%s)",
                 !w->top_done   ? "no value written"
                 : w->after_key ? "key without a value"
                                : "open array or object");
    st = w->err.code;
    if (st != CF_OK) {
        if (err)
            *err = w->err;
        jsonw_clear(w);
        return st;
    }
    w->buf[w->len] = '\0'; /* cap >= len + 1 is kept by every write */
    *out = w->buf;
    if (out_len)
        *out_len = w->len;
    w->buf = NULL;
    jsonw_clear(w);
    cf_error_init(err);
    return CF_OK;
}
