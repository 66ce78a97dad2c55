/*
 * numfmt.c - shortest round-trip formatting of doubles (see numfmt.h).
 *
 * Own implementation of the Schubfach idea (R. Giulietti, "The Schubfach
 * way to render doubles", 2020), derived and verified as described below;
 * no library and no code taken from elsewhere. Pure functions over const
 * tables: reentrant, no allocation, no locale, no global mutable state.
 *
 * Measured on the development machine (AMD EPYC VM, 2 cores, gcc 12 -O2)
 * with bench/bench_numfmt.c (1e6 airfoil-like values, median of 5 runs),
 * the two run back to back; the spread is load from other processes:
 *   libdouble-conversion 3.2.1 ToShortest via a C shim   89 - 138 ns/number
 *   this file                                             36 - 45 ns/number
 * The library misses the 60 ns goal, so it is not used. Output matched the
 * library's byte for byte on 4e8 values (random bit patterns over all
 * exponents, few-bit significands, uniform [0, 1)) in the same layout.
 *
 * The generated table at the end is 617 of this file's lines.
 */
#include "numfmt.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#if !defined(__SIZEOF_INT128__)
#error "numfmt.c needs unsigned __int128 (GCC or Clang on a 64-bit target)"
#endif

/*
 * The method. A finite nonzero |v| is c * 2^q with integer c < 2^53.
 * strtod maps back to v every real in the rounding interval
 *     R_v = [(c - 1/2) 2^q, (c + 1/2) 2^q],
 * closed when c is even and open when c is odd (round half to even); the
 * lower half-width is 2^q / 4 instead when c = 2^52 above the smallest
 * exponent ("irregular": the next double down is closer).
 *
 * Pick k = floor(log10(width of R_v)), so that in units of 10^k R_v is
 * between 1 and 10 long. Then R_v holds at most one multiple of 10 and at
 * least one of s = floor(v / 10^k) and s + 1. If it holds a multiple of 10,
 * that one, trailing zeros stripped, is the unique shortest string;
 * otherwise the shortest are the integers in R_v, and the nearest of s and
 * s + 1 that lies in R_v is chosen (ties to even).
 *
 * All of this needs W = C 2^q 10^-k for C = 4c and the two ends 4c +- 2
 * (4c - 1 when irregular), i.e. four times v and the ends of R_v in units
 * of 10^k, only as floor(W) and whether W is an integer.
 * Encoded as ro(W) = floor(W) | (W not integer), comparing ro(W) with an
 * even integer M gives exactly the order of W and M, which is all the
 * interval tests need (they compare with 4N, and with 4s + 2 for the
 * nearest choice).
 *
 * W is computed as the top 64 bits of the 192-bit product (C << h) * g(k),
 * where g(k) = floor(10^-k 2^(127 - floor(log2 10^-k))) + 1 has 128 bits
 * and h = q + floor(log2 10^-k) + 1 lies in 1..4. The product overshoots
 * W * 2^128 by less than C << h < 2^62, so
 *   - W integer     => low 128 bits < 2^62;
 *   - W not integer => low 128 bits >= 2^62, and the top word is floor(W),
 * provided no non-integer W lies within 2^-66 of an integer. That was
 * checked offline for every exponent q and every C < 2^55 + 2 with exact
 * rationals: by the best-approximation property of continued fractions
 * (for 0 < C < q_{n+1}, ||C a|| >= ||q_n a||) the distance is at least
 * 2^-65.44 (2^-12.9 for the three irregular C). The same script generated the
 * table below and checked the integer forms of floor(log10 2^q),
 * floor(log10(3/4 2^q)) and floor(log2 10^e) over their whole ranges.
 */

/* The log approximations below shift negative products right. */
_Static_assert((-1 >> 1) == -1, "arithmetic right shift of int required");

#define NUMFMT_K_MIN (-324) /* smallest k: floor(log10(2^-1074)) */
#define NUMFMT_K_MAX 292    /* largest k: floor(log10(2^971)) */

/* Plain decimal for leading-digit exponents in this range, see numfmt.h. */
#define NUMFMT_PLAIN_MIN (-5)
#define NUMFMT_PLAIN_MAX 15

/* g(k) for k = NUMFMT_K_MIN .. NUMFMT_K_MAX as {high word, low word}. */
static const uint64_t pow10_neg[NUMFMT_K_MAX - NUMFMT_K_MIN + 1][2];

/* "00" "01" ... "99": two digits at a time. */
static const char digit_pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536"
    "37383940414243444546474849505152535455565758596061626364656667686970717273"
    "7475767778798081828384858687888990919293949596979899";

/* A decimal candidate: the value digits * 10^exp10. */
struct decimal {
    uint64_t digits; /* significand, no trailing zeros after stripping */
    int exp10;       /* power of ten of the last digit */
};

/* floor(log10(2^q)), exact for |q| <= 1100 (checked offline). */
static int
floor_log10_pow2(int q)
{
    return (q * 315653) >> 20;
}

/* floor(log10(3/4 * 2^q)), exact for -1073 <= q <= 971 (checked offline). */
static int
floor_log10_three_quarters_pow2(int q)
{
    return (q * 315653 - 131008) >> 20;
}

/* floor(log2(10^e)), exact for |e| <= 400 (checked offline). */
static int
floor_log2_pow10(int e)
{
    return (e * 1741647) >> 19;
}

/*
 * ro(W) for W = x * g / 2^128: floor(W), with bit 0 set when W is not an
 * integer (the low 128 bits of the product reach 2^62, see above).
 */
__extension__ typedef unsigned __int128 numfmt_u128;

static uint64_t
scale_round_odd(const uint64_t g[2], uint64_t x)
{
    numfmt_u128 lo = (numfmt_u128)x * g[1];
    numfmt_u128 hi = (numfmt_u128)x * g[0];
    numfmt_u128 mid = (lo >> 64) + (uint64_t)hi;
    uint64_t top = (uint64_t)(hi >> 64) + (uint64_t)(mid >> 64);
    uint64_t inexact = ((uint64_t)mid | ((uint64_t)lo >> 62)) != 0;

    return top | inexact;
}

/* digits * 10^exp10 (digits nonzero) with the trailing zeros removed. */
static struct decimal
strip_zeros(uint64_t digits, int exp10)
{
    struct decimal d = {digits, exp10};

    while (d.digits % 100000000 == 0) {
        d.digits /= 100000000;
        d.exp10 += 8;
    }
    if (d.digits % 10000 == 0) {
        d.digits /= 10000;
        d.exp10 += 4;
    }
    if (d.digits % 100 == 0) {
        d.digits /= 100;
        d.exp10 += 2;
    }
    if (d.digits % 10 == 0) {
        d.digits /= 10;
        d.exp10 += 1;
    }
    return d;
}

/* R_v in units of 10^k / 4: its ends as ro(W), see the top of the file. */
struct interval {
    uint64_t lo;   /* ro(W) for the lower end */
    uint64_t hi;   /* ro(W) for the upper end */
    uint64_t open; /* 1 when the ends do not round to v (odd c), else 0 */
};

/* Whether the integer n, in units of 10^k, lies in r. */
static bool
interval_has(const struct interval *r, uint64_t n)
{
    return r->lo + r->open <= n << 2 && (n << 2) + r->open <= r->hi;
}

/*
 * The shortest decimal in R_v nearest to v = c * 2^q (c > 0), as described
 * at the top of the file. irregular: c == 2^52 above the smallest exponent.
 */
