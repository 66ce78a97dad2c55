/*
 * test_airfoil_io.c - tests of the airfoil coordinate-file reader/writer.
 *
 * Every shipped file must load (auto and explicit format) with the point
 * counts the MANIFEST states, round-trip bit-identically through the
 * writer, and survive line-end and whitespace variants; a table of
 * malformed inputs checks each error code and message. Run from the repo
 * root (files are opened as tests/data/airfoils/NAME).
 */
#include <dirent.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/airfoil_io.h"
#include "tests/check.h"

#define DATA_DIR "tests/data/airfoils/"

/* One shipped file and the facts its MANIFEST row states. */
struct expect {
    const char *file;           /* name under DATA_DIR */
    enum airfoil_io_format fmt; /* layout (from the format column) */
    size_t nu;                  /* upper points, `pts (U/L)` column */
    size_t nl;                  /* lower points, `pts (U/L)` column */
};

/* From MANIFEST.md, `format` and `pts (U/L)` (the manifest's facts). */
static const struct expect files[] = {
    {"whitcomb.dat", AIRFOIL_IO_SELIG, 37, 37},
    {"sc20410.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20412.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20414.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20610.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20612.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20710.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20712.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc20714.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"sc21010.dat", AIRFOIL_IO_SELIG, 103, 103},
    {"nasasc2-0714.dat", AIRFOIL_IO_SELIG, 48, 50},
    {"nlr7301.dat", AIRFOIL_IO_SELIG, 40, 40},
    {"rcsc2.dat", AIRFOIL_IO_SELIG, 37, 36},
    {"cast10-2.dat", AIRFOIL_IO_SELIG, 29, 29},
    {"se2a_root.dat", AIRFOIL_IO_SELIG, 122, 105},
    {"rae2822.dat", AIRFOIL_IO_SELIG, 65, 65},
    {"rae2822_afsmo_sm.dat", AIRFOIL_IO_SELIG, 80, 81},
    {"prefoil_rae2822.dat", AIRFOIL_IO_SELIG, 61, 61},
    {"n0012.dat", AIRFOIL_IO_SELIG, 66, 66},
    {"prefoil_naca0012.dat", AIRFOIL_IO_TWO_SURFACES, 66, 66},
    {"naca64a010.dat", AIRFOIL_IO_SELIG, 56, 56},
    {"naca0006.dat", AIRFOIL_IO_SELIG, 18, 18},
    {"naca63412_lednicer.dat", AIRFOIL_IO_LEDNICER, 26, 26},
    {"b737a_lednicer.dat", AIRFOIL_IO_LEDNICER, 23, 23},
    {"clarky_lednicer.dat", AIRFOIL_IO_LEDNICER, 61, 61},
    {"du84132v.dat", AIRFOIL_IO_SELIG, 49, 49},
    {"fx77w343.dat", AIRFOIL_IO_SELIG, 48, 48},
    {"s1223.dat", AIRFOIL_IO_SELIG, 157, 144},
    {"rae2822_grid.dat", AIRFOIL_IO_SELIG, 109, 85},
    {"rae2822_cmesh_grid.dat", AIRFOIL_IO_SELIG, 129, 129},
    {"naca0012_inv_grid.dat", AIRFOIL_IO_SELIG, 101, 101},
    {"naca0012_tmr225_grid.dat", AIRFOIL_IO_SELIG, 65, 65},
    {"naca64a010_inv_grid.dat", AIRFOIL_IO_SELIG, 101, 101},
    {"naca64a010_turb_grid.dat", AIRFOIL_IO_SELIG, 97, 97},
    {"naca4412_grid.dat", AIRFOIL_IO_SELIG, 226, 226},
};

#define NFILES (sizeof files / sizeof files[0])

static char *
path_of(char *buf, size_t size, const char *file)
{
    snprintf(buf, size, "%s%s", DATA_DIR, file);
    return buf;
}

/* Reads a whole file (test helper, independent of airfoil_io_load). */
static char *
slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *p = NULL;
    long n;

    *len = 0;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 &&
        fseek(f, 0, SEEK_SET) == 0) {
        p = malloc((size_t)n + 1);
        if (p && fread(p, 1, (size_t)n, f) == (size_t)n) {
            p[n] = '\0';
            *len = (size_t)n;
        } else {
            free(p);
            p = NULL;
        }
    }
    fclose(f);
    return p;
}

static bool
same_doubles(const double *a, const double *b, size_t n)
{
    return memcmp(a, b, n * sizeof *a) == 0;
}

