/*
 * airfoil_io.c - reader and writer for airfoil coordinate files.
 *
 * Reading is two steps: collect() walks the lines once, keeping the title
 * and every "x y" pair with its line number, then build() decides the layout
 * and splits the pairs into two LE -> TE spans that are copied out. Values
 * are never transformed, so they stay bit-identical to strtod of the text.
 * Reentrant: all state lives on the stack or in the caller's structs.
 */
#include "api/airfoil_io.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "api/numfmt.h"

/* Most pairs kept before the split: two full surfaces plus a counts line. */
#define RAW_MAX_PAIRS (2 * AIRFOIL_IO_MAX_POINTS + 2)
/* Longest token read as a number; longer ones are text. */
#define TOKEN_MAX 256
/* Characters of a line quoted in an error message. */
#define QUOTE_MAX 40
/* Size of a quote buffer: QUOTE_MAX characters, "..." and the NUL. */
#define QUOTE_SIZE (QUOTE_MAX + 4)
/* Longest "%.*f" output: sign, 309 digits of DBL_MAX, '.', decimals, NUL. */
#define NUMBER_BUFSIZE (312 + AIRFOIL_IO_MAX_DECIMALS + NUMFMT_BUFSIZE)

/* One "x y" pair of the file. */
struct raw_pt {
    double x;    /* first number */
    double y;    /* second number */
    size_t line; /* 1-based line number */
};

/* The pairs of a file in file order, before the split. */
struct raw_points {
    struct raw_pt *pt; /* the pairs */
    size_t n;          /* pairs stored */
    size_t cap;        /* pairs allocated */
};

/* One input line without its terminator, later trimmed of blanks. */
struct text_line {
    const char *s; /* first byte (points into the caller's buffer) */
    size_t n;      /* number of bytes */
    size_t no;     /* 1-based line number */
};

/* The reader: line splitter over a buffer that need not be NUL-terminated,
 * and what collect() found. */
struct parse_ctx {
    const char *buf;          /* the input */
    size_t len;               /* its length */
    size_t pos;               /* start of the next line */
    struct raw_points pts;    /* the pairs */
    struct text_line title;   /* first text line before the pairs (n 0: none) */
    struct text_line comment; /* first `#` line before the pairs, '#' cut */
    size_t last_line;         /* number of the line last read */
};

/* A surface as a run of raw points: indices first .. first + n - 1, read
 * backwards (the LE is at the high index) when reversed. */
struct span {
    size_t first;  /* lowest raw index of the run */
    size_t n;      /* number of points */
    bool reversed; /* true when LE -> TE runs towards lower indices */
};

/* How one whitespace-separated token reads as a number. */
enum num_kind {
    NUM_OK,          /* a finite decimal number */
    NUM_TEXT,        /* not consumed whole by strtod: text */
    NUM_NONFINITE,   /* NaN, Inf or overflow (1e999) */
    NUM_NOT_DECIMAL, /* hexadecimal and other strtod extensions */
};

/* The token structure of one line. */
struct line_scan {
    double v[2];              /* the first two numbers (when valid) */
    size_t ntok;              /* number of tokens */
    size_t nnum;              /* tokens strtod reads whole (any kind) */
    enum num_kind bad;        /* first non-OK kind among those, or NUM_OK */
    char bad_tok[QUOTE_SIZE]; /* that token, quoted */
};

static bool
is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

static bool
is_space_or_ctl(char c)
{
    return (unsigned char)c <= 0x20 || c == 0x7f;
}

static void
trim(struct text_line *ln)
{
    while (ln->n > 0 && is_blank(ln->s[0])) {
        ln->s++;
        ln->n--;
    }
    while (ln->n > 0 && is_blank(ln->s[ln->n - 1]))
        ln->n--;
}

/* Copies at most QUOTE_MAX bytes of s into dst (QUOTE_SIZE bytes) for an
 * error message, with non-printable bytes as '?' and "..." when cut. */