static struct decimal
shortest_decimal(uint64_t c, int q, bool irregular)
{
    int k =
        irregular ? floor_log10_three_quarters_pow2(q) : floor_log10_pow2(q);
    int h = q + floor_log2_pow10(-k) + 1;
    const uint64_t *g = pow10_neg[k - NUMFMT_K_MIN];
    uint64_t vb = scale_round_odd(g, (c << 2) << h);
    struct interval r = {
        scale_round_odd(g, ((c << 2) - 2 + irregular) << h),
        scale_round_odd(g, ((c << 2) + 2) << h),
        c & 1,
    };
    uint64_t s = vb >> 2;     /* floor(v / 10^k) */
    uint64_t u = s / 10 * 10; /* R_v holds at most one of u and u + 10 */
    bool s_in, t_in;

    if (interval_has(&r, u))
        return strip_zeros(u / 10, k + 1);
    if (interval_has(&r, u + 10))
        return strip_zeros(u / 10 + 1, k + 1);
    /* No multiple of 10: s or s + 1, neither ending in 0, lies in R_v. */
    s_in = interval_has(&r, s);
    t_in = interval_has(&r, s + 1);
    if (s_in && t_in) /* the nearer to v, W against 4s + 2; ties to even */
        t_in = vb > (s << 2) + 2 || (vb == (s << 2) + 2 && (s & 1));
    return (struct decimal){s + t_in, k};
}

/* Number of decimal digits of d, 1 <= d < 10^19. */
static int
count_digits(uint64_t d)
{
    static const uint64_t pow10[19] = {
        1u,
        10u,
        100u,
        1000u,
        10000u,
        100000u,
        1000000u,
        10000000u,
        100000000u,
        1000000000u,
        10000000000u,
        100000000000u,
        1000000000000u,
        10000000000000u,
        100000000000000u,
        1000000000000000u,
        10000000000000000u,
        100000000000000000u,
        1000000000000000000u,
    };
    /* 1233 / 4096 ~ log10(2): a guess that is exact or one too small. */
    int n = ((64 - __builtin_clzll(d)) * 1233) >> 12;

    return n + (d >= pow10[n]);
}

/* Writes exactly 8 digits of x < 10^8 to p. */
static void
write8(char *p, uint32_t x)
{
    uint32_t a = x / 10000, b = x % 10000;

    memcpy(p, digit_pairs + 2 * (a / 100), 2);
    memcpy(p + 2, digit_pairs + 2 * (a % 100), 2);
    memcpy(p + 4, digit_pairs + 2 * (b / 100), 2);
    memcpy(p + 6, digit_pairs + 2 * (b % 100), 2);
}

/* Writes the n digits of d (n == count_digits(d) <= 17) to p[0..n). */
static void
write_digits(char *p, uint64_t d, int n)
{
    char *e = p + n;
    uint32_t r;

    if (d >= 100000000) {
        write8(e - 8, (uint32_t)(d % 100000000));
        d /= 100000000;
        e -= 8;
    }
    r = (uint32_t)d; /* < 10^9 */
    while (r >= 100) {
        e -= 2;
        memcpy(e, digit_pairs + 2 * (r % 100), 2);
        r /= 100;
    }
    if (r >= 10)
        memcpy(e - 2, digit_pairs + 2 * r, 2);
    else
        e[-1] = (char)('0' + r);
}

/*
 * Lays out d (n digits, leading-digit exponent x) at p in the form chosen
 * by numfmt.h; returns the number of characters written.
 */
static size_t
layout(char *p, const struct decimal *d, int n, int x)
{
    if (x < NUMFMT_PLAIN_MIN || x > NUMFMT_PLAIN_MAX) {
        /* d[.ddd]e-XX: digits at p + 1, then the first moves before '.' */
        size_t len = (size_t)n + (n > 1);
        unsigned ax = (unsigned)(x < 0 ? -x : x);

        write_digits(p + 1, d->digits, n);
        p[0] = p[1];
        p[1] = '.';
        p[len] = 'e';
        p[len + 1] = x < 0 ? '-' : '+';
        if (ax >= 100) {
            p[len + 2] = (char)('0' + ax / 100);
            len++;
            ax %= 100;
        }
        memcpy(p + len + 2, digit_pairs + 2 * ax, 2);
        return len + 4;
    }
    if (x < 0) {
        /* 0.000ddd */
        size_t zeros = (size_t)(-x);

        memset(p, '0', zeros + 1);
        p[1] = '.';
        write_digits(p + zeros + 1, d->digits, n);
        return zeros + 1 + (size_t)n;
    }
    if (d->exp10 >= 0) {
        /* ddd000 */
        write_digits(p, d->digits, n);
        memset(p + n, '0', (size_t)d->exp10);
        return (size_t)(n + d->exp10);
    }
    /* ddd.ddd: x + 1 digits move one place left to make room for '.' */
    write_digits(p + 1, d->digits, n);
    memmove(p, p + 1, (size_t)x + 1);
    p[x + 1] = '.';
    return (size_t)n + 1;
}

size_t
numfmt_double(double v, char *buf)
{
    uint64_t bits, c;
    int be, q, n;
    struct decimal d;
    char *p = buf;

    memcpy(&bits, &v, sizeof bits);
    be = (int)(bits >> 52) & 0x7ff;
    c = bits & ((UINT64_C(1) << 52) - 1);
    if (be == 0x7ff) {
        buf[0] = '\0'; /* inf and nan have no JSON spelling */
        return 0;
    }
    if (bits >> 63)
        *p++ = '-';
    if (be == 0 && c == 0) {
        p[0] = '0';
        p[1] = '\0';
        return (size_t)(p - buf) + 1;
    }
    if (be == 0) {
        q = -1074; /* subnormal */
    } else {
        q = be - 1075;
        c |= UINT64_C(1) << 52;
    }
    d = shortest_decimal(c, q, c == UINT64_C(1) << 52 && be > 1);
    n = count_digits(d.digits);
    p += layout(p, &d, n, d.exp10 + n - 1);
    *p = '\0';
    return (size_t)(p - buf);
}

/* g(k) = floor(10^-k 2^(127 - floor(log2 10^-k))) + 1, k = -324 .. 292,
 * generated and checked by the offline script described at the top. */