/* Bit-identical values; line numbers too when with_lines. */
static bool
same_surface(const struct airfoil_io_surface *a,
             const struct airfoil_io_surface *b, bool with_lines)
{
    if (a->n != b->n || !same_doubles(a->x, b->x, a->n) ||
        !same_doubles(a->y, b->y, a->n))
        return false;
    return !with_lines || memcmp(a->line, b->line, a->n * sizeof *a->line) == 0;
}

static bool
same_airfoil(const struct airfoil_io_data *a, const struct airfoil_io_data *b,
             bool with_lines)
{
    return same_surface(&a->upper, &b->upper, with_lines) &&
           same_surface(&a->lower, &b->lower, with_lines);
}

/* Every shipped file loads with auto-detection and with its format. */
static void
test_files_load(void)
{
    char path[256];
    size_t i;

    for (i = 0; i < NFILES; i++) {
        const struct expect *e = &files[i];
        struct airfoil_io_data a, b;
        struct cf_error err;
        enum cf_status st;

        cf_error_init(&err);
        st = airfoil_io_load(path_of(path, sizeof path, e->file),
                             AIRFOIL_IO_AUTO, &a, &err);
        CHECK(st == CF_OK, "%s (auto): %s", e->file, err.msg);
        CHECK(a.format == e->fmt, "%s: detected %s, want %s", e->file,
              airfoil_io_format_str(a.format), airfoil_io_format_str(e->fmt));
        CHECK(a.upper.n == e->nu && a.lower.n == e->nl,
              "%s: got %zu/%zu points, MANIFEST says %zu/%zu", e->file,
              a.upper.n, a.lower.n, e->nu, e->nl);
        st = airfoil_io_load(path, e->fmt, &b, &err);
        CHECK(st == CF_OK, "%s (%s): %s", e->file,
              airfoil_io_format_str(e->fmt), err.msg);
        CHECK(st == CF_OK && b.format == e->fmt, "%s: format", e->file);
        CHECK(st == CF_OK && same_airfoil(&a, &b, true),
              "%s: explicit format differs from auto", e->file);
        CHECK(a.name && b.name && strcmp(a.name, b.name) == 0, "%s: name",
              e->file);
        airfoil_io_clear(&a);
        airfoil_io_clear(&b);
    }
}

/* The expected table covers every *.dat in the directory. */
static void
test_table_complete(void)
{
    DIR *d = opendir(DATA_DIR);
    struct dirent *de;
    size_t i, seen = 0;

    CHECK(d != NULL, "cannot open %s", DATA_DIR);
    if (!d)
        return;
    while ((de = readdir(d)) != NULL) {
        size_t n = strlen(de->d_name);
        bool found = false;

        if (n < 4 || strcmp(de->d_name + n - 4, ".dat") != 0)
            continue;
        for (i = 0; i < NFILES; i++)
            found = found || strcmp(files[i].file, de->d_name) == 0;
        CHECK(found, "%s is not in the expected table", de->d_name);
        seen++;
    }
    closedir(d);
    CHECK(seen == NFILES, "%zu .dat files, table has %zu", seen, NFILES);
}

static bool
load(const char *file, enum airfoil_io_format fmt, struct airfoil_io_data *a)
{
    char path[256];
    struct cf_error err;
    enum cf_status st;

    st = airfoil_io_load(path_of(path, sizeof path, file), fmt, a, &err);
    CHECK(st == CF_OK, "%s: %s", file, st == CF_OK ? "" : err.msg);
    return st == CF_OK;
}

/* Checks point i of s against the file's text and line number. */
static void
check_point(const char *what, const struct airfoil_io_surface *s, size_t i,
            double x, double y, size_t line)
{
    CHECK(i < s->n && s->x[i] == x && s->y[i] == y && s->line[i] == line,
          "%s point %zu: got (%.17g, %.17g) line %zu, want (%.17g, %.17g) "
          "line %zu",
          what, i, i < s->n ? s->x[i] : 0.0, i < s->n ? s->y[i] : 0.0,
          i < s->n ? s->line[i] : 0, x, y, line);
}