static void
quote(char *dst, const char *s, size_t n)
{
    size_t i, k = n < QUOTE_MAX ? n : QUOTE_MAX;

    for (i = 0; i < k; i++) {
        unsigned char c = (unsigned char)s[i];
        dst[i] = (c < 0x20 || c >= 0x7f) ? '?' : s[i];
    }
    if (k < n) {
        memcpy(dst + k, "...", 3);
        k += 3;
    }
    dst[k] = '\0';
}

/* Returns the next line; false at the end of the input. LF, CRLF, a run of
 * CRs followed by LF (CR CR LF), and a lone CR each end one line. */
static bool
reader_next(struct parse_ctx *r, struct text_line *ln)
{
    size_t i = r->pos, j;

    if (r->pos >= r->len)
        return false;
    while (i < r->len && r->buf[i] != '\n' && r->buf[i] != '\r')
        i++;
    ln->s = r->buf + r->pos;
    ln->n = i - r->pos;
    ln->no = ++r->last_line;
    if (i < r->len && r->buf[i] == '\r') {
        for (j = i; j < r->len && r->buf[j] == '\r'; j++)
            ;
        if (j < r->len && r->buf[j] == '\n')
            i = j;
    }
    r->pos = i < r->len ? i + 1 : i;
    return true;
}

/* Reads one token with strtod (C locale: setlocale is never called); the
 * token must be consumed whole. */
static enum num_kind
read_number(const char *s, size_t n, double *v)
{
    char tok[TOKEN_MAX + 1];
    char *end;
    double d;

    if (n > TOKEN_MAX)
        return NUM_TEXT;
    memcpy(tok, s, n);
    tok[n] = '\0';
    d = strtod(tok, &end);
    if (end == tok || end != tok + n)
        return NUM_TEXT;
    if (!isfinite(d))
        return NUM_NONFINITE;
    if (strspn(tok, "0123456789+-.eE") != n)
        return NUM_NOT_DECIMAL;
    *v = d;
    return NUM_OK;
}

/* Splits a trimmed line into tokens and reads each as a number. */
static void
scan_line(const char *s, size_t n, struct line_scan *sc)
{
    size_t i = 0, start;
    double v = 0.0;
    enum num_kind kind;

    memset(sc, 0, sizeof *sc);
    while (i < n) {
        while (i < n && is_blank(s[i]))
            i++;
        if (i == n)
            break;
        for (start = i; i < n && !is_blank(s[i]); i++)
            ;
        kind = read_number(s + start, i - start, &v);
        sc->ntok++;
        if (kind == NUM_TEXT)
            continue;
        sc->nnum++;
        if (kind != NUM_OK && sc->bad == NUM_OK) {
            sc->bad = kind;
            quote(sc->bad_tok, s + start, i - start);
        }
        if (kind == NUM_OK && sc->nnum <= 2 && sc->nnum == sc->ntok)
            sc->v[sc->nnum - 1] = v;
    }
}

static enum cf_status
raw_push(struct raw_points *p, const double v[2], size_t line,
         struct cf_error *err)
{
    size_t cap;
    struct raw_pt *np;

    if (p->n == RAW_MAX_PAIRS)
        return CF_ERROR(err, CF_ELIMIT, "line %zu: more than %zu x y pairs",
                        line, (size_t)RAW_MAX_PAIRS);
    if (p->n == p->cap) {
        cap = p->cap ? 2 * p->cap : 256;
        cap = cap > RAW_MAX_PAIRS ? RAW_MAX_PAIRS : cap;
        np = realloc(p->pt, cap * sizeof *np);
        if (!np)
            return CF_ERROR(err, CF_ENOMEM, "line %zu: out of memory", line);
        p->pt = np;
        p->cap = cap;
    }
    p->pt[p->n].x = v[0];
    p->pt[p->n].y = v[1];
    p->pt[p->n].line = line;
    p->n++;
    return CF_OK;
}

/* Handles a non-blank, non-comment line: a pair, a title, or an error.
 * Lines made only of numbers must be pairs wherever they are; text is a
 * title before the first pair and an error after it. */
static enum cf_status
handle_line(struct parse_ctx *c, const struct text_line *ln,
            struct cf_error *err)
{
    struct line_scan sc;
    char q[QUOTE_SIZE];

