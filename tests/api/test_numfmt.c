/*
 * test_numfmt.c - property tests for numfmt_double (api/numfmt.h).
 *
 * Over ~2 million doubles from several families it checks, in bulk (one
 * CHECK per property per family, naming the first failing value), that the
 * output reads back bit-identically through strtod, is a JSON number in the
 * documented layout, fits the buffer, and, on every 10th value, that no
 * decimal with fewer significant digits reads back to the same double and
 * that the digits are the correctly rounded ones (ties to even).
 * CFACS_TEST_QUICK in the environment cuts the counts tenfold. Never calls
 * setlocale: strtod and printf run in the C locale, as the service does.
 */
#include "api/numfmt.h"
#include "tests/check.h"

#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Plain decimal between these leading-digit exponents (numfmt.h). */
#define PLAIN_MIN_ABS 1e-5
#define PLAIN_LIMIT_ABS 1e16

/* Longest output numfmt.h promises. */
#define MAX_LEN 24

enum prop {
    PROP_ROUNDTRIP, /* strtod(out) has the bits of v */
    PROP_JSON,      /* out is a JSON number in the documented layout */
    PROP_LENGTH,    /* strlen == return <= 24, nothing past the buffer */
    PROP_SHORTEST,  /* no decimal with fewer digits round-trips */
    PROP_NEAREST,   /* the correctly rounded decimal of that length */
    PROP_EXPECTED,  /* family-specific expected output */
    PROP_COUNT
};

/* Tallies for one family of values; each property fails independently. */
struct tally {
    const char *family;             /* name printed with failures */
    long count;                     /* values formatted */
    long shortest_count;            /* values put through the shortest check */
    long fail[PROP_COUNT];          /* failures per property */
    uint64_t first[PROP_COUNT];     /* bit pattern of the first failure */
    char first_out[PROP_COUNT][64]; /* output for the first failure */
};

static const char *const prop_names[PROP_COUNT] = {
    "round trip", "JSON layout", "length",
    "shortest",   "nearest",     "expected form",
};

/* Finite values formatted so far, over all families. */
static long values_checked;

/* xorshift64*: fixed seed, so a failure reproduces. */
static uint64_t rng_state = UINT64_C(0x9e3779b97f4a7c15);

static uint64_t
rng_next(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * UINT64_C(2685821657736338717);
}

/* Uniform in [0, 1) with 53 random bits. */
static double
rng_unit(void)
{
    return (double)(rng_next() >> 11) * 0x1p-53;
}

static uint64_t
bits_of(double v)
{
    uint64_t b;

    memcpy(&b, &v, sizeof b);
    return b;
}

static double
double_of(uint64_t b)
{
    double v;

    memcpy(&v, &b, sizeof v);
    return v;
}

static bool
reads_back(const char *s, double v)
{
    char *end;
    double r = strtod(s, &end);

    return *end == '\0' && bits_of(r) == bits_of(v);
}

static bool
is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* RFC 8259 number grammar, whole string. */
static bool
is_json_number(const char *s)
{
    if (*s == '-')
        s++;
    if (*s == '0') {
        s++;
    } else if (*s >= '1' && *s <= '9') {
        while (is_digit(*s))
            s++;
    } else {
        return false;
    }
    if (*s == '.') {
        if (!is_digit(*++s))
            return false;
        while (is_digit(*s))
            s++;
    }
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!is_digit(*s))
            return false;
        while (is_digit(*s))
            s++;
    }
    return *s == '\0';
}

/*
 * The layout numfmt.h documents: exponent form exactly when |v| < 1e-5 or
 * |v| >= 1e16, then d[.ddd]e+XX / e-XX with a 2- or 3-digit exponent; no
 * trailing zero after a '.'.
 */
static bool
has_documented_layout(const char *s, double v)
{
    const char *e = strchr(s, 'e');
    const char *dot = strchr(s, '.');
    double a = fabs(v);
    bool want_exp = a != 0.0 && (a < PLAIN_MIN_ABS || a >= PLAIN_LIMIT_ABS);
    size_t mant_len = e ? (size_t)(e - s) : strlen(s);

    if ((e != NULL) != want_exp)
        return false;
    if (dot && (size_t)(dot - s) < mant_len && s[mant_len - 1] == '0')
        return false;
    if (e) {
        const char *m = s + (s[0] == '-');
        size_t ndig = strlen(e + 2);

        if (m[0] < '1' || m[0] > '9' || (m[1] != '.' && m + 1 != e))
            return false;
        if ((e[1] != '+' && e[1] != '-') || ndig < 2 || ndig > 3)
            return false;
        if (ndig == 3 && e[2] == '0')
            return false;
    }
    return true;
}