/* First and last points of a few files, against the file text. */
static void
test_endpoints(void)
{
    struct airfoil_io_data a;

    if (load("n0012.dat", AIRFOIL_IO_AUTO, &a)) {
        CHECK(strcmp(a.name, "NACA 0012 AIRFOILS") == 0, "name '%s'", a.name);
        check_point("n0012 upper", &a.upper, 0, 0.0, 0.0, 67);
        check_point("n0012 upper", &a.upper, 65, 1.0, 0.00126, 2);
        check_point("n0012 lower", &a.lower, 0, 0.0, 0.0, 67);
        check_point("n0012 lower", &a.lower, 65, 1.0, -.0012600, 132);
    }
    airfoil_io_clear(&a);
    if (load("naca63412_lednicer.dat", AIRFOIL_IO_AUTO, &a)) {
        CHECK(strcmp(a.name, "NACA 63-412 AIRFOIL") == 0, "name '%s'", a.name);
        check_point("63412 upper", &a.upper, 0, 0.0, 0.0, 4);
        check_point("63412 upper", &a.upper, 25, 1.0, 0.0, 29);
        check_point("63412 lower", &a.lower, 0, 0.0, 0.0, 31);
        check_point("63412 lower", &a.lower, 25, 1.0, 0.0, 56);
    }
    airfoil_io_clear(&a);
    if (load("prefoil_naca0012.dat", AIRFOIL_IO_AUTO, &a)) {
        CHECK(a.name[0] == '\0', "name '%s'", a.name);
        check_point("prefoil upper", &a.upper, 0, 0.0, 0.0, 1);
        check_point("prefoil upper", &a.upper, 1, 0.0005839, 0.0042603, 2);
        check_point("prefoil upper", &a.upper, 65, 1.0, 0.00126, 66);
        check_point("prefoil lower", &a.lower, 0, 0.0, 0.0, 68);
        check_point("prefoil lower", &a.lower, 1, 0.0005839, -.0042603, 69);
        check_point("prefoil lower", &a.lower, 65, 1.0, -.00126, 133);
    }
    airfoil_io_clear(&a);
    if (load("nasasc2-0714.dat", AIRFOIL_IO_SELIG, &a)) {
        CHECK(strncmp(a.name, "SC(2)-0714 Supercritical", 24) == 0, "name '%s'",
              a.name);
        check_point("sc2 upper", &a.upper, 47, 1.000, -.0104, 4);
        check_point("sc2 upper", &a.upper, 0, 0.00, .00, 51);
        check_point("sc2 lower", &a.lower, 1, 0.002, -.0093, 52);
        check_point("sc2 lower", &a.lower, 49, 1.0, -.0163, 100);
    }
    airfoil_io_clear(&a);
    if (load("se2a_root.dat", AIRFOIL_IO_AUTO, &a)) {
        check_point("se2a upper", &a.upper, 121, 1.0, 0.0, 2);
        check_point("se2a lower", &a.lower, 104, 1.0, 0.0, 227);
    }
    airfoil_io_clear(&a);
    if (load("naca64a010.dat", AIRFOIL_IO_AUTO, &a))
        check_point("64a010 upper", &a.upper, 54, 0.95, 5.4040002E-03, 3);
    airfoil_io_clear(&a);
    if (load("naca0012_inv_grid.dat", AIRFOIL_IO_AUTO, &a)) {
        CHECK(strncmp(a.name, "NACA 0012 - surface points", 26) == 0,
              "name from the # comment: '%s'", a.name);
        check_point("inv upper", &a.upper, 99, 9.997500181200000e-01,
                    3.632896519016437e-05, 3);
    }
    airfoil_io_clear(&a);
}

/* Writes a in fmt at full precision, reads it back, compares bits. */
static void
roundtrip_one(const char *file, const struct airfoil_io_data *a,
              enum airfoil_io_format fmt)
{
    struct airfoil_io_view v;
    struct airfoil_io_data b, c;
    struct cf_error err;
    char *text = NULL;
    size_t len = 0;
    enum cf_status st;

    airfoil_io_view_init(&v, a);
    st = airfoil_io_write(&v, fmt, -1, 0, &text, &len, &err);
    CHECK(st == CF_OK && text && strlen(text) == len, "%s write %s: %s", file,
          airfoil_io_format_str(fmt), st == CF_OK ? "" : err.msg);
    if (st != CF_OK)
        return;
    st = airfoil_io_parse(text, len, fmt, &b, &err);
    CHECK(st == CF_OK, "%s reread %s: %s", file, airfoil_io_format_str(fmt),
          st == CF_OK ? "" : err.msg);
    CHECK(st == CF_OK && same_airfoil(a, &b, false),
          "%s: %s round trip is not bit-identical", file,
          airfoil_io_format_str(fmt));
    CHECK(st == CF_OK && strcmp(a->name, b.name) == 0,
          "%s: name '%s' came back as '%s'", file, a->name,
          st == CF_OK ? b.name : "");
    st = airfoil_io_parse(text, len, AIRFOIL_IO_AUTO, &c, &err);
    CHECK(st == CF_OK && c.format == fmt && same_airfoil(a, &c, false),
          "%s: %s output not read back by auto-detection", file,
          airfoil_io_format_str(fmt));
    airfoil_io_clear(&b);
    airfoil_io_clear(&c);
    free(text);
}