    scan_line(ln->s, ln->n, &sc);
    quote(q, ln->s, ln->n);
    if (sc.nnum == sc.ntok && sc.bad != NUM_OK)
        return CF_ERROR(err, CF_EPARSE, "line %zu: number '%s' is %s", ln->no,
                        sc.bad_tok,
                        sc.bad == NUM_NONFINITE ? "not finite or out of range"
                                                : "not a decimal number");
    if (sc.nnum == sc.ntok && sc.ntok == 2)
        return raw_push(&c->pts, sc.v, ln->no, err);
    if (sc.nnum == sc.ntok)
        return CF_ERROR(err, CF_EPARSE,
                        "line %zu: expected two numbers (x y), found %zu "
                        "number%s: '%s'",
                        ln->no, sc.ntok, sc.ntok == 1 ? "" : "s", q);
    if (c->pts.n > 0)
        return CF_ERROR(err, CF_EPARSE,
                        "line %zu: expected two numbers (x y), found '%s'",
                        ln->no, q);
    if (c->title.n == 0)
        c->title = *ln;
    return CF_OK;
}

/* Walks every line of c->buf, filling c with the title and the pairs. */
static enum cf_status
collect(struct parse_ctx *c, struct cf_error *err)
{
    struct text_line ln;
    enum cf_status st;

    while (reader_next(c, &ln)) {
        trim(&ln);
        if (ln.n == 0)
            continue;
        if (ln.s[0] != '#') {
            st = handle_line(c, &ln, err);
            if (st != CF_OK)
                return st;
        } else if (c->pts.n == 0 && c->comment.n == 0) {
            while (ln.n > 0 && ln.s[0] == '#') {
                ln.s++;
                ln.n--;
            }
            trim(&ln);
            c->comment = ln;
        }
    }
    return CF_OK;
}

static bool
is_count(double v)
{
    return v >= 1.0 && v == floor(v);
}

static void
x_range(const struct raw_points *p, double *xmin, double *xmax)
{
    size_t i;

    *xmin = *xmax = p->pt[0].x;
    for (i = 1; i < p->n; i++) {
        *xmin = p->pt[i].x < *xmin ? p->pt[i].x : *xmin;
        *xmax = p->pt[i].x > *xmax ? p->pt[i].x : *xmax;
    }
}

/* AUTO: Lednicer when the first pair looks like counts, two surfaces when
 * the first point is nearer the smallest x than the largest, else Selig. */
static enum airfoil_io_format
detect_format(const struct raw_points *p)
{
    double xmin, xmax, x0 = p->pt[0].x;

    if (is_count(x0) && is_count(p->pt[0].y))
        return AIRFOIL_IO_LEDNICER;
    x_range(p, &xmin, &xmax);
    return x0 - xmin < xmax - x0 ? AIRFOIL_IO_TWO_SURFACES : AIRFOIL_IO_SELIG;
}

static void
set_span(struct span *s, size_t first, size_t n, bool reversed)
{
    s->first = first;
    s->n = n;
    s->reversed = reversed;
}

/* Selig: the LE is the point of smallest x; among equal x, the one
 * farthest from the midpoint of the first and last (TE) points. Both
 * surfaces share it. */
static void
split_selig(const struct raw_points *p, struct span *up, struct span *lo)
{
    const struct raw_pt *a = &p->pt[0], *b = &p->pt[p->n - 1];
    double mx = 0.5 * (a->x + b->x), my = 0.5 * (a->y + b->y);
    double d, dbest = -1.0;
    size_t i, le = 0;

    for (i = 0; i < p->n; i++) {
        a = &p->pt[i];
        d = (a->x - mx) * (a->x - mx) + (a->y - my) * (a->y - my);
        if (a->x < p->pt[le].x || (a->x == p->pt[le].x && d > dbest)) {
            le = i;
            dbest = d;
        }
    }
    set_span(up, 0, le + 1, true);
    set_span(lo, le, p->n - le, false);
}

static enum cf_status
split_lednicer(const struct raw_points *p, struct span *up, struct span *lo,
               struct cf_error *err)
{
    double cu = p->pt[0].x, cl = p->pt[0].y;
    size_t nu, nl, line = p->pt[0].line;

