/*
 * airfoil_io.h - reading and writing airfoil coordinate files (Selig,
 * Lednicer and "two surfaces" text formats).
 *
 * The reader splits a file into an upper and a lower surface, each ordered
 * leading edge (LE) to trailing edge (TE), with the values bit-identical to
 * strtod of the text and the source line of every point; it never
 * normalizes, reorders (beyond the split) or removes duplicates. The writer
 * is its inverse. Reentrant, no global state; numbers are parsed and
 * formatted in the C locale (the program never calls setlocale).
 */
#ifndef CFACS_API_AIRFOIL_IO_H
#define CFACS_API_AIRFOIL_IO_H

#include <stddef.h>

#include "core/smoother.h"
#include "core/status.h"

/* Largest input buffer (and default largest writer output), in bytes. */
#define AIRFOIL_IO_MAX_BYTES ((size_t)16 * 1024 * 1024)
/* Most points of an airfoil: of one surface, and of its two surfaces
 * together (the shared LE point counted on each): the solver's workspace
 * holds both surfaces, so this is the core's own limit. */
#define AIRFOIL_IO_MAX_POINTS ((size_t)CF_MAX_POINTS)
/* Fewest points a surface must have after splitting. */
#define AIRFOIL_IO_MIN_POINTS ((size_t)5)
/* Largest `decimals` the writer accepts for fixed-point output. */
#define AIRFOIL_IO_MAX_DECIMALS 30

/* Coordinate file layouts. Values are stable (never renumbered). */
enum airfoil_io_format {
    AIRFOIL_IO_AUTO = 0,        /* reader only: detect the layout */
    AIRFOIL_IO_SELIG = 1,       /* TE -> upper -> LE -> lower -> TE */
    AIRFOIL_IO_LEDNICER = 2,    /* "NU. NL." counts, upper LE->TE, lower */
    AIRFOIL_IO_TWO_SURFACES = 3 /* no counts: upper LE->TE, lower LE->TE */
};

/* One surface, LE -> TE. All three arrays have n entries and are owned by
 * the enclosing struct airfoil_io_data. */
struct airfoil_io_surface {
    double *x;    /* abscissae as read */
    double *y;    /* ordinates as read */
    size_t *line; /* 1-based source line number of each point */
    size_t n;     /* number of points (the LE point included) */
};

/* A parsed airfoil file. Caller-owned: airfoil_io_init, then a successful
 * airfoil_io_parse/airfoil_io_load fills it, airfoil_io_clear frees it. */
struct airfoil_io_data {
    char *name;                      /* title, trimmed; "" when none; owned */
    enum airfoil_io_format format;   /* layout read (never AUTO once filled) */
    struct airfoil_io_surface upper; /* upper surface, LE -> TE */
    struct airfoil_io_surface lower; /* lower surface, LE -> TE */
};

/* A borrowed, read-only view of an airfoil for the writer, so callers with
 * their own arrays need not build a struct airfoil_io_data. */
struct airfoil_io_view {
    const char *name; /* title; NULL or "" writes no title line */
    const double *ux; /* upper surface x, LE -> TE */
    const double *uy; /* upper surface y, LE -> TE */
    size_t nu;        /* number of upper points */
    const double *lx; /* lower surface x, LE -> TE */
    const double *ly; /* lower surface y, LE -> TE */
    size_t nl;        /* number of lower points */
};

/* Sets every member of af to empty (NULL pointers, zero counts, format
 * AUTO). No allocation. NULL is a no-op. */
void airfoil_io_init(struct airfoil_io_data *af);

/* Frees what af owns and leaves it as airfoil_io_init does. NULL, and a
 * struct that was only initialized, are no-ops. */
void airfoil_io_clear(struct airfoil_io_data *af);

/* Fills v with a view borrowing af's name and arrays (valid as long as af
 * is neither cleared nor refilled). af NULL gives an empty view. */
void airfoil_io_view_init(struct airfoil_io_view *v,
                          const struct airfoil_io_data *af);