static void
test_roundtrip(void)
{
    struct airfoil_io_data a;
    size_t i;

    for (i = 0; i < NFILES; i++) {
        if (!load(files[i].file, files[i].fmt, &a))
            continue;
        roundtrip_one(files[i].file, &a, AIRFOIL_IO_SELIG);
        roundtrip_one(files[i].file, &a, AIRFOIL_IO_LEDNICER);
        roundtrip_one(files[i].file, &a, AIRFOIL_IO_TWO_SURFACES);
        airfoil_io_clear(&a);
    }
}

/* Line-end and whitespace variants of a file, built in memory. */
enum variant {
    VAR_LF,          /* LF only */
    VAR_CRLF,        /* CR LF */
    VAR_CRCRLF,      /* CR CR LF */
    VAR_CR,          /* lone CR (classic Mac) */
    VAR_NO_FINAL_NL, /* LF, no line end after the last line */
    VAR_TABS,        /* every run of spaces as one tab */
    VAR_PADDED,      /* blanks around lines, blank and # lines added */
    VAR_COUNT
};

/* Appends s to the growing string *p. */
static void
put(char **p, size_t *len, size_t *cap, const char *s, size_t n)
{
    if (*len + n + 1 > *cap) {
        *cap = 2 * (*len + n + 1);
        *p = realloc(*p, *cap);
        if (!*p)
            abort();
    }
    memcpy(*p + *len, s, n);
    *len += n;
    (*p)[*len] = '\0';
}

/* Appends one source line (no terminator) transformed per kind. */
static void
put_line(char **p, size_t *len, size_t *cap, const char *s, size_t n,
         enum variant kind)
{
    static const char *const ends[VAR_COUNT] = {"\n", "\r\n", "\r\r\n", "\r",
                                                "\n", "\n",   " \t\n\n"};
    size_t i;

    if (kind == VAR_PADDED)
        put(p, len, cap, " \t ", 3);
    for (i = 0; i < n; i++) {
        if (kind == VAR_TABS && s[i] == ' ') {
            while (i + 1 < n && s[i + 1] == ' ')
                i++;
            put(p, len, cap, "\t", 1);
        } else {
            put(p, len, cap, s + i, 1);
        }
    }
    put(p, len, cap, ends[kind], strlen(ends[kind]));
    if (kind == VAR_PADDED)
        put(p, len, cap, "# a comment\n", 12);
}

static char *
make_variant(const char *src, size_t n, enum variant kind, size_t *out_len)
{
    char *p = NULL;
    size_t len = 0, cap = 0, i = 0, start, end;

    put(&p, &len, &cap, "", 0);
    while (i < n) {
        for (start = i; i < n && src[i] != '\n'; i++)
            ;
        for (end = i; end > start && src[end - 1] == '\r'; end--)
            ;
        put_line(&p, &len, &cap, src + start, end - start, kind);
        if (i < n)
            i++;
    }
    if (kind == VAR_NO_FINAL_NL)
        while (len > 0 && p[len - 1] == '\n')
            p[--len] = '\0';
    *out_len = len;
    return p;
}

static void
test_variants(void)
{
    char path[256];
    size_t i, n, vlen;
    int k;

    for (i = 0; i < NFILES; i++) {
        struct airfoil_io_data a, b;
        struct cf_error err;
        char *src = slurp(path_of(path, sizeof path, files[i].file), &n);

        CHECK(src != NULL, "cannot read %s", path);
        if (!src || !load(files[i].file, AIRFOIL_IO_AUTO, &a)) {
            free(src);
            continue;
        }
        for (k = 0; k < VAR_COUNT; k++) {
            char *v = make_variant(src, n, (enum variant)k, &vlen);
            enum cf_status st =
                airfoil_io_parse(v, vlen, AIRFOIL_IO_AUTO, &b, &err);
            bool lines = k != VAR_PADDED;
            CHECK(st == CF_OK && b.format == a.format &&
                      same_airfoil(&a, &b, lines),
                  "%s variant %d differs: %s", files[i].file, k,
                  st == CF_OK ? "" : err.msg);
            CHECK(st != CF_OK || k == VAR_TABS || strcmp(a.name, b.name) == 0,
                  "%s variant %d: name '%s'", files[i].file, k,
                  st == CF_OK ? b.name : "");
            airfoil_io_clear(&b);
            free(v);
        }
        airfoil_io_clear(&a);
        free(src);
    }
}

/* A malformed input and the error it must give. */
struct bad_case {
    const char *text;           /* the input */
    size_t len;                 /* its length; 0 means strlen(text) */
    enum airfoil_io_format fmt; /* format argument */
    enum cf_status code;        /* expected status */
    const char *msg;            /* expected substring of the message */
};