    if (!is_count(cu) || !is_count(cl))
        return CF_ERROR(err, CF_EPARSE,
                        "line %zu: expected the Lednicer counts line 'NU. "
                        "NL.' (two whole numbers >= 1), found %g %g",
                        line, cu, cl);
    if (cu > (double)AIRFOIL_IO_MAX_POINTS ||
        cl > (double)AIRFOIL_IO_MAX_POINTS)
        return CF_ERROR(err, CF_ELIMIT,
                        "line %zu: Lednicer counts %.0f %.0f exceed the "
                        "limit of %zu points per surface",
                        line, cu, cl, AIRFOIL_IO_MAX_POINTS);
    nu = (size_t)cu;
    nl = (size_t)cl;
    if (nu + nl != p->n - 1)
        return CF_ERROR(err, CF_EPARSE,
                        "line %zu: Lednicer counts %zu + %zu = %zu do not "
                        "match the %zu x y pairs that follow",
                        line, nu, nl, nu + nl, p->n - 1);
    set_span(up, 1, nu, false);
    set_span(lo, 1 + nu, nl, false);
    return CF_OK;
}

/* Two surfaces: the lower surface starts where x drops most, which must be
 * a restart at the LE (nearer the smallest x than the largest). */
static enum cf_status
split_two(const struct raw_points *p, struct span *up, struct span *lo,
          struct cf_error *err)
{
    double xmin, xmax, drop = 0.0;
    size_t i, k = 0;

    for (i = 1; i < p->n; i++) {
        if (p->pt[i - 1].x - p->pt[i].x > drop) {
            drop = p->pt[i - 1].x - p->pt[i].x;
            k = i;
        }
    }
    if (k == 0)
        return CF_ERROR(err, CF_EINVAL,
                        "lines %zu-%zu: two_surfaces: x never decreases, "
                        "so the lower surface does not restart at the LE",
                        p->pt[0].line, p->pt[p->n - 1].line);
    x_range(p, &xmin, &xmax);
    if (p->pt[k].x - xmin >= xmax - p->pt[k].x)
        return CF_ERROR(err, CF_EINVAL,
                        "line %zu: two_surfaces: the lower surface must "
                        "restart at the LE, but x only drops to %g",
                        p->pt[k].line, p->pt[k].x);
    set_span(up, 0, k, false);
    set_span(lo, k, p->n - k, false);
    return CF_OK;
}

static enum cf_status
check_span(const struct raw_points *p, const struct span *s, const char *which,
           struct cf_error *err)
{
    size_t a = p->pt[s->first].line, b = p->pt[s->first + s->n - 1].line;

    if (s->n < AIRFOIL_IO_MIN_POINTS)
        return CF_ERROR(err, CF_EINVAL,
                        "lines %zu-%zu: %s surface has %zu point%s, at least "
                        "%zu needed",
                        a, b, which, s->n, s->n == 1 ? "" : "s",
                        AIRFOIL_IO_MIN_POINTS);
    if (s->n > AIRFOIL_IO_MAX_POINTS)
        return CF_ERROR(err, CF_ELIMIT,
                        "lines %zu-%zu: %s surface has %zu points, limit %zu",
                        a, b, which, s->n, AIRFOIL_IO_MAX_POINTS);
    return CF_OK;
}

static enum cf_status
fill_surface(struct airfoil_io_surface *out, const struct raw_points *p,
             const struct span *s, struct cf_error *err)
{
    const struct raw_pt *q;
    size_t i;

    out->x = malloc(s->n * sizeof *out->x);
    out->y = malloc(s->n * sizeof *out->y);
    out->line = malloc(s->n * sizeof *out->line);
    if (!out->x || !out->y || !out->line)
        return CF_ERROR(err, CF_ENOMEM, "out of memory for %zu points", s->n);
    for (i = 0; i < s->n; i++) {
        q = &p->pt[s->reversed ? s->first + s->n - 1 - i : s->first + i];
        out->x[i] = q->x;
        out->y[i] = q->y;
        out->line[i] = q->line;
    }
    out->n = s->n;
    return CF_OK;
}