/* Significant digits of a numfmt string (leading/trailing zeros dropped). */
static int
significant_digits(const char *s)
{
    int first = -1, last = -1, i = 0;

    for (; *s && *s != 'e'; s++) {
        if (!is_digit(*s))
            continue;
        if (*s != '0') {
            if (first < 0)
                first = i;
            last = i;
        }
        i++;
    }
    return first < 0 ? 0 : last - first + 1;
}

/* Whether d * 10^e reads back to v. */
static bool
candidate_reads_back(uint64_t d, int e, double v)
{
    char s[64];

    snprintf(s, sizeof s, "%" PRIu64 "e%d", d, e);
    return reads_back(s, v);
}

/*
 * No decimal with p = n - 1 significant digits reads back to v (and so none
 * with fewer, they are p-digit decimals too). R_v is an interval around v,
 * so it suffices to try the p-digit decimals just below and above v, which
 * are among D - 1, D, D + 1 for D the nearest one (from %.*e), plus
 * 10^p - 1 one exponent down when D is a power of ten.
 */
static bool
is_shortest(const char *s, double v)
{
    int n = significant_digits(s), p = n - 1, e;
    char t[64], *end;
    uint64_t d = 0, pow_p = 1;

    if (p < 1)
        return true;
    snprintf(t, sizeof t, "%.*e", p - 1, fabs(v));
    for (end = t; *end && *end != 'e'; end++)
        if (is_digit(*end))
            d = d * 10 + (uint64_t)(*end - '0');
    e = (int)strtol(end + 1, NULL, 10) - (p - 1);
    for (int i = 0; i < p; i++)
        pow_p *= 10;
    v = fabs(v);
    if (candidate_reads_back(d - 1, e, v) || candidate_reads_back(d, e, v) ||
        candidate_reads_back(d + 1, e, v))
        return false;
    return !(d == pow_p / 10 && candidate_reads_back(pow_p - 1, e - 1, v));
}

/*
 * Significant digits of a numfmt string into dig (NUL-terminated) and the
 * exponent of the leading one; the string is a nonzero finite number.
 */
static void
decompose(const char *s, char *dig, int *lead_exp)
{
    int pos = 0, point = -1, first = -1, n = 0;
    const char *e = strchr(s, 'e');

    for (const char *c = s; *c && *c != 'e'; c++) {
        if (*c == '.')
            point = pos;
        if (!is_digit(*c))
            continue;
        if (first < 0 && *c != '0')
            first = pos;
        if (first >= 0)
            dig[n++] = *c;
        pos++;
    }
    while (n > 0 && dig[n - 1] == '0')
        n--;
    dig[n] = '\0';
    if (point < 0)
        point = pos;
    *lead_exp = point - first - 1 + (e ? (int)strtol(e + 1, NULL, 10) : 0);
}

/*
 * The output is the correctly rounded (%.*e, ties to even) decimal with
 * its own number of digits. That holds when the rounding interval is
 * symmetric, so irregular doubles (zero fraction field) are skipped.
 */
static bool
is_nearest(const char *s, double v)
{
    char ours[64], ref[64], t[64];
    int ours_exp, ref_exp;

    if ((bits_of(v) & ((UINT64_C(1) << 52) - 1)) == 0)
        return true;
    decompose(s, ours, &ours_exp);
    snprintf(t, sizeof t, "%.*e", (int)strlen(ours) - 1, fabs(v));
    decompose(t, ref, &ref_exp);
    return strcmp(ours, ref) == 0 && ours_exp == ref_exp;
}

static void
tally_fail(struct tally *t, enum prop p, double v, const char *out)
{
    if (t->fail[p]++ == 0) {
        t->first[p] = bits_of(v);
        snprintf(t->first_out[p], sizeof t->first_out[p], "%s", out);
    }
}

/* Formats one finite v and records every property; expect may be NULL. */
static void
check_value(struct tally *t, double v, const char *expect)
{
    char buf[NUMFMT_BUFSIZE + 16], past[16];
    size_t n;

    memset(buf, 0x5a, sizeof buf);
    memset(past, 0x5a, sizeof past);
    n = numfmt_double(v, buf);
    t->count++;
    values_checked++;
    if (n == 0 || n > MAX_LEN || strlen(buf) != n ||
        memcmp(buf + NUMFMT_BUFSIZE, past, sizeof past) != 0) {
        tally_fail(t, PROP_LENGTH, v, "");
        return;
    }
    if (!reads_back(buf, v))
        tally_fail(t, PROP_ROUNDTRIP, v, buf);
    if (!is_json_number(buf) || !has_documented_layout(buf, v))
        tally_fail(t, PROP_JSON, v, buf);
    if (expect && strcmp(buf, expect) != 0)
        tally_fail(t, PROP_EXPECTED, v, buf);
    if (t->count % 10 == 0) {
        t->shortest_count++;
        if (!is_shortest(buf, v))
            tally_fail(t, PROP_SHORTEST, v, buf);
        if (!is_nearest(buf, v))
            tally_fail(t, PROP_NEAREST, v, buf);
    }
}