/* Parses an airfoil coordinate file held in memory.
 *
 * Layout: optional title lines (every non-blank, non-comment line before
 * the first "x y" pair; the first one is the name, or, when there is none,
 * the text of the first `#` comment line), then the pairs. Selig: one
 * contour split at the point of smallest x (ties: the one farthest from the
 * midpoint of the first and last points), which both surfaces share.
 * Lednicer: the first pair is the counts line "NU. NL.", then NU upper and
 * NL lower pairs. Two surfaces: upper then lower pairs, split where x drops
 * most (the restart at the LE). AUTO picks Lednicer when the first pair is
 * two whole numbers >= 1, two surfaces when the first point is nearer the
 * smallest than the largest x, and Selig otherwise. Blank lines and `#`
 * lines are skipped everywhere; LF, CRLF, CR CR LF and lone CR end lines;
 * spaces, tabs and E-notation are accepted.
 *
 * @param buf  the bytes (need not be NUL-terminated; borrowed for the call)
 * @param len  number of bytes; at most AIRFOIL_IO_MAX_BYTES
 * @param fmt  layout to read, or AIRFOIL_IO_AUTO to detect it
 * @param[out] out  filled on success (treated as uninitialized: clear a
 *             previous result first); left as airfoil_io_init leaves it on
 *             failure. Allocates; free with airfoil_io_clear.
 * @param[out] err  optional; on failure the message names the line
 * @return CF_OK; CF_EPARSE for a malformed line, a non-finite or
 *         out-of-range number or Lednicer counts that do not match the data;
 *         CF_EINVAL for bad arguments, a surface with fewer than
 *         AIRFOIL_IO_MIN_POINTS points or no LE restart in a two-surfaces
 *         file; CF_ELIMIT for len or a surface over its limit; CF_ENOMEM.
 * Complexity O(len) time, O(points) memory.
 */
enum cf_status airfoil_io_parse(const char *buf, size_t len,
                                enum airfoil_io_format fmt,
                                struct airfoil_io_data *out,
                                struct cf_error *err) CF_WARN_UNUSED;

/* Reads the file at path (at most AIRFOIL_IO_MAX_BYTES) and parses it as
 * airfoil_io_parse does. Allocates; free with airfoil_io_clear.
 * @return as airfoil_io_parse, plus CF_EIO when the file cannot be read
 *         (the message names the path).
 */
enum cf_status airfoil_io_load(const char *path, enum airfoil_io_format fmt,
                               struct airfoil_io_data *out,
                               struct cf_error *err) CF_WARN_UNUSED;

/* Writes an airfoil as text.
 *
 * SELIG: title line, then upper TE -> LE and lower LE -> TE, the LE point
 * once when upper[0] and lower[0] are bit-identical (both otherwise).
 * LEDNICER: title line, "NU. NL." counts line, blank line, upper LE -> TE,
 * blank line, lower LE -> TE. TWO_SURFACES: as LEDNICER without counts.
 * The title line is left out when the name is empty; control characters in
 * the name are written as spaces, and a name that would read back as
 * numbers is written as a `# ` comment. Lines end in "\n".
 *
 * @param v  the airfoil (borrowed); nu, nl >= 1, all values finite
 * @param fmt  SELIG, LEDNICER or TWO_SURFACES
 * @param decimals  < 0: shortest round-trip form (numfmt_double), so that
 *             reading the text back gives bit-identical values; 0 ..
 *             AIRFOIL_IO_MAX_DECIMALS: fixed "%.*f" with that many decimals
 * @param max_bytes  largest output length (excluding the NUL); 0 means
 *             AIRFOIL_IO_MAX_BYTES
 * @param[out] out  a malloc'd NUL-terminated string (free with free());
 *             NULL on failure
 * @param[out] out_len  its length excluding the NUL (0 on failure); may be
 *             NULL
 * @param[out] err  optional
 * @return CF_OK; CF_EINVAL for bad arguments or a non-finite value (named
 *         by surface and index); CF_ELIMIT when the text would exceed
 *         max_bytes; CF_ENOMEM.
 * Complexity O(nu + nl).
 */
enum cf_status airfoil_io_write(const struct airfoil_io_view *v,
                                enum airfoil_io_format fmt, int decimals,
                                size_t max_bytes, char **out, size_t *out_len,
                                struct cf_error *err) CF_WARN_UNUSED;

/* Looks up a format by its name ("auto", "selig", "lednicer",
 * "two_surfaces"; ASCII case-insensitive).
 * @param[out] out  the format; AIRFOIL_IO_AUTO on failure
 * @return CF_OK, or CF_EINVAL (message quotes the name) for an unknown or
 *         NULL name.
 */
enum cf_status airfoil_io_format_from_str(const char *name,
                                          enum airfoil_io_format *out,
                                          struct cf_error *err) CF_WARN_UNUSED;

/* Returns the static name of a format ("auto", "selig", "lednicer",
 * "two_surfaces"), or "unknown" for a value out of range. Never NULL. */
const char *airfoil_io_format_str(enum airfoil_io_format fmt);

#endif /* CFACS_API_AIRFOIL_IO_H */