/* Copies the title (or else the header comment) into a fresh string, with
 * control characters as spaces. */
static enum cf_status
fill_name(char **name, const struct parse_ctx *c, struct cf_error *err)
{
    const struct text_line *t = c->title.n ? &c->title : &c->comment;
    size_t i;

    *name = malloc(t->n + 1);
    if (!*name)
        return CF_ERROR(err, CF_ENOMEM, "out of memory for the name");
    for (i = 0; i < t->n; i++)
        (*name)[i] = is_space_or_ctl(t->s[i]) ? ' ' : t->s[i];
    (*name)[t->n] = '\0';
    return CF_OK;
}

/* Decides the layout, splits, checks the surfaces and fills out. */
static enum cf_status
build(const struct parse_ctx *c, enum airfoil_io_format fmt,
      struct airfoil_io_data *out, struct cf_error *err)
{
    const struct raw_points *p = &c->pts;
    struct span up, lo;
    enum cf_status st = CF_OK;

    if (p->n == 0 && c->last_line == 0)
        return CF_ERROR(err, CF_EPARSE,
                        "empty input: no x y coordinate pairs found");
    if (p->n == 0)
        return CF_ERROR(err, CF_EPARSE,
                        "line %zu: end of input, no x y coordinate pairs "
                        "found",
                        c->last_line);
    if (fmt == AIRFOIL_IO_AUTO)
        fmt = detect_format(p);
    if (fmt == AIRFOIL_IO_SELIG)
        split_selig(p, &up, &lo);
    else if (fmt == AIRFOIL_IO_LEDNICER)
        st = split_lednicer(p, &up, &lo, err);
    else
        st = split_two(p, &up, &lo, err);
    if (st == CF_OK)
        st = check_span(p, &up, "upper", err);
    if (st == CF_OK)
        st = check_span(p, &lo, "lower", err);
    if (st == CF_OK)
        st = fill_name(&out->name, c, err);
    if (st == CF_OK)
        st = fill_surface(&out->upper, p, &up, err);
    if (st == CF_OK)
        st = fill_surface(&out->lower, p, &lo, err);
    out->format = fmt;
    return st;
}

/* POSIX: NULL is all-bits-zero, so memset clears the pointers. */
void
airfoil_io_init(struct airfoil_io_data *af)
{
    if (af)
        memset(af, 0, sizeof *af);
}

void
airfoil_io_clear(struct airfoil_io_data *af)
{
    if (!af)
        return;
    free(af->name);
    free(af->upper.x);
    free(af->upper.y);
    free(af->upper.line);
    free(af->lower.x);
    free(af->lower.y);
    free(af->lower.line);
    airfoil_io_init(af);
}

void
airfoil_io_view_init(struct airfoil_io_view *v,
                     const struct airfoil_io_data *af)
{
    if (!v)
        return;
    memset(v, 0, sizeof *v);
    if (!af)
        return;
    v->name = af->name;
    v->ux = af->upper.x;
    v->uy = af->upper.y;
    v->nu = af->upper.n;
    v->lx = af->lower.x;
    v->ly = af->lower.y;
    v->nl = af->lower.n;
}

enum cf_status
airfoil_io_parse(const char *buf, size_t len, enum airfoil_io_format fmt,
                 struct airfoil_io_data *out, struct cf_error *err)
{
    struct parse_ctx c;
    enum cf_status st;