/* One CHECK per property for the family. */
static void
report(const struct tally *t)
{
    for (int p = 0; p < PROP_COUNT; p++) {
        CHECK(t->fail[p] == 0,
              "%s: %s failed for %ld of %ld values, first %a (bits %016" PRIx64
              ") -> \"%s\"",
              t->family, prop_names[p], t->fail[p],
              p == PROP_SHORTEST || p == PROP_NEAREST ? t->shortest_count
                                                      : t->count,
              double_of(t->first[p]), t->first[p], t->first_out[p]);
    }
}

/* Random bit patterns, every exponent including subnormals. */
static void
family_random_bits(long count)
{
    struct tally t = {.family = "random bits"};

    for (long i = 0; i < count; i++) {
        uint64_t b = rng_next();
        uint64_t be = rng_next() % 2047; /* 0 .. 2046: finite */

        b = (b & ~(UINT64_C(0x7ff) << 52)) | (be << 52);
        check_value(&t, double_of(b), NULL);
    }
    report(&t);
}

/* Uniform doubles in [0, 1) and [-1, 1), as coordinates are. */
static void
family_unit(long count)
{
    struct tally t = {.family = "uniform [0,1) and [-1,1)"};

    for (long i = 0; i < count; i++) {
        double u = rng_unit();

        check_value(&t, i % 2 ? u : 2.0 * u - 1.0, NULL);
    }
    report(&t);
}

/*
 * Values typed with 1-6 digits (0.0104, 3e-8, 125000): the output may not
 * have more significant digits than the input.
 */
static void
family_few_digits(long count)
{
    struct tally t = {.family = "few digits"};
    struct tally grow = {.family = "few digits stay few"};
    char in[64], out[NUMFMT_BUFSIZE];

    for (long i = 0; i < count; i++) {
        static const uint64_t limit[6] = {10,    100,    1000,
                                          10000, 100000, 1000000};
        uint64_t m = 1 + rng_next() % (limit[rng_next() % 6] - 1);
        int e =
            i % 2 ? (int)(rng_next() % 13) - 8 : (int)(rng_next() % 640) - 330;
        double v;

        snprintf(in, sizeof in, "%s%" PRIu64 "e%d", i % 3 ? "" : "-", m, e);
        v = strtod(in, NULL);
        if (v == 0.0 || !isfinite(v))
            continue;
        check_value(&t, v, NULL);
        numfmt_double(v, out);
        grow.count++;
        if (significant_digits(out) > significant_digits(in))
            tally_fail(&grow, PROP_EXPECTED, v, out);
    }
    report(&t);
    report(&grow);
}

/* Integers: below 2^53 exactly their %lld spelling, above round trip. */
static void
family_integers(long count)
{
    struct tally t = {.family = "integers"};
    char expect[32];

    for (long i = 0; i < count; i++) {
        int bits = 1 + (int)(rng_next() % 53);
        int64_t m = (int64_t)(rng_next() >> (64 - bits));

        if (i % 2)
            m = -m;
        if (m == 0)
            continue;
        snprintf(expect, sizeof expect, "%" PRId64, m);
        check_value(&t, (double)m, expect);
        check_value(&t, ldexp((double)(rng_next() >> 11), 10 + (int)(i % 60)),
                    NULL);
    }
    report(&t);
}

/* Every power of ten strtod can make, spelled "1e+300" or plain. */
static void
family_powers_of_ten(void)
{
    struct tally t = {.family = "powers of ten"};
    char in[32], expect[400];

    for (int e = -323; e <= 308; e++) {
        double v;

        snprintf(in, sizeof in, "1e%d", e);
        v = strtod(in, NULL);
        if (e < -5 || e > 15)
            snprintf(expect, sizeof expect, "1e%+03d", e);
        else if (e < 0)
            snprintf(expect, sizeof expect, "0.%0*d", -e, 1);
        else
            snprintf(expect, sizeof expect, "1%0*d", e, 0);
        if (e == 0)
            snprintf(expect, sizeof expect, "1");
        check_value(&t, v, expect);
        check_value(&t, nextafter(v, 0.0), NULL);
        check_value(&t, nextafter(v, HUGE_VAL), NULL);
        check_value(&t, -v, NULL);
    }
    report(&t);
}

/*
 * Every power of two and its neighbours: these are the doubles whose lower
 * neighbour is closer ("irregular" rounding interval).
 */
static void
family_powers_of_two(void)
{
    struct tally t = {.family = "powers of two"};

    for (int e = -1074; e <= 1023; e++) {
        double v = ldexp(1.0, e);

        check_value(&t, v, NULL);
        check_value(&t, -v, NULL);
        check_value(&t, nextafter(v, 0.0), NULL);
        if (e < 1023 || v < DBL_MAX)
            check_value(&t, nextafter(v, HUGE_VAL), NULL);
    }
    report(&t);
}