static const uint64_t pow10_neg[NUMFMT_K_MAX - NUMFMT_K_MIN + 1][2] = {
    {0x9e19db92b4e31ba9, 0x6c07a2c26a8346d2},
    {0xfcf62c1dee382c42, 0x46729e03dd9ed7b6},
    {0xca5e89b18b602368, 0x385bb19cb14bdfc5},
    {0xa1e53af46f801c53, 0x60495ae3c1097fd1},
    {0x81842f29f2cce375, 0xe6a1158300d46641}, /* k = -320 */
    {0xcf39e50feae16bef, 0xd768226b34870a01},
    {0xa5c7ea73224deff3, 0x12b9b522906c0801},
    {0x849feec281d7f328, 0xdbc7c41ba6bcd334},
    {0xd433179d9c8cb841, 0x5fa60692a46151ec},
    {0xa9c2794ae3a3c69a, 0xb2eb3875504ddb23},
    {0x87cec76f1c830548, 0x8f2293910d0b15b6},
    {0xd94ad8b1c7380874, 0x18375281ae7822bd},
    {0xadd57a27d29339f6, 0x79c5db9af1f9b564},
    {0x8b112e86420f6191, 0xfb04afaf27faf783},
    {0xde81e40a034bcf4f, 0xf8077f7ea65e58d2}, /* k = -310 */
    {0xb201833b35d63f73, 0x2cd2cc6551e513db},
    {0x8e679c2f5e44ff8f, 0x570f09eaa7ea7649},
    {0xe3d8f9e563a198e5, 0x58180fddd97723a7},
    {0xb6472e511c81471d, 0xe0133fe4adf8e953},
    {0x91d28b7416cdd27e, 0x4cdc331d57fa5442},
    {0xe950df20247c83fd, 0x47c6b82ef32a206a},
    {0xbaa718e68396cffd, 0xd30560258f54e6bb},
    {0x95527a5202df0ccb, 0x0f37801e0c43ebc9},
    {0xeeea5d5004981478, 0x1858ccfce06cac75},
    {0xbf21e44003acdd2c, 0xe0470a63e6bd56c4}, /* k = -300 */
    {0x98e7e9cccfbd7dbd, 0x8038d51cb897789d},
    {0xf4a642e14c6262c8, 0xcd27bb612758c0fb},
    {0xc3b8358109e84f07, 0x0a862f80ec4700c9},
    {0x9c935e00d4b9d8d2, 0x6ed1bf9a569f33d4},
    {0xfa856334878fc150, 0xb14f98f6f0feb952},
    {0xc86ab5c39fa63440, 0x8dd9472bf3fefaa8},
    {0xa0555e361951c366, 0xd7e105bcc3326220},
    {0x80444b5e7aa7cf85, 0x7980d163cf5b81b4},
    {0xcd3a1230c43fb26f, 0x28ce1bd2e55f35ec},
    {0xa42e74f3d032f525, 0xba3e7ca8b77f5e56}, /* k = -290 */
    {0x83585d8fd9c25db7, 0xc831fd53c5ff7eac},
    {0xd226fc195c6a2f8c, 0x73832eec6fff3112},
    {0xa81f301449ee8c70, 0x5c68f256bfff5a75},
    {0x867f59a9d4bed6c0, 0x49ed8eabcccc485e},
    {0xd732290fbacaf133, 0xa97c177947ad4096},
    {0xac2820d9623bf429, 0x546345fa9fbdcd45},
    {0x89b9b3e11b6329ba, 0xa9e904c87fcb0a9e},
    {0xdc5c5301c56b75f7, 0x7641a140cc7810fc},
    {0xb049dc016abc5e5f, 0x91ce1a9a3d2cda63},
    {0x8d07e33455637eb2, 0xdb0b487b6423e1e9}, /* k = -280 */
    {0xe1a63853bbd26451, 0x5e7873f8a0396974},
    {0xb484f9dc9641e9da, 0xb1f9f660802dedf7},
    {0x906a617d450187e2, 0x27fb2b80668b24c6},
    {0xe7109bfba19c0c9d, 0x0cc512670a783ad5},
    {0xb8da1662e7b00a17, 0x3d6a751f3b936244},
    {0x93e1ab8252f33b45, 0xcabb90e5c942b504},
    {0xec9c459d51852ba2, 0xddf8e7d60ed1219f},
    {0xbd49d14aa79dbc82, 0x4b2d8644d8a74e19},
    {0x976e41088617ca01, 0xd5be0503e085d814},
    {0xf24a01a73cf2dccf, 0xbc633b39673c8ced}, /* k = -270 */
    {0xc1d4ce1f63f57d72, 0xfd1c2f611f63a3f1},
    {0x9b10a4e5e9913128, 0xca7cf2b4191c8327},
    {0xf81aa16fdc1b81da, 0xdd94b7868e94050b},
    {0xc67bb4597ce2ce48, 0xb143c6053edcd0d6},
    {0x9ec95d1463e8a506, 0xf4363804324a40ab},
    {0xfe0efb53d30dd4d7, 0xed238cd383aa0111},
    {0xcb3f2f7642717713, 0x241c70a936219a74},
    {0xa298f2c501f45f42, 0x8349f3ba91b47b90},
    {0x8213f56a67f6b29b, 0x9c3b29620e29fc74},
    {0xd01fef10a657842c, 0x2d2b7569b0432d86}, /* k = -260 */
    {0xa67ff273b8460356, 0x8a892abaf368f138},
    {0x8533285c936b35de, 0xd53a88958f872760},
    {0xd51ea6fa85785631, 0x552a74227f3ea566},
    {0xaa7eebfb9df9de8d, 0xddbb901b98feeab8},
    {0x8865899617fb1871, 0x7e2fa67c7a658893},
    {0xda3c0f568cc4f3e8, 0xc9e5d72d90a2741f},
    {0xae9672aba3d0c320, 0xa184ac2473b529b2},
    {0x8bab8eefb6409c1a, 0x1ad089b6c2f7548f},
    {0xdf78e4b2bd342cf6, 0x914da9246b255417},
    {0xb2c71d5bca9023f8, 0x743e20e9ef511013}, /* k = -250 */
    {0x8f05b1163ba6832d, 0x29cb4d87f2a7400f},
    {0xe4d5e82392a40515, 0x0fabaf3feaa5334b},
    {0xb7118682dbb66a77, 0x3fbc8c33221dc2a2},
    {0x92746b9be2f8552c, 0x32fd3cf5b4e49bb5},
    {0xea53df5fd18d5513, 0x84c86189216dc5ee},
    {0xbb764c4ca7a4440f, 0x9d6d1ad41abe37f2},
    {0x95f83d0a1fb69cd9, 0x4abdaf101564f98f},
    {0xeff394dcff8a948e, 0xddfc4b4cef07f5b1},
    {0xbff610b0cc6edd3f, 0x17fd090a58d32af4},
    {0x9991a6f3d6bf1765, 0xacca6da1e0a8ef2a}, /* k = -240 */
    {0xf5b5d7ec8acb58a2, 0xae10af696774b1dc},
    {0xc491798a08a2ad4e, 0xf1a6f2bab92a27e3},
    {0x9d412e0806e88aa5, 0x8e1f289560ee864f},
    {0xfb9b7cd9a4a7443c, 0x169840ef017da3b2},
    {0xc94930ae1d529cfc, 0xdee033f26797b628},
    {0xa1075a24e4421730, 0xb24cf65b8612f820},
    {0x80d2ae83e9ce78f3, 0xc1d72b7c6b42601a},
    {0xce1de40642e3f4b9, 0x36251260ab9d668f},
    {0xa4e4b66b68b65d60, 0xf81da84d56178540},
    {0x83ea2b892091e44d, 0x934aed0aab460433}, /* k = -230 */
    {0xd31045a8341ca07c, 0x1ede48111209a051},
    {0xa8d9d1535ce3b396, 0x7f1839a741a14d0e},
    {0x8714a775e3e95c78, 0x65acfaec34810a72},
    {0xd8210befd30efa5a, 0x3c47f7e05401aa4f},
    {0xace73cbfdc0bfb7b, 0x636cc64d1001550c},
    {0x8a5296ffe33cc92f, 0x82bd6b70d99aaa70},
    {0xdd50f1996b947518, 0xd12f124e28f7771a},
    {0xb10d8e1456105dad, 0x7425a83e872c5f48},
    {0x8da471a9de737e24, 0x5ceaecfed289e5d3},
    {0xe2a0b5dc971f303a, 0x2e44ae64840fd61e}, /* k = -220 */
    {0xb54d5e4a127f59c8, 0x2503beb6d00cab4c},
    {0x910ab1d4db9914a0, 0x1d9c9892400a22a3},
    {0xe8111c87c5c1ba99, 0xc8fa8db6ccdd0438},
    {0xb9a74a0637ce2ee1, 0x6d953e2bd7173693},
    {0x9485d4d1c63e8be7, 0x8addcb5645ac2ba9},
    {0xeda2ee1c7064130c, 0x1162def06f79df74},
    {0xbe1bf1b059e9a8d6, 0x744f18c0592e4c5d},
    {0x98165af37b2153de, 0xc3727a337a8b704b},
    {0xf356f7ebf83552fe, 0x0583f6b8c4124d44},
    {0xc2abf989935ddbfe, 0x6acff893d00ea436}, /* k = -210 */
    {0x9bbcc7a142b17ccb, 0x88a66076400bb692},
    {0xf92e0c3537826145, 0xa7709a56ccdf8a83},
    {0xc75809c42c684dd1, 0x52c07b78a3e60869},
    {0x9f79a169bd203e41, 0x0f0062c6e984d387},
    {0xff290242c83396ce, 0x7e67047175a15272},
    {0xcc20ce9bd35c78a5, 0x31ec038df7b441f5},
    {0xa34d721642b06084, 0x27f002d7f95d0191},
    {0x82a45b450226b39c, 0xecc0024661173474},
    {0xd106f86e69d785c7, 0xe13336d701beba53},
    {0xa738c6bebb12d16c, 0xb428f8ac016561dc}, /* k = -200 */
    {0x85c7056562757456, 0xf6872d5667844e4a},
    {0xd60b3bd56a5586f1, 0x8a71e223d8d3b075},
    {0xab3c2fddeeaad25a, 0xd527e81cad7626c4},
    {0x88fcf317f22241e2, 0x441fece3bdf81f04},
    {0xdb2e51bfe9d0696a, 0x06997b05fcc0319f},
    {0xaf58416654a6babb, 0x387ac8d1970027b3},
    {0x8c469ab843b89562, 0x93956d7478ccec8f},
    {0xe070f78d3927556a, 0x85bbe253f47b1418},
    {0xb38d92d760ec4455, 0x37c981dcc395a9ad},
    {0x8fa475791a569d10, 0xf96e017d694487bd}, /* k = -190 */
    {0xe5d3ef282a242e81, 0x8f1668c8a86da5fb},
    {0xb7dcbf5354e9bece, 0x0c11ed6d538aeb30},
    {0x9316ff75dd87cbd8, 0x09a7f12442d588f3},
    {0xeb57ff22fc0c7959, 0xa90cb506d155a7eb},
    {0xbc4665b596706114, 0x873d5d9f0dde1fef},
    {0x969eb7c47859e743, 0x9f644ae5a4b1b326},
    {0xf0fdf2d3f3c30b9f, 0x656d44a2a11c51d6},
    {0xc0cb28a98fcf3c7f, 0x84576a1bb416a7de},
    {0x9a3c2087a63f6399, 0x36ac54e2f678864c},
    {0xf6c69a72a3989f5b, 0x8aad549e57273d46}, /* k = -180 */
    {0xc56baec21c7a1916, 0x088aaa1845b8fdd1},
    {0x9defbf01b061adab, 0x3a0888136afa64a8},
    {0xfcb2cb35e702af78, 0x5cda735244c3d43f},
    {0xca28a291859bbf93, 0x7d7b8f7503cfdcff},
    {0xa1ba1ba79e1632dc, 0x6462d92a69731733},
    {0x8161afb94b44f57d, 0x1d1be0eebac278f6},
    {0xcf02b2c21207ef2e, 0x94f967e45e03f4bc},
    {0xa59bc234db398c25, 0x43fab9837e699096},
    {0x847c9b5d7c2e09b7, 0x69956135febada12},
    {0xd3fa922f2d1675f2, 0x42889b8997915ce9}, /* k = -170 */
    {0xa99541bf57452b28, 0x353a1607ac744a54},
    {0x87aa9aff79042286, 0x90fb44d2f05d0843},
    {0xd910f7ff28069da4, 0x1b2ba1518094da05},
    {0xada72ccc20054ae9, 0xaf561aa79a10ae6b},
    {0x8aec23d680043bee, 0x25de7bb9480d5855},
    {0xde469fbd99a05fe3, 0x6fca5f8ed9aef3bc},
    {0xb1d219647ae6b31c, 0x596eb2d8ae258fc9},
    {0x8e41ade9fbebc27d, 0x14588f13be847308},
    {0xe39c49765fdf9d94, 0xed5a7e85fda0b80c},
    {0xb616a12b7fe617aa, 0x577b986b314d600a}, /* k = -160 */
    {0x91abb422ccb812ee, 0xac62e055c10ab33b},
    {0xe912b9d1478ceb17, 0x7a37cd5601aab85e},
    {0xba756174393d88df, 0x94f971119aeef9e5},
    {0x952ab45cfa97a0b2, 0xdd945a747bf26184},
    {0xeeaaba2e5dbf6784, 0x95ba2a53f983cf39},
    {0xbeeefb584aff8603, 0xaafb550ffacfd8fb},
    {0x98bf2f79d5993802, 0xef2f773ffbd97a62},
    {0xf46518c2ef5b8cd1, 0x7eb258665fc25d6a},
    {0xc38413cf25e2d70d, 0xfef5138519684abb},
    {0x9c69a97284b578d7, 0xff2a760414536efc}, /* k = -150 */
    {0xfa42a8b73abbf48c, 0xcb772339ba1f17fa},
    {0xc83553c5c8965d3d, 0x6f92829494e5acc8},
    {0xa02aa96b06deb0fd, 0xf2db9baa10b7bd6d},
    {0x802221226be55a64, 0xc2494954da2c978a},
    {0xcd036837130890a1, 0x36dba887c37a8c10},
    {0xa402b9c5a8d3a6e7, 0x5f16206c9c6209a7},
    {0x8335616aed761f1f, 0x7f44e6bd49e807b9},
    {0xd1ef0244af2364ff, 0x3207d795430cd927},
    {0xa7f26836f282b732, 0x8e6cac7768d7141f},
    {0x865b86925b9bc5c2, 0x0b8a2392ba45a9b3}, /* k = -140 */
    {0xd6f8d7509292d603, 0x45a9d2845d3c42b7},
    {0xabfa45da0edbde69, 0x0487db9d17636893},
    {0x899504ae72497eba, 0x6a06494a791c53a9},
    {0xdc21a1171d42645d, 0x76707543f4fa1f74},
    {0xb01ae745b101e9e4, 0x5ec05dcff72e7f90},
    {0x8ce2529e2734bb1d, 0x1899e4a65f58660d},
    {0xe16a1dc9d8545e94, 0xf4296dd6fef3d67b},
    {0xb454e4a179dd1877, 0x29babe4598c311fc},
    {0x9043ea1ac7e41392, 0x87c89837ad68db30},
    {0xe6d3102ad96cec1d, 0xa60dc059157491e6}, /* k = -130 */
    {0xb8a8d9bbe123f017, 0xb80b0047445d4185},
    {0x93ba47c980e98cdf, 0xc66f336c36b10138},
    {0xec5d3fa8ce427aff, 0xa3e51f138ab4cebf},
    {0xbd176620a501fbff, 0xb650e5a93bc3d899},
    {0x9745eb4d50ce6332, 0xf840b7ba963646e1},
    {0xf209787bb47d6b84, 0xc0678c5dbd23a49b},
    {0xc1a12d2fc3978937, 0x0052d6b1641c83af},
    {0x9ae757596946075f, 0x3375788de9b06959},
    {0xf7d88bc24209a565, 0x1f225a7ca91a4227},
    {0xc646d63501a1511d, 0xb281e1fd541501b9}, /* k = -120 */
    {0x9e9f11c4014dda7e, 0x2867e7fddcdd9afb},
    {0xfdcb4fa002162a63, 0x73d9732fc7c8f7f7},
    {0xcb090c8001ab551c, 0x5cadf5bfd3072cc6},
    {0xa26da3999aef7749, 0xe3be5e330f38f09e},
    {0x81f14fae158c5f6e, 0x4fcb7e8f3f60c07f},
    {0xcfe87f7cef46ff16, 0xe612641865679a64},
    {0xa6539930bf6bff45, 0x84db8346b786151d},
    {0x850fadc09923329e, 0x03e2cf6bc604ddb1},
    {0xd4e5e2cdc1d1ea96, 0x6c9e18ac7007c91b},
    {0xaa51823e34a7eede, 0xbd4b46f0599fd416}, /* k = -110 */
    {0x884134fe908658b2, 0x3109058d147fdcde},
    {0xda01ee641a708de9, 0xe80e6f4820cc9496},
    {0xae67f1e9aec07187, 0xecd8590680a3aa12},
    {0x8b865b215899f46c, 0xbd79e0d20082ee75},
    {0xdf3d5e9bc0f653e1, 0x2f2967b66737e3ee},
    {0xb2977ee300c50fe7, 0x58edec91ec2cb658},
    {0x8edf98b59a373fec, 0x4724bd4189bd5ead},
    {0xe498f455c38b997a, 0x0b6dfb9c0f956448},
    {0xb6e0c377cfa2e12e, 0x6f8b2fb00c77836d},
    {0x924d692ca61be758, 0x593c2626705f9c57}, /* k = -100 */
    {0xea1575143cf97226, 0xf52d09d71a3293be},
    {0xbb445da9ca61281f, 0x2a8a6e45ae8edc98},
    {0x95d04aee3b80ece5, 0xbba1f1d158724a13},
    {0xefb3ab16c59b14a2, 0xc5cfe94ef3ea101f},
    {0xbfc2ef456ae276e8, 0x9e3fedd8c321a67f},
    {0x9968bf6abbe85f20, 0x7e998b13cf4e1ecc},
    {0xf5746577930d6500, 0xca8f44ec7ee3647a},
    {0xc45d1df942711d9a, 0x3ba5d0bd324f8395},
    {0x9d174b2dcec0e47b, 0x62eb0d64283f9c77},
    {0xfb5878494ace3a5f, 0x04ab48a04065c724}, /* k = -90 */
    {0xc913936dd571c84c, 0x03bc3a19cd1e38ea},
    {0xa0dc75f1778e39d6, 0x696361ae3db1c722},
    {0x80b05e5ac60b6178, 0x544f8158315b05b5},
    {0xcde6fd5e09abcf26, 0xed4c0226b55e6f87},
    {0xa4b8cab1a1563f52, 0x577001b891185939},
    {0x83c7088e1aab65db, 0x792667c6da79e0fb},
    {0xd2d80db02aabd62b, 0xf50a3fa490c30191},
    {0xa8acd7c0222311bc, 0xc40832ea0d68ce0d},
    {0x86f0ac99b4e8dafd, 0x69a028bb3ded71a4},
    {0xd7e77a8f87daf7fb, 0xdc33745ec97be907}, /* k = -80 */
    {0xacb92ed9397bf996, 0x49c2c37f07965405},
    {0x8a2dbf142dfcc7ab, 0x6e3569326c784338},
    {0xdd15fe86affad912, 0x49ef0eb713f39ebf},
    {0xb0de65388cc8ada8, 0x3b25a55f43294bcc},
    {0x8d7eb76070a08aec, 0xfc1e1de5cf543ca3},
    {0xe264589a4dcdab14, 0xc696963c7eed2dd2},
    {0xb51d13aea4a488dd, 0x6babab6398bdbe42},
    {0x90e40fbeea1d3a4a, 0xbc8955e946fe31ce},
    {0xe7d34c64a9c85d44, 0x60dbbca87196b617},
    {0xb975d6b6ee39e436, 0xb3e2fd538e122b45}, /* k = -70 */
    {0x945e455f24fb1cf8, 0x8fe8caa93e74ef6b},
    {0xed63a231d4c4fb27, 0x4ca7aaa863ee4bde},
    {0xbde94e8e43d0c8ec, 0x3d52eeed1cbea318},
    {0x97edd871cfda3a56, 0x97758bf0e3cbb5ad},
    {0xf316271c7fc3908a, 0x8bef464e3945ef7b},
    {0xc2781f49ffcfa6d5, 0x3cbf6b71c76b25fc},
    {0x9b934c3b330c8577, 0x63cc55f49f88eb30},
    {0xf8ebad2b84e0d58b, 0xd2e0898765a7deb3},
    {0xc722f0ef9d80aad6, 0x424d3ad2b7b97ef6},
    {0x9f4f2726179a2245, 0x01d762422c946591}, /* k = -60 */
    {0xfee50b7025c36a08, 0x02f236d04753d5b5},
    {0xcbea6f8ceb02bb39, 0x9bf4f8a69f764491},
    {0xa321f2d7226895c7, 0xaff72d52192b6a0e},
    {0x82818f1281ed449f, 0xbff8f10e7a8921a5},
    {0xd0cf4b50cfe20765, 0xfff4b4e3f741cf6e},
    {0xa70c3c40a64e6c51, 0x999090b65f67d925},
    {0x85a36366eb71f041, 0x47a6da2b7f864751},
    {0xd5d238a4abe98068, 0x72a4904598d6d881},
    {0xab0e93b6efee0053, 0x8eea0d047a457a01},
    {0x88d8762bf324cd0f, 0xa5880a69fb6ac801}, /* k = -50 */
    {0xdaf3f04651d47b4c, 0x3c0cdd765f114001},
    {0xaf298d050e4395d6, 0x9670b12b7f410001},
    {0x8c213d9da502de45, 0x4526f422cc340001},
    {0xe0352f62a19e306e, 0xd50b2037ad200001},
    {0xb35dbf821ae4f38b, 0xdda2802c8a800001},
    {0x8f7e32ce7bea5c6f, 0xe4820023a2000001},
    {0xe596b7b0c643c719, 0x6d9ccd05d0000001},
    {0xb7abc627050305ad, 0xf14a3d9e40000001},
    {0x92efd1b8d0cf37be, 0x5aa1cae500000001},
    {0xeb194f8e1ae525fd, 0x5dcfab0800000001}, /* k = -40 */
    {0xbc143fa4e250eb31, 0x17d955a000000001},
    {0x96769950b50d88f4, 0x1314448000000001},
    {0xf0bdc21abb48db20, 0x1e86d40000000001},
    {0xc097ce7bc90715b3, 0x4b9f100000000001},
    {0x9a130b963a6c115c, 0x3c7f400000000001},
    {0xf684df56c3e01bc6, 0xc732000000000001},
    {0xc5371912364ce305, 0x6c28000000000001},
    {0x9dc5ada82b70b59d, 0xf020000000000001},
    {0xfc6f7c4045812296, 0x4d00000000000001},
    {0xc9f2c9cd04674ede, 0xa400000000000001}, /* k = -30 */
    {0xa18f07d736b90be5, 0x5000000000000001},
    {0x813f3978f8940984, 0x4000000000000001},
    {0xcecb8f27f4200f3a, 0x0000000000000001},
    {0xa56fa5b99019a5c8, 0x0000000000000001},
    {0x84595161401484a0, 0x0000000000000001},
    {0xd3c21bcecceda100, 0x0000000000000001},
    {0xa968163f0a57b400, 0x0000000000000001},
    {0x878678326eac9000, 0x0000000000000001},
    {0xd8d726b7177a8000, 0x0000000000000001},
    {0xad78ebc5ac620000, 0x0000000000000001}, /* k = -20 */
    {0x8ac7230489e80000, 0x0000000000000001},
    {0xde0b6b3a76400000, 0x0000000000000001},
    {0xb1a2bc2ec5000000, 0x0000000000000001},
    {0x8e1bc9bf04000000, 0x0000000000000001},
    {0xe35fa931a0000000, 0x0000000000000001},
    {0xb5e620f480000000, 0x0000000000000001},
    {0x9184e72a00000000, 0x0000000000000001},
    {0xe8d4a51000000000, 0x0000000000000001},
    {0xba43b74000000000, 0x0000000000000001},
    {0x9502f90000000000, 0x0000000000000001}, /* k = -10 */
    {0xee6b280000000000, 0x0000000000000001},
    {0xbebc200000000000, 0x0000000000000001},
    {0x9896800000000000, 0x0000000000000001},
    {0xf424000000000000, 0x0000000000000001},
    {0xc350000000000000, 0x0000000000000001},
    {0x9c40000000000000, 0x0000000000000001},
    {0xfa00000000000000, 0x0000000000000001},
    {0xc800000000000000, 0x0000000000000001},
    {0xa000000000000000, 0x0000000000000001},
    {0x8000000000000000, 0x0000000000000001}, /* k = 0 */
    {0xcccccccccccccccc, 0xcccccccccccccccd},
    {0xa3d70a3d70a3d70a, 0x3d70a3d70a3d70a4},
    {0x83126e978d4fdf3b, 0x645a1cac083126ea},
    {0xd1b71758e219652b, 0xd3c36113404ea4a9},
    {0xa7c5ac471b478423, 0x0fcf80dc33721d54},
    {0x8637bd05af6c69b5, 0xa63f9a49c2c1b110},
    {0xd6bf94d5e57a42bc, 0x3d32907604691b4d},
    {0xabcc77118461cefc, 0xfdc20d2b36ba7c3e},
    {0x89705f4136b4a597, 0x31680a88f8953031},
    {0xdbe6fecebdedd5be, 0xb573440e5a884d1c}, /* k = 10 */
    {0xafebff0bcb24aafe, 0xf78f69a51539d749},
    {0x8cbccc096f5088cb, 0xf93f87b7442e45d4},
    {0xe12e13424bb40e13, 0x2865a5f206b06fba},
    {0xb424dc35095cd80f, 0x538484c19ef38c95},
    {0x901d7cf73ab0acd9, 0x0f9d37014bf60a11},
    {0xe69594bec44de15b, 0x4c2ebe687989a9b4},
    {0xb877aa3236a4b449, 0x09befeb9fad487c3},
    {0x9392ee8e921d5d07, 0x3aff322e62439fd0},
    {0xec1e4a7db69561a5, 0x2b31e9e3d06c32e6},
    {0xbce5086492111aea, 0x88f4bb1ca6bcf585}, /* k = 20 */
    {0x971da05074da7bee, 0xd3f6fc16ebca5e04},
    {0xf1c90080baf72cb1, 0x5324c68b12dd6339},
    {0xc16d9a0095928a27, 0x75b7053c0f178294},
    {0x9abe14cd44753b52, 0xc4926a9672793543},
    {0xf79687aed3eec551, 0x3a83ddbd83f52205},
    {0xc612062576589dda, 0x95364afe032a819e},
    {0x9e74d1b791e07e48, 0x775ea264cf55347e},
    {0xfd87b5f28300ca0d, 0x8bca9d6e188853fd},
    {0xcad2f7f5359a3b3e, 0x096ee45813a04331},
    {0xa2425ff75e14fc31, 0xa1258379a94d028e}, /* k = 30 */
    {0x81ceb32c4b43fcf4, 0x80eacf948770ced8},
    {0xcfb11ead453994ba, 0x67de18eda5814af3},
    {0xa6274bbdd0fadd61, 0xecb1ad8aeacdd58f},
    {0x84ec3c97da624ab4, 0xbd5af13bef0b113f},
    {0xd4ad2dbfc3d07787, 0x955e4ec64b44e865},
    {0xaa242499697392d2, 0xdde50bd1d5d0b9ea},
    {0x881cea14545c7575, 0x7e50d64177da2e55},
    {0xd9c7dced53c72255, 0x96e7bd358c904a22},
    {0xae397d8aa96c1b77, 0xabec975e0a0d081b},
    {0x8b61313bbabce2c6, 0x2323ac4b3b3da016}, /* k = 40 */
    {0xdf01e85f912e37a3, 0x6b6c46dec52f6689},
    {0xb267ed1940f1c61c, 0x55f038b237591ed4},
    {0x8eb98a7a9a5b04e3, 0x77f3608e92adb243},
    {0xe45c10c42a2b3b05, 0x8cb89a7db77c506b},
    {0xb6b00d69bb55c8d1, 0x3d607b97c5fd0d23},
    {0x9226712162ab070d, 0xcab3961304ca70e9},
    {0xe9d71b689dde71af, 0xaab8f01e6e10b4a7},
    {0xbb127c53b17ec159, 0x5560c018580d5d53},
    {0x95a8637627989aad, 0xdde7001379a44aa9},
    {0xef73d256a5c0f77c, 0x963e66858f6d4441}, /* k = 50 */
    {0xbf8fdb78849a5f96, 0xde98520472bdd034},
    {0x993fe2c6d07b7fab, 0xe546a8038efe402a},
    {0xf53304714d9265df, 0xd53dd99f4b3066a9},
    {0xc428d05aa4751e4c, 0xaa97e14c3c26b887},
    {0x9ced737bb6c4183d, 0x55464dd69685606c},
    {0xfb158592be068d2e, 0xeed6e2f0f0d56713},
    {0xc8de047564d20a8b, 0xf245825a5a445276},
    {0xa0b19d2ab70e6ed6, 0x5b6aceaeae9d0ec5},
    {0x808e17555f3ebf11, 0xe2bbd88bbee40bd1},
    {0xcdb02555653131b6, 0x3792f412cb06794e}, /* k = 60 */
    {0xa48ceaaab75a8e2b, 0x5fa8c3423c052dd8},
    {0x83a3eeeef9153e89, 0x1953cf68300424ad},
    {0xd29fe4b18e88640e, 0x8eec7f0d19a03aae},
    {0xa87fea27a539e9a5, 0x3f2398d747b36225},
    {0x86ccbb52ea94baea, 0x98e947129fc2b4ea},
    {0xd7adf884aa879177, 0x5b0ed81dcc6abb10},
    {0xac8b2d36eed2dac5, 0xe272467e3d222f40},
    {0x8a08f0f8bf0f156b, 0x1b8e9ecb641b5900},
    {0xdcdb1b2798182244, 0xf8e431456cf88e66},
    {0xb0af48ec79ace837, 0x2d835a9df0c6d852}, /* k = 70 */
    {0x8d590723948a535f, 0x579c487e5a38ad0f},
    {0xe2280b6c20dd5232, 0x25c6da63c38de1b1},
    {0xb4ecd5f01a4aa828, 0x1e38aeb6360b1af4},
    {0x90bd77f3483bb9b9, 0xb1c6f22b5e6f48c3},
    {0xe7958cb87392c2c2, 0xb60b1d1230b20e05},
    {0xb94470938fa89bce, 0xf808e40e8d5b3e6a},
    {0x9436c0760c86e30b, 0xf9a0b6720aaf6522},
    {0xed246723473e3813, 0x290123e9aab23b69},
    {0xbdb6b8e905cb600f, 0x5400e987bbc1c921},
    {0x97c560ba6b0919a5, 0xdccd879fc967d41b}, /* k = 80 */
    {0xf2d56790ab41c2a2, 0xfae27299423fb9c4},
    {0xc24452da229b021b, 0xfbe85badce996169},
    {0x9b69dbe1b548ce7c, 0xc986afbe3ee11abb},
    {0xf8a95fcf88747d94, 0x75a44c6397ce912b},
    {0xc6ede63fa05d3143, 0x91503d1c79720dbc},
    {0x9f24b832e6b0f436, 0x0dd9ca7d2df4d7ca},
    {0xfea126b7d78186bc, 0xe2f610c84987bfa9},
    {0xcbb41ef979346bca, 0x4f2b40a03ad2ffba},
    {0xa2f67f2dfa90563b, 0x728900802f0f32fb},
    {0x825ecc24c873782f, 0x8ed400668c0c28c9}, /* k = 90 */
    {0xd097ad07a71f26b2, 0x7e2000a41346a7a8},
    {0xa6dfbd9fb8e5b88e, 0xcb4ccd500f6bb953},
    {0x857fcae62d8493a5, 0x6f70a4400c562ddc},
    {0xd59944a37c0752a2, 0x4be76d3346f04960},
    {0xaae103b5fcd2a881, 0xd652bdc29f26a11a},
    {0x88b402f7fd75539b, 0x11dbcb0218ebb415},
    {0xdab99e59958885c4, 0xe95fab368e45ecee},
    {0xaefae51477a06b03, 0xede622920b6b23f2},
    {0x8bfbea76c619ef36, 0x57eb4edb3c55b65b},
    {0xdff9772470297ebd, 0x59787e2b93bc56f8}, /* k = 100 */
    {0xb32df8e9f3546564, 0x47939822dc96abfa},
    {0x8f57fa54c2a9eab6, 0x9fa946824a12232e},
    {0xe55990879ddcaabd, 0xcc420a6a101d0516},
    {0xb77ada0617e3bbcb, 0x09ce6ebb40173745},
    {0x92c8ae6b464fc96f, 0x3b0b8bc90012929e},
    {0xeadab0aba3b2dbe5, 0x2b45ac74ccea842f},
    {0xbbe226efb628afea, 0x890489f70a55368c},
    {0x964e858c91ba2655, 0x3a6a07f8d510f870},
    {0xf07da27a82c37088, 0x5d767327bb4e5a4d},
    {0xc06481fb9bcf8d39, 0xe45ec2862f71e1d7}, /* k = 110 */
    {0x99ea0196163fa42e, 0x504bced1bf8e4e46},
    {0xf64335bcf065d37d, 0x4d4617b5ff4a16d6},
    {0xc5029163f384a931, 0x0a9e795e65d4df12},
    {0x9d9ba7832936edc0, 0xd54b944b84aa4c0e},
    {0xfc2c3f3841f17c67, 0xbbac2078d443ace3},
    {0xc9bcff6034c13052, 0xfc89b393dd02f0b6},
    {0xa163ff802a3426a8, 0xca07c2dcb0cf26f8},
    {0x811ccc668829b887, 0x0806357d5a3f5260},
    {0xce947a3da6a9273e, 0x733d226229feea33},
    {0xa54394fe1eedb8fe, 0xc2974eb4ee658829}, /* k = 120 */
    {0x843610cb4bf160cb, 0xcedf722a585139bb},
    {0xd389b47879823479, 0x4aff1d108d4ec2c4},
    {0xa93af6c6c79b5d2d, 0xd598e40d3dd89bd0},
    {0x87625f056c7c4a8b, 0x11471cd764ad4973},
    {0xd89d64d57a607744, 0xe871c7bf077ba8b8},
    {0xad4ab7112eb3929d, 0x86c16c98d2c953c7},
    {0x8aa22c0dbef60ee4, 0x6bcdf07a423aa96c},
    {0xddd0467c64bce4a0, 0xac7cb3f6d05ddbdf},
    {0xb1736b96b6fd83b3, 0xbd308ff8a6b17cb3},
    {0x8df5efabc5979c8f, 0xca8d3ffa1ef463c2}, /* k = 130 */
    {0xe3231912d5bf60e6, 0x10e1fff697ed6c6a},
    {0xb5b5ada8aaff80b8, 0x0d819992132456bb},
    {0x915e2486ef32cd60, 0x0ace1474dc1d122f},
    {0xe896a0d7e51e1566, 0x77b020baf9c81d18},
    {0xba121a4650e4ddeb, 0x92f34d62616ce414},
    {0x94db483840b717ef, 0xa8c2a44eb4571cdd},
    {0xee2ba6c0678b597f, 0x746aa07ded582e2d},
    {0xbe89523386091465, 0xf6bbb397f1135824},
    {0x986ddb5c6b3a76b7, 0xf89629465a75e01d},
    {0xf3e2f893dec3f126, 0x5a89dba3c3efccfb}, /* k = 140 */
    {0xc31bfa0fe5698db8, 0x486e494fcff30a63},
    {0x9c1661a651213e2d, 0x06bea10ca65c084f},
    {0xf9bd690a1b68637b, 0x3dfdce7aa3c673b1},
    {0xc7caba6e7c5382c8, 0xfe64a52ee96b8fc1},
    {0x9fd561f1fd0f9bd3, 0xfeb6ea8bedefa634},
    {0xffbbcfe994e5c61f, 0xfdf17746497f7053},
    {0xcc963fee10b7d1b3, 0x318df905079926a9},
    {0xa3ab66580d5fdaf5, 0xc13e60d0d2e0ebbb},
    {0x82ef85133de648c4, 0x9a984d73dbe722fc},
    {0xd17f3b51fca3a7a0, 0xf75a15862ca504c6}, /* k = 150 */
    {0xa798fc4196e952e7, 0x2c48113823b73705},
    {0x8613fd0145877585, 0xbd06742ce95f5f37},
    {0xd686619ba27255a2, 0xc80a537b0efefebe},
    {0xab9eb47c81f5114f, 0x066ea92f3f326565},
    {0x894bc396ce5da772, 0x6b8bba8c328eb784},
    {0xdbac6c247d62a583, 0xdf45f746b74abf3a},
    {0xafbd2350644eeacf, 0xe5d1929ef90898fb},
    {0x8c974f7383725573, 0x1e414218c73a13fc},
    {0xe0f218b8d25088b8, 0x306869c13ec3532d},
    {0xb3f4e093db73a093, 0x59ed216765690f57}, /* k = 160 */
    {0x8ff71a0fe2c2e6dc, 0x47f0e785eaba72ac},
    {0xe65829b3046b0afa, 0x0cb4a5a3112a5113},
    {0xb84687c269ef3bfb, 0x3d5d514f40eea743},
    {0x936b9fcebb25c995, 0xcab10dd900beec35},
    {0xebdf661791d60f56, 0x111b495b3464ad22},
    {0xbcb2b812db11a5de, 0x7415d448f6b6f0e8},
    {0x96f5600f15a7b7e5, 0x29ab103a5ef8c0ba},
    {0xf18899b1bc3f8ca1, 0xdc44e6c3cb279ac2},
    {0xc13a148e3032d6e7, 0xe36a52363c1faf02},
    {0x9a94dd3e8cf578b9, 0x82bb74f8301958cf}, /* k = 170 */
    {0xf7549530e188c128, 0xd12bee59e68ef47d},
    {0xc5dd44271ad3cdba, 0x40eff1e1853f29fe},
    {0x9e4a9cec15763e2e, 0x9a598e4e043287ff},
    {0xfd442e4688bd304a, 0x908f4a166d1da664},
    {0xca9cf1d206fdc03b, 0xa6d90811f0e4851d},
    {0xa21727db38cb002f, 0xb8ada00e5a506a7d},
    {0x81ac1fe293d599bf, 0xc6f14cd848405531},
    {0xcf79cc9db955c2cc, 0x7182148d4066eeb5},
    {0xa5fb0a17c777cf09, 0xf468107100525891},
    {0x84c8d4dfd2c63f3b, 0x29ecd9f40041e074}, /* k = 180 */
    {0xd47487cc8470652b, 0x7647c32000696720},
    {0xa9f6d30a038d1dbc, 0x5e9fcf4ccd211f4d},
    {0x87f8a8d4cfa417c9, 0xe54ca5d70a80e5d7},
    {0xd98ddaee19068c76, 0x3badd624dd9b0958},
    {0xae0b158b4738705e, 0x9624ab50b148d446},
    {0x8b3c113c38f9f37e, 0xde83bc408dd3dd05},
    {0xdec681f9f4c31f31, 0x6405fa00e2ec94d5},
    {0xb23867fb2a35b28d, 0xe99e619a4f23aa44},
    {0x8e938662882af53e, 0x547eb47b7282ee9d},
    {0xe41f3d6a7377eeca, 0x20caba5f1d9e4a94}, /* k = 190 */
    {0xb67f6455292cbf08, 0x1a3bc84c17b1d543},
    {0x91ff83775423cc06, 0x7b6306a34627ddd0},
    {0xe998d258869facd7, 0x2bd1a438703fc94c},
    {0xbae0a846d2195712, 0x8974836059cca10a},
    {0x9580869f0e7aac0e, 0xd45d35e6ae3d4da1},
    {0xef340a98172aace4, 0x86fb897116c87c35},
    {0xbf5cd54678eef0b6, 0xd262d45a78a0635e},
    {0x991711052d8bf3c5, 0x751bdd152d4d1c4b},
    {0xf4f1b4d515acb93b, 0xee92fb5515482d45},
    {0xc3f490aa77bd60fc, 0xbedbfc4411068a9d}, /* k = 200 */
    {0x9cc3a6eec6311a63, 0xcbe3303674053bb1},
    {0xfad2a4b13d1b5d6c, 0x796b805720085f82},
    {0xc8a883c0fdaf7df0, 0x6122cd128006b2ce},
    {0xa086cfcd97bf97f3, 0x80e8a40eccd228a5},
    {0x806bd9714632dff6, 0x00ba1cd8a3db53b7},
    {0xcd795be870516656, 0x67902e276c921f8c},
    {0xa46116538d0deb78, 0x52d9be85f074e609},
    {0x8380dea93da4bc60, 0x4247cb9e59f71e6e},
    {0xd267caa862a12d66, 0xd072df63c324fd7c},
    {0xa8530886b54dbdeb, 0xd9f57f830283fdfd}, /* k = 210 */
    {0x86a8d39ef77164bc, 0xae5dff9c02033198},
    {0xd77485cb25823ac7, 0x7d633293366b828c},
    {0xac5d37d5b79b6239, 0x311c2875c522ced6},
    {0x89e42caaf9491b60, 0xf41686c49db57245},
    {0xdca04777f541c567, 0xecf0d7a0fc5583a1},
    {0xb080392cc4349dec, 0xbd8d794d96aacfb4},
    {0x8d3360f09cf6e4bd, 0x64712dd7abbbd95d},
    {0xe1ebce4dc7f16dfb, 0xd3e8495912c62895},
    {0xb4bca50b065abe63, 0x0fed077a756b53aa},
    {0x9096ea6f3848984f, 0x3ff0d2c85def7622}, /* k = 220 */
    {0xe757dd7ec07426e5, 0x331aeada2fe589d0},
    {0xb913179899f68584, 0x28e2557b59846e40},
    {0x940f4613ae5ed136, 0x871b7795e136be9a},
    {0xece53cec4a314ebd, 0xa4f8bf5635246429},
    {0xbd8430bd08277231, 0x50c6ff782a838354},
    {0x979cf3ca6cec5b5a, 0xa705992ceecf9c43},
    {0xf294b943e17a2bc4, 0x3e6f5b7b17b2939e},
    {0xc21094364dfb5636, 0x985915fc12f542e5},
    {0x9b407691d7fc44f8, 0x79e0de63425dcf1e},
    {0xf867241c8cc6d4c0, 0xc30163d203c94b63}, /* k = 230 */
    {0xc6b8e9b0709f109a, 0x359ab6419ca1091c},
    {0x9efa548d26e5a6e1, 0xc47bc5014a1a6db0},
    {0xfe5d54150b090b02, 0xd3f93b35435d7c4d},
    {0xcb7ddcdda26da268, 0xa9942f5dcf7dfd0a},
    {0xa2cb1717b52481ed, 0x54768c4b0c64ca6f},
    {0x823c12795db6ce57, 0x76c53d08d6b70859},
    {0xd0601d8efc57b08b, 0xf13b94daf124da27},
    {0xa6b34ad8c9dfc06f, 0xf42faa48c0ea481f},
    {0x855c3be0a17fcd26, 0x5cf2eea09a550680},
    {0xd5605fcdcf32e1d6, 0xfb1e4a9a90880a65}, /* k = 240 */
    {0xaab37fd7d8f58178, 0xc8e5087ba6d33b84},
    {0x888f99797a5e012d, 0x6d8406c952429604},
    {0xda7f5bf590966848, 0xaf39a475506a899f},
    {0xaecc49914078536d, 0x58fae9f773886e19},
    {0x8bd6a141006042bd, 0xe0c8bb2c5c6d24e1},
    {0xdfbdcece67006ac9, 0x67a791e093e1d49b},
    {0xb2fe3f0b8599ef07, 0x861fa7e6dcb4aa16},
    {0x8f31cc0937ae58d2, 0xd1b2ecb8b0908811},
    {0xe51c79a85916f484, 0x82b7e12780e7401b},
    {0xb749faed14125d36, 0xcef980ec671f667c}, /* k = 250 */
    {0x92a1958a7675175f, 0x0bfacd89ec191eca},
    {0xea9c227723ee8bcb, 0x465e15a979c1cadd},
    {0xbbb01b9283253ca2, 0x9eb1aaedfb016f17},
    {0x96267c7535b763b5, 0x4bc1558b2f3458df},
    {0xf03d93eebc589f88, 0x793555ab7eba27cb},
    {0xc0314325637a1939, 0xfa911155fefb5309},
    {0x99c102844f94e0fb, 0x2eda7444cbfc426e},
    {0xf6019da07f549b2b, 0x7e2a53a146606a49},
    {0xc4ce17b399107c22, 0xcb550fb4384d21d4},
    {0x9d71ac8fada6c9b5, 0x6f773fc3603db4aa}, /* k = 260 */
    {0xfbe9141915d7a922, 0x4bf1ff9f0062baa9},
    {0xc987434744ac874e, 0xa327ffb266b56221},
    {0xa139029f6a239f72, 0x1c1fffc1ebc44e81},
    {0x80fa687f881c7f8e, 0x7ce66634bc9d0b9a},
    {0xce5d73ff402d98e3, 0xfb0a3d212dc81290},
    {0xa5178fff668ae0b6, 0x626e974dbe39a873},
    {0x8412d9991ed58091, 0xe858790afe9486c3},
    {0xd3515c2831559a83, 0x0d5a5b44ca873e04},
    {0xa90de3535aaae202, 0x711515d0a205cb37},
    {0x873e4f75e2224e68, 0x5a7744a6e804a292}, /* k = 270 */
    {0xd863b256369d4a40, 0x90bed43e40076a83},
    {0xad1c8eab5ee43b66, 0xda3243650005eed0},
    {0x8a7d3eef7f1cfc52, 0x482835ea666b2573},
    {0xdd95317f31c7fa1d, 0x40405643d711d584},
    {0xb1442798f49ffb4a, 0x99cd11cfdf41779d},
    {0x8dd01fad907ffc3b, 0xae3da7d97f6792e4},
    {0xe2e69915b3fff9f9, 0x16c90c8f323f516d},
    {0xb58547448ffffb2d, 0xabd40a0c2832a78b},
    {0x91376c36d99995be, 0x23100809b9c21fa2},
    {0xe858ad248f5c22c9, 0xd1b3400f8f9cff69}, /* k = 280 */
    {0xb9e08a83a5e34f07, 0xdaf5ccd93fb0cc54},
    {0x94b3a202eb1c3f39, 0x7bf7d71432f3d6aa},
    {0xedec366b11c6cb8f, 0x2cbfbe86b7ec8aa9},
    {0xbe5691ef416bd60c, 0x23cc986bc656d554},
    {0x9845418c345644d6, 0x830a13896b78aaaa},
    {0xf3a20279ed56d48a, 0x6b43527578c11110},
    {0xc2e801fb244576d5, 0x229c41f793cda740},
    {0x9becce62836ac577, 0x4ee367f9430aec33},
    {0xf97ae3d0d2446f25, 0x4b0573286b44ad1e},
    {0xc795830d75038c1d, 0xd59df5b9ef6a2418}, /* k = 290 */
    {0x9faacf3df73609b1, 0x77b191618c54e9ad},
    {0xff77b1fcbebcdc4f, 0x25e8e89c13bb0f7b},
};