    if (!out)
        return CF_ERROR(err, CF_EINVAL, "airfoil_io_parse: out is NULL");
    airfoil_io_init(out);
    if (!buf && len > 0)
        return CF_ERROR(err, CF_EINVAL, "airfoil_io_parse: buf is NULL");
    if ((unsigned)fmt > AIRFOIL_IO_TWO_SURFACES)
        return CF_ERROR(err, CF_EINVAL, "airfoil_io_parse: unknown format %d",
                        (int)fmt);
    if (len > AIRFOIL_IO_MAX_BYTES)
        return CF_ERROR(err, CF_ELIMIT, "input is %zu bytes, limit %zu", len,
                        AIRFOIL_IO_MAX_BYTES);
    memset(&c, 0, sizeof c);
    c.buf = buf;
    c.len = len;
    st = collect(&c, err);
    if (st == CF_OK)
        st = build(&c, fmt, out, err);
    if (st == CF_OK && out->upper.n + out->lower.n > AIRFOIL_IO_MAX_POINTS)
        st = CF_ERROR(err, CF_ELIMIT,
                      "the two surfaces have %zu points together (%zu upper, "
                      "%zu lower); the limit is %zu",
                      out->upper.n + out->lower.n, out->upper.n, out->lower.n,
                      AIRFOIL_IO_MAX_POINTS);
    free(c.pts.pt);
    if (st != CF_OK)
        airfoil_io_clear(out);
    return st;
}

/* ---- growable buffer and file reading ------------------------------- */

/* A growable byte string with a hard maximum (curl's dynbuf shape), for
 * reading files and writing text. */
struct wbuf {
    char *p;    /* the text */
    size_t len; /* bytes used, excluding the NUL */
    size_t cap; /* bytes allocated */
    size_t max; /* largest len allowed */
};

/* Makes room for extra more bytes plus the NUL. */
static enum cf_status
wbuf_reserve(struct wbuf *b, size_t extra, struct cf_error *err)
{
    size_t need, cap;
    char *np;

    if (extra > b->max - b->len)
        return CF_ERROR(err, CF_ELIMIT, "output would exceed %zu bytes",
                        b->max);
    need = b->len + extra + 1;
    if (need <= b->cap)
        return CF_OK;
    cap = b->cap ? b->cap : 4096;
    while (cap < need)
        cap = cap > b->max / 2 ? b->max + 1 : 2 * cap;
    np = realloc(b->p, cap);
    if (!np)
        return CF_ERROR(err, CF_ENOMEM, "out of memory for %zu output bytes",
                        cap);
    b->p = np;
    b->cap = cap;
    return CF_OK;
}

static enum cf_status
wbuf_append(struct wbuf *b, const char *s, size_t n, struct cf_error *err)
{
    enum cf_status st = wbuf_reserve(b, n, err);

    if (st != CF_OK)
        return st;
    memcpy(b->p + b->len, s, n);
    b->len += n;
    return CF_OK;
}

/* Reads a whole stream into b (max AIRFOIL_IO_MAX_BYTES + 1, so that one
 * byte too many is seen). */
static enum cf_status
read_stream(FILE *f, const char *path, struct wbuf *b, struct cf_error *err)
{
    size_t chunk, got;
    enum cf_status st;

    do {
        chunk = b->max - b->len < 65536 ? b->max - b->len : 65536;
        if (chunk == 0)
            return CF_ERROR(err, CF_ELIMIT, "file '%s' exceeds %zu bytes", path,
                            AIRFOIL_IO_MAX_BYTES);
        st = wbuf_reserve(b, chunk, err);
        if (st != CF_OK)
            return st;
        got = fread(b->p + b->len, 1, chunk, f);
        b->len += got;
    } while (got > 0);
    if (ferror(f))
        return CF_ERROR(err, CF_EIO, "cannot read '%s' (errno %d)", path,
                        errno);
    return CF_OK;
}

enum cf_status
airfoil_io_load(const char *path, enum airfoil_io_format fmt,
                struct airfoil_io_data *out, struct cf_error *err)
{
    struct wbuf b = {NULL, 0, 0, AIRFOIL_IO_MAX_BYTES + 1};
    FILE *f;
    enum cf_status st;

    airfoil_io_init(out);
    if (!path || !out)
        return CF_ERROR(err, CF_EINVAL, "airfoil_io_load: %s is NULL",
                        path ? "out" : "path");
    f = fopen(path, "rb");
    if (!f)
        return CF_ERROR(err, CF_EIO, "cannot open '%s' (errno %d)", path,
                        errno);
    st = read_stream(f, path, &b, err);
    fclose(f);
    if (st == CF_OK)
        st = airfoil_io_parse(b.p, b.len, fmt, out, err);
    free(b.p);
    return st;
}

/* ---- writer ---------------------------------------------------------- */