/* Random subnormals. */
static void
family_subnormals(long count)
{
    struct tally t = {.family = "subnormals"};

    for (long i = 0; i < count; i++) {
        uint64_t b = rng_next() & ((UINT64_C(1) << 52) - 1);

        if (b == 0)
            continue;
        check_value(&t, double_of(b | (rng_next() & (UINT64_C(1) << 63))),
                    NULL);
    }
    report(&t);
}

/*
 * Doubles c * 2^q with small negative q: many lie exactly halfway between
 * two shortest candidates, which exercises the ties-to-even choice.
 */
static void
family_ties(long count)
{
    struct tally t = {.family = "halfway ties"};

    for (long i = 0; i < count; i++) {
        uint64_t c = (UINT64_C(1) << 52) | (rng_next() >> 12);
        int q = -1 - (int)(rng_next() % 8);

        check_value(&t, ldexp((double)c, q), NULL);
    }
    report(&t);
}

/* Known spellings, including the examples in numfmt.h. */
static void
known_values(void)
{
    static const struct {
        double v;
        const char *s;
    } cases[] = {
        {0.0, "0"},
        {-0.0, "-0"},
        {0.1, "0.1"},
        {-2.5e-07, "-2.5e-07"},
        {1e300, "1e+300"},
        {0.001234, "0.001234"},
        {123.5, "123.5"},
        {0.0104, "0.0104"},
        {1.5e-07, "1.5e-07"},
        {1e-5, "0.00001"},
        {1.25e-5, "0.0000125"},
        {9.5e-6, "9.5e-06"},
        {1e15, "1000000000000000"},
        {1e16, "1e+16"},
        {123456789012345.6, "123456789012345.6"},
        {9007199254740993.0, "9007199254740992"},
        {123456789012345680.0, "1.2345678901234568e+17"},
        {DBL_MAX, "1.7976931348623157e+308"},
        {-DBL_MAX, "-1.7976931348623157e+308"},
        {DBL_MIN, "2.2250738585072014e-308"},
        {DBL_TRUE_MIN, "5e-324"},
        {DBL_EPSILON, "2.220446049250313e-16"},
        {1.0 / 3.0, "0.3333333333333333"},
        {2.0 / 3.0, "0.6666666666666666"},
        {0.3, "0.3"},
        {0.1 + 0.2, "0.30000000000000004"},
        {5e-310, "5e-310"},
        {-1.0, "-1"},
        {1e100, "1e+100"},
        {1.7e-100, "1.7e-100"},
    };
    char buf[NUMFMT_BUFSIZE];

    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        size_t n = numfmt_double(cases[i].v, buf);

        CHECK(strcmp(buf, cases[i].s) == 0 && n == strlen(cases[i].s),
              "%a: got \"%s\" (%zu), want \"%s\"", cases[i].v, buf, n,
              cases[i].s);
    }
}

/* inf and nan (any payload, either sign) give 0 and "". */
static void
non_finite(long count)
{
    char buf[NUMFMT_BUFSIZE];
    long bad = 0;
    uint64_t first = 0;

    for (long i = 0; i < count; i++) {
        uint64_t b = (UINT64_C(0x7ff) << 52) |
                     (rng_next() & UINT64_C(0x800fffffffffffff));

        if (i < 4) /* +inf, -inf, the default nan, its negation */
            b = (UINT64_C(0x7ff) << 52) | ((uint64_t)(i & 1) << 63) |
                ((uint64_t)(i >> 1) << 51);
        memset(buf, 'x', sizeof buf);
        if (numfmt_double(double_of(b), buf) != 0 || buf[0] != '\0') {
            if (bad++ == 0)
                first = b;
        }
    }
    CHECK(bad == 0,
          "%ld of %ld non-finite values not refused, first %016" PRIx64, bad,
          count, first);
    CHECK(numfmt_double(NAN, buf) == 0 && buf[0] == '\0', "NAN refused");
    CHECK(numfmt_double(-INFINITY, buf) == 0 && buf[0] == '\0', "-inf refused");
}

int
main(void)
{
    bool quick = getenv("CFACS_TEST_QUICK") != NULL;
    long scale = quick ? 1 : 10;

    known_values();
    non_finite(10000 * scale);
    family_random_bits(80000 * scale);
    family_unit(50000 * scale);
    family_few_digits(40000 * scale);
    family_integers(12000 * scale);
    family_subnormals(10000 * scale);
    family_ties(5000 * scale);
    family_powers_of_ten();
    family_powers_of_two();
    CHECK(values_checked >= (quick ? 200000 : 2000000),
          "%ld finite values checked", values_checked);
    return check_summary("test_numfmt");
}
