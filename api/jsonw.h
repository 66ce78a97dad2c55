/*
 * jsonw.h - streaming writer of compact JSON text into a growable buffer
 * with a hard maximum size.
 *
 * Errors are sticky (as in curl's dynbuf): the first failure is recorded in
 * the writer, every later call is a no-op returning that code, and
 * jsonw_take reports it. Callers may therefore ignore the return values of
 * the write calls and check once at the end. Commas and colons are written
 * automatically; the structure is checked (keys only in objects, one value
 * per key, matching ends, one top-level value). Numbers are written by
 * numfmt_double (shortest round trip, C locale). A writer is used by one
 * thread at a time; no global state.
 */
#ifndef CFACS_API_JSONW_H
#define CFACS_API_JSONW_H

#include "core/airfoil.h"
#include "core/status.h"

#include <stdbool.h>
#include <stddef.h>

/* Deepest nesting of arrays and objects a writer accepts. */
#define JSONW_MAX_DEPTH 64
/* Largest max_bytes jsonw_init accepts (1 GiB); 0 selects the default. */
#define JSONW_MAX_BYTES ((size_t)1 << 30)
/* max_bytes used when jsonw_init is given 0 (16 MiB). */
#define JSONW_DEFAULT_MAX_BYTES ((size_t)16 << 20)

/* A writer. Caller-owned: jsonw_init, write calls, then jsonw_take (or
 * jsonw_clear to discard). Members are private to jsonw.c. */
struct jsonw {
    char *buf;                 /* text so far, not NUL-terminated; owned */
    size_t len;                /* bytes of text in buf, always <= max */
    size_t cap;                /* bytes allocated for buf */
    size_t max;                /* hard maximum text length in bytes */
    struct cf_allocator alloc; /* where buf comes from */
    bool std_alloc;            /* alloc is malloc/free: grow by realloc */
    int depth;                 /* open containers, 0..JSONW_MAX_DEPTH */
    bool after_key;            /* a key was written, its value is due */
    bool top_done;             /* the top-level value has been started */
    /* per open container (index depth - 1): bit 0 object, bit 1 has items */
    unsigned char level[JSONW_MAX_DEPTH];
    struct cf_error err; /* sticky error; err.code CF_OK until then */
};

/* Prepares w for writing with buf from malloc. max_bytes is the hard limit
 * on the text length (excluding the terminating NUL); 0 means
 * JSONW_DEFAULT_MAX_BYTES. A max_bytes above JSONW_MAX_BYTES puts w in the
 * failed state (CF_EINVAL). No allocation until the first write. */
void jsonw_init(struct jsonw *w, size_t max_bytes);

/* As jsonw_init, with the buffer taken from the allocator a (copied; NULL
 * means malloc/free). The text from jsonw_take is then freed with
 * a->release. */
void jsonw_init_with(struct jsonw *w, size_t max_bytes,
                     const struct cf_allocator *a);

/* Frees what w owns and resets it, error included, to the state jsonw_init
 * left it in (same limit and allocator). NULL is a no-op. */
void jsonw_clear(struct jsonw *w);

/* The sticky status: CF_OK, or the first failure. */
enum cf_status jsonw_status(const struct jsonw *w);

/* Whether w has recorded a failure. */
bool jsonw_is_failed(const struct jsonw *w);

/*
 * Write calls (w must not be NULL). Each returns CF_OK or the sticky error:
 *   CF_ELIMIT  the text would exceed max_bytes, or nesting JSONW_MAX_DEPTH;
 *   CF_ENOMEM  growing the buffer failed;
 *   CF_EINVAL  misuse (a value where a key is due, a key outside an
 *              object, an end that does not match, a second top-level
 *              value, a NULL string, a non-finite number).
 * Buffer growth is amortized O(1) per byte.
 */
enum cf_status jsonw_begin_object(struct jsonw *w);
enum cf_status jsonw_end_object(struct jsonw *w);
enum cf_status jsonw_begin_array(struct jsonw *w);
enum cf_status jsonw_end_array(struct jsonw *w);

/* Writes an object key (NUL-terminated, escaped as jsonw_string_n does);
 * the next call must write its value. */
enum cf_status jsonw_key(struct jsonw *w, const char *key);

/* Writes a NUL-terminated string value; see jsonw_string_n. */
enum cf_status jsonw_string(struct jsonw *w, const char *s);

/* Writes the n bytes at s (borrowed; may hold NUL bytes) as a JSON string.
 * '"' and '\\' are backslash-escaped; control characters U+0000..U+001F
 * become \b \f \n \r \t or \u00XX; everything else is copied. The input is
 * read as UTF-8: each maximal ill-formed subsequence (stray continuation
 * byte, truncated sequence, overlong form, surrogate, beyond U+10FFFF) is
 * replaced by one U+FFFD, as Unicode 15 section 3.9 recommends, so the
 * output is always valid UTF-8. */
enum cf_status jsonw_string_n(struct jsonw *w, const char *s, size_t n);

/* Writes v in the shortest round-trip form (numfmt.h). CF_EINVAL for NaN
 * and infinities. */
enum cf_status jsonw_number(struct jsonw *w, double v);

/* As jsonw_number, but writes null for NaN and infinities. */
enum cf_status jsonw_number_or_null(struct jsonw *w, double v);

/* Writes an integer in plain decimal. */
enum cf_status jsonw_int(struct jsonw *w, long long v);

enum cf_status jsonw_bool(struct jsonw *w, bool v);
enum cf_status jsonw_null(struct jsonw *w);

/* Writes the array [v[0],...,v[n-1]] (v borrowed; may be NULL when n is
 * 0). The hot path: one numfmt_double call per number formatting straight
 * into the buffer. CF_EINVAL (naming the index) if any v[i] is not finite.
 * O(n). */
enum cf_status jsonw_doubles(struct jsonw *w, const double *v, size_t n);

/* As jsonw_doubles, writing null for NaN and infinities. */
enum cf_status jsonw_doubles_or_null(struct jsonw *w, const double *v,
                                     size_t n);

/* Hands over the finished text: one complete top-level value, all
 * containers closed.
 * @param[out] out  the NUL-terminated text, allocated by w's allocator
 *             (free() by default); NULL on failure
 * @param[out] out_len  its length excluding the NUL; 0 on failure; may be
 *             NULL
 * @param[out] err  optional; the sticky error's code and message
 * @return CF_OK; the sticky error; CF_EINVAL when the document is
 *         incomplete (nothing written, an open container or a pending key).
 * On success and on failure w is left empty as by jsonw_clear (the text,
 * if any, belongs to the caller), so it can be reused. */
enum cf_status jsonw_take(struct jsonw *w, char **out, size_t *out_len,
                          struct cf_error *err) CF_WARN_UNUSED;

#endif /* CFACS_API_JSONW_H */