/* Appends v: shortest round-trip form when decimals < 0, else "%.*f" (C
 * locale: setlocale is never called). */
static enum cf_status
wbuf_number(struct wbuf *b, double v, int decimals, struct cf_error *err)
{
    char tmp[NUMBER_BUFSIZE];
    int w;

    if (decimals < 0)
        w = (int)numfmt_double(v, tmp);
    else
        w = snprintf(tmp, sizeof tmp, "%.*f", decimals, v);
    if (w <= 0 || (size_t)w >= sizeof tmp)
        return CF_ERROR(err, CF_EINTERNAL, "cannot format %g", v);
    return wbuf_append(b, tmp, (size_t)w, err);
}

static enum cf_status
wbuf_point(struct wbuf *b, double x, double y, int decimals,
           struct cf_error *err)
{
    enum cf_status st = wbuf_number(b, x, decimals, err);

    if (st == CF_OK)
        st = wbuf_append(b, " ", 1, err);
    if (st == CF_OK)
        st = wbuf_number(b, y, decimals, err);
    if (st == CF_OK)
        st = wbuf_append(b, "\n", 1, err);
    return st;
}

/* Writes the title line: trimmed, control characters as spaces, and as a
 * "# " comment when it would otherwise read back as numbers. */
static enum cf_status
write_title(struct wbuf *b, const char *name, struct cf_error *err)
{
    const char *s = name ? name : "";
    size_t i, n = strlen(s), start = b->len;
    struct line_scan sc;
    enum cf_status st;

    while (n > 0 && is_space_or_ctl(s[0])) {
        s++;
        n--;
    }
    while (n > 0 && is_space_or_ctl(s[n - 1]))
        n--;
    if (n == 0)
        return CF_OK;
    st = wbuf_reserve(b, n + 3, err);
    if (st != CF_OK)
        return st;
    for (i = 0; i < n; i++)
        b->p[b->len++] = is_space_or_ctl(s[i]) ? ' ' : s[i];
    scan_line(b->p + start, n, &sc);
    if (sc.nnum == sc.ntok) {
        memmove(b->p + start + 2, b->p + start, n);
        memcpy(b->p + start, "# ", 2);
        b->len += 2;
    }
    return wbuf_append(b, "\n", 1, err);
}

static enum cf_status
check_values(const double *x, const double *y, size_t n, const char *which,
             struct cf_error *err)
{
    size_t i;

    if (n == 0 || !x || !y)
        return CF_ERROR(err, CF_EINVAL, "%s surface: %s", which,
                        n == 0 ? "no points" : "NULL coordinate array");
    for (i = 0; i < n; i++)
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface point %zu (1-based from the LE): %s "
                            "is not finite",
                            which, i + 1, isfinite(x[i]) ? "y" : "x");
    return CF_OK;
}

static enum cf_status
check_write_args(const struct airfoil_io_view *v, enum airfoil_io_format fmt,
                 int decimals, char **out, struct cf_error *err)
{
    enum cf_status st;

    if (!v || !out)
        return CF_ERROR(err, CF_EINVAL, "airfoil_io_write: %s is NULL",
                        v ? "out" : "v");
    if (fmt == AIRFOIL_IO_AUTO || (unsigned)fmt > AIRFOIL_IO_TWO_SURFACES)
        return CF_ERROR(err, CF_EINVAL,
                        "airfoil_io_write: cannot write format '%s'",
                        airfoil_io_format_str(fmt));
    if (decimals > AIRFOIL_IO_MAX_DECIMALS)
        return CF_ERROR(err, CF_EINVAL,
                        "airfoil_io_write: decimals %d exceeds %d", decimals,
                        AIRFOIL_IO_MAX_DECIMALS);
    st = check_values(v->ux, v->uy, v->nu, "upper", err);
    if (st == CF_OK)
        st = check_values(v->lx, v->ly, v->nl, "lower", err);
    return st;
}

/* Writes the counts line (Lednicer only) and the points of v in fmt. A
 * Selig contour holds the LE once when both surfaces start with the same
 * (bit-identical) point, so reading it back splits there again. */