/* A valid Selig file, lines 1-12 (TE line 2, LE line 7, TE line 12). */
#define S_HEAD "title\n1.0 0.001\n0.75 0.04\n0.5 0.06\n0.25 0.055\n"
#define S_TAIL                                                                 \
    "0.1 0.035\n0.0 0.0\n0.1 -0.03\n0.25 -0.04\n0.5 -0.035\n0.75 -0.02\n"      \
    "1.0 -0.001\n"
/* Five points LE -> TE, upper and lower. */
#define U5 "0 0\n0.1 0.03\n0.3 0.05\n0.6 0.04\n1 0.001\n"
#define L5 "0 0\n0.1 -0.03\n0.3 -0.04\n0.6 -0.02\n1 -0.001\n"

static const struct bad_case bad_cases[] = {
    {"", 0, AIRFOIL_IO_AUTO, CF_EPARSE, "empty input: no x y coordinate pairs"},
    {"title\n\n", 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 2: end of input, no x y coordinate pairs"},
    {S_HEAD "0.5\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found 1 number: '0.5'"},
    {S_HEAD "0.1 0.035 0.2\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found 3 numbers"},
    {S_HEAD "abc\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found 'abc'"},
    {S_HEAD "0.1 0.035abc\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found '0.1 0.035abc'"},
    {S_HEAD "0.1x 0.035\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found '0.1x 0.035'"},
    {S_HEAD "0.1 0.035 # note\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found '0.1 0.035 # note'"},
    {S_HEAD "0.1,0.035\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found '0.1,0.035'"},
    {S_HEAD "nan 0.035\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number 'nan' is not finite"},
    {S_HEAD "0.1 inf\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number 'inf' is not finite"},
    {S_HEAD "0.1 -Infinity\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number '-Infinity' is not finite"},
    {S_HEAD "1e999 0.035\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number '1e999' is not finite or out of range"},
    {S_HEAD "0.1 -2.5e400\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number '-2.5e400' is not finite or out of range"},
    {S_HEAD "0x1p-3 0.035\n" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: number '0x1p-3' is not a decimal number"},
    {S_HEAD "0.1 0.0\0"
            "35\n" S_TAIL,
     sizeof(S_HEAD "0.1 0.0\0"
                   "35\n" S_TAIL) -
         1,
     AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 6: expected two numbers (x y), found '0.1 0.0?35'"},
    {"title\n42\n" U5 L5, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 2: expected two numbers (x y), found 1 number: '42'"},
    {"t\r\n1.0 0.001\r\n0.5 0.06\r\nbad line\r\n" S_TAIL, 0, AIRFOIL_IO_AUTO,
     CF_EPARSE, "line 4: expected two numbers (x y), found 'bad line'"},
    {"t\r\r\n1.0 0.001\r\r\n\r\r\n0.5 0.06\r\r\n0.5\r\r\n" S_TAIL, 0,
     AIRFOIL_IO_AUTO, CF_EPARSE, "line 5: expected two numbers (x y), found 1"},
    {"t\n1.0 0.001\n0.5 0.06\n0.0 0.0\n0.5 -0.04\n1.0 -0.001\n", 0,
     AIRFOIL_IO_SELIG, CF_EINVAL,
     "lines 2-4: upper surface has 3 points, at least 5 needed"},
    {"t\r1.0 0.001\r0.5 0.06\r0.5\r" S_TAIL, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 4: expected two numbers (x y), found 1 number: '0.5'"},
    {"t\n1 0.001\n0.8 0.02\n0.6 0.03\n0.4 0.04\n0.2 0.03\n0 0\n0.5 -0.01\n"
     "1 -0.001\n",
     0, AIRFOIL_IO_SELIG, CF_EINVAL,
     "lines 7-9: lower surface has 3 points, at least 5 needed"},
    {"t\n5. 5.\n\n" U5 "\n" L5 "1.1 0\n", 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 2: Lednicer counts 5 + 5 = 10 do not match the 11 x y pairs"},
    {"t\n6. 5.\n\n" U5 "\n" L5, 0, AIRFOIL_IO_LEDNICER, CF_EPARSE,
     "line 2: Lednicer counts 6 + 5 = 11 do not match the 10 x y pairs"},
    {"t\n1.0 0.001\n" U5 L5, 0, AIRFOIL_IO_LEDNICER, CF_EPARSE,
     "line 2: expected the Lednicer counts line 'NU. NL.'"},
    {"t\n5.5 5.\n" U5 L5, 0, AIRFOIL_IO_LEDNICER, CF_EPARSE,
     "line 2: expected the Lednicer counts line"},
    {"t\n100001. 5.\n" U5 L5, 0, AIRFOIL_IO_AUTO, CF_ELIMIT,
     "line 2: Lednicer counts 100001 5 exceed the limit"},
    {"t\n3. 3.\n0 0\n0.5 0.05\n1 0\n0 0\n0.5 -0.05\n1 0\n", 0, AIRFOIL_IO_AUTO,
     CF_EINVAL, "lines 3-5: upper surface has 3 points, at least 5 needed"},
    {"t\n5. 5.\n" U5 "text\n" L5, 0, AIRFOIL_IO_AUTO, CF_EPARSE,
     "line 8: expected two numbers (x y), found 'text'"},
    {U5, 0, AIRFOIL_IO_TWO_SURFACES, CF_EINVAL,
     "lines 1-5: two_surfaces: x never decreases"},
    {U5 "0.8 -0.01\n0.9 -0.005\n1 -0.001\n", 0, AIRFOIL_IO_TWO_SURFACES,
     CF_EINVAL, "line 6: two_surfaces: the lower surface must restart"},
    {U5 L5, 0, AIRFOIL_IO_SELIG, CF_EINVAL,
     "lines 1-1: upper surface has 1 point, at least 5 needed"},
    {"0 0\n0.5 0.05\n1 0\n0 0\n0.5 -0.05\n1 0\n", 0, AIRFOIL_IO_AUTO, CF_EINVAL,
     "lines 1-3: upper surface has 3 points"},
    {"t\n" U5 L5, 0, (enum airfoil_io_format)99, CF_EINVAL,
     "unknown format 99"},
};

#define NBAD (sizeof bad_cases / sizeof bad_cases[0])

static void
test_malformed(void)
{
    size_t i;

    CHECK(NBAD >= 25, "only %zu malformed cases", NBAD);
    for (i = 0; i < NBAD; i++) {
        const struct bad_case *c = &bad_cases[i];
        size_t len = c->len ? c->len : strlen(c->text);
        struct airfoil_io_data a;
        struct cf_error err;
        enum cf_status st;

        cf_error_init(&err);
        st = airfoil_io_parse(c->text, len, c->fmt, &a, &err);
        CHECK(st == c->code && err.code == c->code,
              "case %zu: status %d (%s), want %d", i, (int)st, err.msg,
              (int)c->code);
        CHECK(strstr(err.msg, c->msg) != NULL,
              "case %zu: message '%s' lacks '%s'", i, err.msg, c->msg);
        CHECK(a.name == NULL && a.upper.x == NULL && a.lower.n == 0,
              "case %zu: out not left empty", i);
        airfoil_io_clear(&a);
    }
}

/* Builds a Selig text with nu upper and 5 lower points. */
static char *
make_big(size_t nu, size_t *len)
{
    size_t cap = 48 * (nu + 8), i;
    char *p = malloc(cap);
    int w;

    *len = 0;
    if (!p)
        abort();
    for (i = 0; i < nu; i++) {
        double x = (double)(nu - 1 - i) / (double)(nu - 1);
        w = snprintf(p + *len, cap - *len, "%.17g %.17g\n", x,
                     i + 1 == nu ? 0.0 : 0.05);
        *len += (size_t)w;
    }
    w = snprintf(p + *len, cap - *len, "%s",
                 "0.1 -0.03\n0.3 -0.04\n0.6 -0.02\n1 -0.001\n");
    *len += (size_t)w;
    return p;
}

static void
test_limits(void)
{
    struct airfoil_io_data a;
    struct cf_error err;
    size_t len;
    /* make_big(n): n upper points and 5 lower ones (the LE on both) */
    char *big = make_big(AIRFOIL_IO_MAX_POINTS - 5, &len);
    enum cf_status st = airfoil_io_parse(big, len, AIRFOIL_IO_AUTO, &a, &err);

    CHECK(st == CF_OK && a.upper.n + a.lower.n == AIRFOIL_IO_MAX_POINTS,
          "max points on both surfaces together: %s",
          st == CF_OK ? "" : err.msg);
    airfoil_io_clear(&a);
    free(big);
    big = make_big(AIRFOIL_IO_MAX_POINTS - 4, &len);
    st = airfoil_io_parse(big, len, AIRFOIL_IO_AUTO, &a, &err);
    CHECK(st == CF_ELIMIT && strstr(err.msg, "100001 points together "
                                             "(99996 upper, 5 lower); the "
                                             "limit is 100000"),
          "one point too many together: %d %s", (int)st, err.msg);
    free(big);
    big = make_big(AIRFOIL_IO_MAX_POINTS + 1, &len);
    st = airfoil_io_parse(big, len, AIRFOIL_IO_AUTO, &a, &err);
    CHECK(st == CF_ELIMIT && strstr(err.msg, "lines 1-100001: upper surface "
                                             "has 100001 points, limit"),
          "too many points: %d %s", (int)st, err.msg);
    free(big);
    big = make_big(2 * AIRFOIL_IO_MAX_POINTS + 10, &len);
    st = airfoil_io_parse(big, len, AIRFOIL_IO_AUTO, &a, &err);
    CHECK(st == CF_ELIMIT && strstr(err.msg, "line 200003: more than 200002"),
          "too many pairs: %d %s", (int)st, err.msg);
    free(big);
    len = AIRFOIL_IO_MAX_BYTES + 1;
    big = malloc(len);
    if (!big)
        abort();
    memset(big, '\n', len);
    st = airfoil_io_parse(big, len, AIRFOIL_IO_AUTO, &a, &err);
    CHECK(st == CF_ELIMIT && strstr(err.msg, "16777217 bytes"),
          "16 MiB limit: %d %s", (int)st, err.msg);
    st = airfoil_io_parse(big, len - 1, AIRFOIL_IO_AUTO, &a, &err);
    CHECK(st == CF_EPARSE && strstr(err.msg, "no x y coordinate pairs"),
          "16 MiB of blank lines: %d %s", (int)st, err.msg);
    free(big);
}

/* Writes v as fmt with decimals; returns the text (caller frees). */
static char *
write_text(const struct airfoil_io_view *v, enum airfoil_io_format fmt,
           int decimals)
{
    struct cf_error err;
    char *text = NULL;
    enum cf_status st =
        airfoil_io_write(v, fmt, decimals, 0, &text, NULL, &err);

    CHECK(st == CF_OK, "write: %s", st == CF_OK ? "" : err.msg);
    return text;
}

static void
test_writer(void)
{
    static const double ux[] = {0.0, 0.25, 1.0}, uy[] = {0.0, 0.0625, 0.0};
    static const double lx[] = {0.0, 0.5, 1.0}, ly[] = {0.0, -1e-7, -0.0};
    static const double ly2[] = {0.0625, 0.0, 0.0};
    struct airfoil_io_view v = {"  Test\tfoil\n ", ux, uy, 3, lx, ly, 3};
    struct cf_error err;
    char *t;
    double bad[] = {0.0, 0.5, 1.0};

    t = write_text(&v, AIRFOIL_IO_SELIG, -1);
    CHECK(t && strcmp(t, "Test foil\n1 0\n0.25 0.0625\n0 0\n0.5 -1e-07\n"
                         "1 -0\n") == 0,
          "selig text:\n%s", t ? t : "");
    free(t);
    t = write_text(&v, AIRFOIL_IO_LEDNICER, 3);
    CHECK(t && strcmp(t, "Test foil\n3. 3.\n\n0.000 0.000\n0.250 0.062\n"
                         "1.000 0.000\n\n0.000 0.000\n0.500 -0.000\n"
                         "1.000 -0.000\n") == 0,
          "lednicer text:\n%s", t ? t : "");
    free(t);
    v.name = "2412";
    t = write_text(&v, AIRFOIL_IO_TWO_SURFACES, 1);
    CHECK(t && strncmp(t, "# 2412\n0.0 0.0\n", 15) == 0, "numeric name:\n%s",
          t ? t : "");
    free(t);
    v.name = NULL;
    v.ly = ly2; /* lower LE differs from upper LE: both written */
    t = write_text(&v, AIRFOIL_IO_SELIG, -1);
    CHECK(t && strcmp(t, "1 0\n0.25 0.0625\n0 0\n0 0.0625\n0.5 0\n1 0\n") == 0,
          "no title, LE twice:\n%s", t ? t : "");
    free(t);
    CHECK(airfoil_io_write(&v, AIRFOIL_IO_SELIG, -1, 10, &t, NULL, &err) ==
                  CF_ELIMIT &&
              t == NULL,
          "max_bytes: %s", err.msg);
    CHECK(airfoil_io_write(&v, AIRFOIL_IO_AUTO, -1, 0, &t, NULL, &err) ==
              CF_EINVAL,
          "auto is not writable: %s", err.msg);
    CHECK(airfoil_io_write(&v, AIRFOIL_IO_SELIG, 31, 0, &t, NULL, &err) ==
              CF_EINVAL,
          "decimals 31: %s", err.msg);
    bad[1] = strtod("nan", NULL);
    v.lx = bad;
    CHECK(airfoil_io_write(&v, AIRFOIL_IO_SELIG, -1, 0, &t, NULL, &err) ==
                  CF_EINVAL &&
              strstr(err.msg, "lower surface point 2"),
          "non-finite: %s", err.msg);
    v.nu = 0;
    CHECK(airfoil_io_write(&v, AIRFOIL_IO_SELIG, -1, 0, &t, NULL, &err) ==
              CF_EINVAL,
          "no points: %s", err.msg);
    CHECK(airfoil_io_write(NULL, AIRFOIL_IO_SELIG, -1, 0, &t, NULL, &err) ==
              CF_EINVAL,
          "NULL view: %s", err.msg);
}

/* Fixed decimals round to the given places and read back close. */
static void
test_fixed_decimals(void)
{
    struct airfoil_io_data a, b;
    struct airfoil_io_view v;
    struct cf_error err;
    char *t;
    size_t i;

    if (!load("n0012.dat", AIRFOIL_IO_AUTO, &a))
        return;
    airfoil_io_view_init(&v, &a);
    t = write_text(&v, AIRFOIL_IO_SELIG, 4);
    CHECK(t && strncmp(t, "NACA 0012 AIRFOILS\n1.0000 0.0013\n", 33) == 0,
          "4 decimals: %.40s", t ? t : "");
    if (t &&
        airfoil_io_parse(t, strlen(t), AIRFOIL_IO_SELIG, &b, &err) == CF_OK) {
        for (i = 0; i < b.upper.n; i++)
            CHECK_ABS(b.upper.y[i], a.upper.y[i], 5.0001e-5, "upper y");
        CHECK(b.lower.n == a.lower.n, "lower n %zu", b.lower.n);
        airfoil_io_clear(&b);
    }
    free(t);
    airfoil_io_clear(&a);
}

static void
test_misc(void)
{
    static const char *const names[] = {"auto", "selig", "lednicer",
                                        "two_surfaces"};
    enum airfoil_io_format f;
    struct airfoil_io_view v;
    struct cf_error err;
    struct airfoil_io_data a;
    const char *two = "t\n" U5 L5;
    int i;

    for (i = 0; i < 4; i++) {
        CHECK(airfoil_io_format_from_str(names[i], &f, &err) == CF_OK &&
                  (int)f == i,
              "from_str %s", names[i]);
        CHECK(strcmp(airfoil_io_format_str((enum airfoil_io_format)i),
                     names[i]) == 0,
              "to_str %d", i);
    }
    CHECK(airfoil_io_format_from_str("SeLiG", &f, &err) == CF_OK &&
              f == AIRFOIL_IO_SELIG,
          "case-insensitive");
    CHECK(airfoil_io_format_from_str("xfoil", &f, &err) == CF_EINVAL &&
              strstr(err.msg, "'xfoil'"),
          "unknown name: %s", err.msg);
    CHECK(airfoil_io_format_from_str(NULL, &f, &err) == CF_EINVAL, "NULL");
    CHECK(strcmp(airfoil_io_format_str((enum airfoil_io_format)7), "unknown") ==
              0,
          "unknown value");
    airfoil_io_clear(NULL);
    airfoil_io_init(NULL);
    airfoil_io_view_init(&v, NULL);
    CHECK(v.nu == 0 && v.ux == NULL, "empty view");
    CHECK(airfoil_io_parse("x", 1, AIRFOIL_IO_AUTO, NULL, &err) == CF_EINVAL,
          "NULL out");
    CHECK(airfoil_io_parse(NULL, 5, AIRFOIL_IO_AUTO, &a, &err) == CF_EINVAL,
          "NULL buf");
    CHECK(airfoil_io_parse(two, strlen(two), AIRFOIL_IO_AUTO, &a, NULL) ==
                  CF_OK &&
              a.format == AIRFOIL_IO_TWO_SURFACES,
          "NULL err, two surfaces");
    airfoil_io_clear(&a);
    CHECK(airfoil_io_load(DATA_DIR "no_such_file.dat", AIRFOIL_IO_AUTO, &a,
                          &err) == CF_EIO &&
              strstr(err.msg, "no_such_file.dat"),
          "missing file: %s", err.msg);
    CHECK(airfoil_io_load(DATA_DIR, AIRFOIL_IO_AUTO, &a, &err) != CF_OK,
          "a directory is not a file");
}

int
main(void)
{
    test_table_complete();
    test_files_load();
    test_endpoints();
    test_roundtrip();
    test_variants();
    test_malformed();
    test_limits();
    test_writer();
    test_fixed_decimals();
    test_misc();
    return check_summary("test_airfoil_io");
}