static enum cf_status
write_body(struct wbuf *b, const struct airfoil_io_view *v,
           enum airfoil_io_format fmt, int decimals, struct cf_error *err)
{
    char counts[64];
    size_t i, skip;
    enum cf_status st = CF_OK;

    if (fmt == AIRFOIL_IO_SELIG) {
        for (i = v->nu; i-- > 0 && st == CF_OK;)
            st = wbuf_point(b, v->ux[i], v->uy[i], decimals, err);
        skip = memcmp(&v->ux[0], &v->lx[0], sizeof(double)) == 0 &&
               memcmp(&v->uy[0], &v->ly[0], sizeof(double)) == 0;
        for (i = skip; i < v->nl && st == CF_OK; i++)
            st = wbuf_point(b, v->lx[i], v->ly[i], decimals, err);
        return st;
    }
    if (fmt == AIRFOIL_IO_LEDNICER) {
        snprintf(counts, sizeof counts, "%zu. %zu.\n\n", v->nu, v->nl);
        st = wbuf_append(b, counts, strlen(counts), err);
    }
    for (i = 0; i < v->nu && st == CF_OK; i++)
        st = wbuf_point(b, v->ux[i], v->uy[i], decimals, err);
    if (st == CF_OK)
        st = wbuf_append(b, "\n", 1, err);
    for (i = 0; i < v->nl && st == CF_OK; i++)
        st = wbuf_point(b, v->lx[i], v->ly[i], decimals, err);
    return st;
}

enum cf_status
airfoil_io_write(const struct airfoil_io_view *v, enum airfoil_io_format fmt,
                 int decimals, size_t max_bytes, char **out, size_t *out_len,
                 struct cf_error *err)
{
    struct wbuf b = {NULL, 0, 0, max_bytes ? max_bytes : AIRFOIL_IO_MAX_BYTES};
    enum cf_status st;

    b.max = b.max > (size_t)-1 / 4 ? (size_t)-1 / 4 : b.max;
    if (out)
        *out = NULL;
    if (out_len)
        *out_len = 0;
    st = check_write_args(v, fmt, decimals, out, err);
    if (st == CF_OK)
        st = wbuf_reserve(&b, 0, err);
    if (st == CF_OK)
        st = write_title(&b, v->name, err);
    if (st == CF_OK)
        st = write_body(&b, v, fmt, decimals, err);
    if (st != CF_OK) {
        free(b.p);
        return st;
    }
    b.p[b.len] = '\0';
    *out = b.p;
    if (out_len)
        *out_len = b.len;
    return CF_OK;
}

/* ---- format names ---------------------------------------------------- */

static const char *const format_names[] = {
    [AIRFOIL_IO_AUTO] = "auto",
    [AIRFOIL_IO_SELIG] = "selig",
    [AIRFOIL_IO_LEDNICER] = "lednicer",
    [AIRFOIL_IO_TWO_SURFACES] = "two_surfaces",
};

#define FORMAT_COUNT (sizeof format_names / sizeof format_names[0])

const char *
airfoil_io_format_str(enum airfoil_io_format fmt)
{
    return (unsigned)fmt < FORMAT_COUNT ? format_names[fmt] : "unknown";
}

/* strcasecmp is ASCII-only here: the program stays in the C locale. */
enum cf_status
airfoil_io_format_from_str(const char *name, enum airfoil_io_format *out,
                           struct cf_error *err)
{
    char q[QUOTE_SIZE];
    size_t i;

    if (out)
        *out = AIRFOIL_IO_AUTO;
    if (!name || !out)
        return CF_ERROR(err, CF_EINVAL,
                        "airfoil_io_format_from_str: %s is NULL",
                        name ? "out" : "name");
    for (i = 0; i < FORMAT_COUNT; i++) {
        if (strcasecmp(name, format_names[i]) == 0) {
            *out = (enum airfoil_io_format)i;
            return CF_OK;
        }
    }
    quote(q, name, strlen(name));
    return CF_ERROR(err, CF_EINVAL,
                    "unknown airfoil format '%s' (expected auto, selig, "
                    "lednicer or two_surfaces)",
                    q);
}
