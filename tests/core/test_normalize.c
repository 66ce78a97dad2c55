/*
 * test_normalize.c - tests of core/normalize.h (method.md 1): the kept
 * frame (bit-identical, shifted and scaled, twisted), the rotated fallback
 * (hooked nose with twist, a flipped copy), duplicates, a contour whose
 * surfaces do not share the LE, the inverse map, every error path and a
 * real airfoil (Boeing 737 root, LE off the x axis) embedded as data.
 */
#include "core/normalize.h"
#include "tests/check.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Points per surface of the synthetic airfoils. */
#define NS 61
/* Capacity of every input and output array in these tests. */
#define CAP 256

/* An airfoil as two surfaces, LE to TE, in arrays owned by the struct. */
struct foil {
    int nu, nl;                  /* points per surface */
    double xu[CAP], yu[CAP];     /* upper surface */
    double xl[CAP], yl[CAP];     /* lower surface */
};

/* Output arrays for one cf_normalize_run call. */
struct outbuf {
    double xu[CAP], yu[CAP]; /* normalized upper */
    double xl[CAP], yl[CAP]; /* normalized lower */
    int su[CAP], sl[CAP];    /* source ids */
};

/* Boeing 737 root airfoil, copied from
 * tests/data/airfoils/b737a_lednicer.dat (Lednicer, 23/23 points). */
static const double b737_upper[23][2] = {
    {0.000000, 0.017700}, {0.002300, 0.030900}, {0.005000, 0.037200},
    {0.007600, 0.041500}, {0.014300, 0.049900}, {0.024900, 0.058200},
    {0.049500, 0.073000}, {0.074000, 0.081400}, {0.099000, 0.086600},
    {0.153000, 0.090700}, {0.196100, 0.090500}, {0.250400, 0.088700},
    {0.309400, 0.085800}, {0.352000, 0.083300}, {0.391900, 0.080400},
    {0.447700, 0.075600}, {0.503400, 0.069600}, {0.559300, 0.062600},
    {0.596500, 0.057500}, {0.648800, 0.049800}, {0.835100, 0.022400},
    {0.910900, 0.013200}, {1.000000, 0.000000},
};
static const double b737_lower[23][2] = {
    {0.000000, 0.017700},  {0.002200, 0.003800},  {0.004900, -0.001800},
    {0.007200, -0.005300}, {0.011900, -0.010600}, {0.024300, -0.020400},
    {0.048600, -0.034200}, {0.071600, -0.045700}, {0.097900, -0.051600},
    {0.148800, -0.060700}, {0.195300, -0.063200}, {0.250100, -0.063200},
    {0.294500, -0.062600}, {0.357900, -0.061000}, {0.396500, -0.059500},
    {0.454300, -0.056300}, {0.505000, -0.052700}, {0.555600, -0.048200},
    {0.606300, -0.042700}, {0.648500, -0.037500}, {0.831700, -0.014900},
    {0.941000, -0.005300}, {1.000000, 0.000000},
};

static double
half_thickness(double x)
{
    const double t = 0.1213; /* thickness ratio */
    return 5.0 * t *
           (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x +
            0.2843 * x * x * x - 0.1015 * x * x * x * x);
}

static double
camber(double x)
{
    const double m = 0.0237, p = 0.413; /* max camber and its position */
    if (x < p)
        return m / (p * p) * (2.0 * p * x - x * x);
    return m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * x - x * x);
}

static double
smoothstep(double u)
{
    if (u <= 0.0)
        return 0.0;
    if (u >= 1.0)
        return 1.0;
    return u * u * (3.0 - 2.0 * u);
}

/*
 * A normalized cambered section: LE (0,0) shared, TE at x = 1, cubic
 * clustering toward the LE, both surfaces graphs over x. With hook, the
 * lower surface drops by 0.06 between x = 0.004 and 0.008 (slopes up to
 * about -20) and recovers by x = 0.32: a hooked, drooped nose that a 5
 * degree twist folds back in x, so the caller's frame cannot be kept.
 */
static void
make_foil(struct foil *f, bool hook)
{
    f->nu = f->nl = NS;
    for (int i = 0; i < NS; i++) {
        double u = (double)i / (NS - 1);
        double x = u * u * u;
        double yc = camber(x), t = half_thickness(x);
        f->xu[i] = f->xl[i] = x;
        f->yu[i] = yc + t;
        f->yl[i] = yc - t;
        if (hook)
            f->yl[i] -= 0.06 * smoothstep((x - 0.004) / 0.004) *
                        (1.0 - smoothstep((x - 0.02) / 0.3));
    }
}

/* dst = shift + s * R(deg) * src (deg counter-clockwise). */
static void
transform_foil(struct foil *dst, const struct foil *src, double deg, double s,
               double ax, double ay)
{
    double c = cos(deg * PI / 180.0), sn = sin(deg * PI / 180.0);
    *dst = *src;
    for (int i = 0; i < src->nu; i++) {
        dst->xu[i] = ax + s * (c * src->xu[i] - sn * src->yu[i]);
        dst->yu[i] = ay + s * (sn * src->xu[i] + c * src->yu[i]);
    }
    for (int i = 0; i < src->nl; i++) {
        dst->xl[i] = ax + s * (c * src->xl[i] - sn * src->yl[i]);
        dst->yl[i] = ay + s * (sn * src->xl[i] + c * src->yl[i]);
    }
}

static struct cf_normalize_input
view(const struct foil *f)
{
    struct cf_normalize_input in = {f->nu, f->xu, f->yu, f->nl, f->xl, f->yl};
    return in;
}

static void
bind(struct cf_normalize_result *res, struct outbuf *b)
{
    memset(res, 0, sizeof *res);
    res->capacity = CAP;
    res->upper.x = b->xu;
    res->upper.y = b->yu;
    res->upper.src = b->su;
    res->lower.x = b->xl;
    res->lower.y = b->yl;
    res->lower.src = b->sl;
}

static void
source_of(const struct cf_normalize_input *in, int src, double *x, double *y)
{
    if (src < in->n_upper) {
        *x = in->xu[src];
        *y = in->yu[src];
    } else {
        *x = in->xl[src - in->n_upper];
        *y = in->yl[src - in->n_upper];
    }
}

static bool
same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* Invariants of every successful result: LE exactly (+0,+0) on both
 * surfaces, strictly increasing x, TE midpoint at x = 1, each point the
 * forward map of its source, and the inverse map back to the source
 * within 1e-15 of the input's coordinate size (a per-coordinate relative
 * bound is meaningless for coordinates near 0 after a shift). */
static void
check_invariants(const char *name, const struct cf_normalize_input *in,
                 const struct cf_normalize_result *res)
{
    const struct cf_normalize_surface *s[2] = {&res->upper, &res->lower};
    double size = 0.0;
    for (int i = 0; i < in->n_upper; i++)
        size = fmax(size, fmax(fabs(in->xu[i]), fabs(in->yu[i])));
    for (int i = 0; i < in->n_lower; i++)
        size = fmax(size, fmax(fabs(in->xl[i]), fabs(in->yl[i])));
    for (int k = 0; k < 2; k++) {
        const struct cf_normalize_surface *v = s[k];
        CHECK(v->n >= 5, "%s: surface %d has %d points", name, k, v->n);
        CHECK(same_bits(v->x[0], 0.0) && same_bits(v->y[0], 0.0),
              "%s: surface %d LE (%.17g, %.17g)", name, k, v->x[0], v->y[0]);
        CHECK(v->src[0] == res->le_src, "%s: surface %d LE source %d", name,
              k, v->src[0]);
        int bad_inc = 0, bad_fwd = 0, bad_inv = 0;
        for (int j = 1; j < v->n; j++) {
            double x, y, xn, yn, xb, yb;
            bad_inc += !(v->x[j] > v->x[j - 1]);
            source_of(in, v->src[j], &x, &y);
            cf_normalize_forward(&res->transform, x, y, &xn, &yn);
            bad_fwd += !same_bits(xn, v->x[j]) || !same_bits(yn, v->y[j]);
            cf_normalize_inverse(&res->transform, v->x[j], v->y[j], &xb, &yb);
            bad_inv += fabs(xb - x) > 1e-15 * size ||
                       fabs(yb - y) > 1e-15 * size;
        }
        CHECK(bad_inc == 0, "%s: surface %d: %d x not increasing", name, k,
              bad_inc);
        CHECK(bad_fwd == 0, "%s: surface %d: %d points not forward(src)",
              name, k, bad_fwd);
        CHECK(bad_inv == 0, "%s: surface %d: %d inverse beyond 1e-15", name,
              k, bad_inv);
    }
    double xb, yb, xl, yl;
    cf_normalize_inverse(&res->transform, 0.0, 0.0, &xb, &yb);
    source_of(in, res->le_src, &xl, &yl);
    CHECK(xb == xl && yb == yl, "%s: inverse(0,0) = (%.17g, %.17g)", name,
          xb, yb);
    double tex = 0.5 * res->upper.x[res->upper.n - 1] +
                 0.5 * res->lower.x[res->lower.n - 1];
    CHECK_ABS(tex, 1.0, 1e-15, "TE midpoint x");
}

/* Output matches the normalized foil ref point for point within tol, with
 * the same split. */
static void
check_matches(const char *name, const struct cf_normalize_result *res,
              const struct foil *ref, double tol)
{
    CHECK(res->upper.n == ref->nu && res->lower.n == ref->nl,
          "%s: counts %d/%d, want %d/%d", name, res->upper.n, res->lower.n,
          ref->nu, ref->nl);
    if (res->upper.n != ref->nu || res->lower.n != ref->nl)
        return;
    double worst = 0.0;
    for (int j = 0; j < ref->nu; j++)
        worst = fmax(worst, fmax(fabs(res->upper.x[j] - ref->xu[j]),
                                 fabs(res->upper.y[j] - ref->yu[j])));
    for (int j = 0; j < ref->nl; j++)
        worst = fmax(worst, fmax(fabs(res->lower.x[j] - ref->xl[j]),
                                 fabs(res->lower.y[j] - ref->yl[j])));
    CHECK(worst <= tol, "%s: max deviation %.3g > %.3g", name, worst, tol);
}

static void
test_already_normalized(void)
{
    static struct foil f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&f, false);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    cf_error_init(&err);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("normalized", &in, &res);
    CHECK(!res.transform.rotated, "caller's frame kept");
    CHECK(res.transform.scale == 1.0 && res.transform.angle == 0.0,
          "scale %g angle %g", res.transform.scale, res.transform.angle);
    CHECK(res.removed_upper == 0 && res.removed_lower == 0, "no duplicates");
    int bad = 0;
    for (int j = 0; j < NS; j++) {
        bad += !same_bits(b.xu[j], f.xu[j]) || !same_bits(b.yu[j], f.yu[j]);
        bad += !same_bits(b.xl[j], f.xl[j]) || !same_bits(b.yl[j], f.yl[j]);
        bad += b.su[j] != j || b.sl[j] != (j == 0 ? 0 : NS + j);
    }
    CHECK(res.upper.n == NS && res.lower.n == NS && bad == 0,
          "bit-identical output: %d mismatches", bad);
}

/* A shifted and scaled copy comes back within 1e-15; its TE points (both
 * at x = 1 in ref) land on exactly 1, also for a scale like 49, where
 * multiplying by 1/49 instead of dividing would give 1 - 2^-53. */
static void
test_shifted_scaled(double s, double ax, double ay)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, false);
    transform_foil(&f, &ref, 0.0, s, ax, ay);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("shifted", &in, &res);
    check_matches("shifted", &res, &ref, 1e-15);
    CHECK(!res.transform.rotated, "shifted: caller's frame kept");
    CHECK(res.transform.dx == -ax && res.transform.dy == -ay,
          "translation (%.17g, %.17g)", res.transform.dx, res.transform.dy);
    CHECK_REL(res.transform.scale, 1.0 / s, 1e-15, "scale");
    CHECK(res.le_src == 0, "LE source %d", res.le_src);
    CHECK(b.xu[NS - 1] == 1.0 && b.xl[NS - 1] == 1.0,
          "scale %g: TE x %.17g %.17g", s, b.xu[NS - 1], b.xl[NS - 1]);
}

/* A 5 degree twist of a convex section: x still rises on both surfaces
 * from the point of smallest x, so method.md 1 keeps the caller's frame
 * (no rotation) and the LE moves to that point. */
static void
test_twist_kept_frame(void)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, false);
    transform_foil(&f, &ref, -5.0, 1.7, 0.25, -0.4);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("twist", &in, &res);
    CHECK(!res.transform.rotated, "twist: caller's frame kept");
    double xmin = HUGE_VAL;
    for (int i = 0; i < f.nu; i++)
        xmin = fmin(xmin, f.xu[i]);
    for (int i = 0; i < f.nl; i++)
        xmin = fmin(xmin, f.xl[i]);
    double xle, yle;
    source_of(&in, res.le_src, &xle, &yle);
    CHECK(xle == xmin && res.le_src != 0,
          "twist: LE source %d at x %.17g, smallest x %.17g", res.le_src, xle,
          xmin);
    CHECK(res.upper.n + res.lower.n == 2 * NS, "twist: %d + %d points",
          res.upper.n, res.lower.n);
}

/* The hooked nose under a 5 degree twist (and a flipped, 185 degree copy
 * of the plain section) cannot keep the caller's frame: the rotated frame
 * must give the normalized section back. */
static void
test_rotated(const char *name, bool hook, double deg)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, hook);
    transform_foil(&f, &ref, deg, 0.8731, 3.217, -1.094);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s: %s", name,
          err.msg);
    check_invariants(name, &in, &res);
    CHECK(res.transform.rotated, "%s: rotated frame used", name);
    CHECK_ABS(res.transform.angle, -deg * PI / 180.0 +
              (deg > 180.0 ? 2.0 * PI : 0.0), 1e-13, "rotation angle");
    CHECK_REL(res.transform.scale, 1.0 / 0.8731, 1e-13, "scale");
    CHECK(res.le_src == 0, "%s: LE source %d", name, res.le_src);
    check_matches(name, &res, &ref, 1e-13);
}

/* Without the hook, the same twist keeps the caller's frame: the test
 * above really exercises the hook, not just the twist. */
static void
test_hook_needs_rotation(void)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, true);
    struct cf_normalize_input in = view(&ref);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    CHECK(!res.transform.rotated, "hook untwisted: caller's frame kept");
    transform_foil(&f, &ref, -5.0, 1.0, 0.0, 0.0);
    in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    CHECK(res.transform.rotated, "hook twisted: rotated frame");
}

/* Inserts copies of points: upper[0] (the LE) once, upper[3] once,
 * lower[10] twice and the lower TE once. */
static void
test_duplicates(void)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, false);
    f.nu = f.nl = 0;
    for (int i = 0; i < NS; i++) {
        int copies = i == 0 || i == 3 ? 2 : 1;
        for (int c = 0; c < copies; c++, f.nu++) {
            f.xu[f.nu] = ref.xu[i];
            f.yu[f.nu] = ref.yu[i];
        }
        copies = i == 10 ? 3 : (i == NS - 1 ? 2 : 1);
        for (int c = 0; c < copies; c++, f.nl++) {
            f.xl[f.nl] = ref.xl[i];
            f.yl[f.nl] = ref.yl[i];
        }
    }
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("duplicates", &in, &res);
    CHECK(res.removed_upper == 2, "removed upper %d", res.removed_upper);
    CHECK(res.removed_lower == 3, "removed lower %d", res.removed_lower);
    check_matches("duplicates", &res, &ref, 0.0);
}

/* Lower surface without the LE point: the contour has it once, on the
 * upper surface, and the re-split puts it at the start of both. */
static void
test_unshared_le(void)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    make_foil(&ref, false);
    transform_foil(&f, &ref, 0.0, 1.9, 0.37, 0.21);
    f.nl = NS - 1;
    memmove(f.xl, f.xl + 1, (size_t)(NS - 1) * sizeof f.xl[0]);
    memmove(f.yl, f.yl + 1, (size_t)(NS - 1) * sizeof f.yl[0]);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("unshared", &in, &res);
    CHECK(res.upper.n == NS && res.lower.n == NS, "unshared: %d/%d",
          res.upper.n, res.lower.n);
    CHECK(res.le_src == 0 && b.sl[0] == 0 && b.sl[1] == NS,
          "unshared: sources %d %d %d", res.le_src, b.sl[0], b.sl[1]);
    check_matches("unshared", &res, &ref, 1e-15);
}

static void
load_b737(struct foil *f)
{
    f->nu = f->nl = 23;
    for (int i = 0; i < 23; i++) {
        f->xu[i] = b737_upper[i][0];
        f->yu[i] = b737_upper[i][1];
        f->xl[i] = b737_lower[i][0];
        f->yl[i] = b737_lower[i][1];
    }
}

/* The real airfoil: LE at y = 0.0177, TE (1, 0) on both surfaces. Both
 * surfaces rise in x from the LE, so the frame is kept: x bit-identical,
 * y shifted by -0.0177, chord 1. */
static void
test_b737(void)
{
    static struct foil f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    load_b737(&f);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("b737", &in, &res);
    CHECK(res.upper.n == 23 && res.lower.n == 23, "b737: %d/%d",
          res.upper.n, res.lower.n);
    CHECK(!res.transform.rotated, "b737: caller's frame kept");
    CHECK(res.transform.dx == 0.0 && res.transform.dy == -0.0177 &&
              res.transform.chord == 1.0,
          "b737: dx %g dy %g chord %g", res.transform.dx, res.transform.dy,
          res.transform.chord);
    CHECK(b.xu[22] == 1.0 && b.xl[22] == 1.0, "b737: chord 1");
    int bad = 0;
    for (int j = 0; j < 23; j++) {
        bad += !same_bits(b.xu[j], f.xu[j]) || !same_bits(b.xl[j], f.xl[j]);
        bad += b.yu[j] != f.yu[j] - 0.0177 || b.yl[j] != f.yl[j] - 0.0177;
    }
    CHECK(bad == 0, "b737: %d points differ from (x, y - 0.0177)", bad);
}

/* The B737 section flipped (TE on the left) and scaled: the rotated frame.
 * Its TE is sharp, so the TE point is M itself and lands on exactly
 * (1, 0); the LE on exactly (+0, +0) even though the axis points to -x. */
static void
test_b737_flipped(void)
{
    static struct foil ref, f;
    static struct outbuf b;
    struct cf_normalize_result res;
    struct cf_error err;
    load_b737(&ref);
    transform_foil(&f, &ref, 172.6, 3.31, -0.517, 2.09);
    struct cf_normalize_input in = view(&f);
    bind(&res, &b);
    CHECK(cf_normalize_run(&in, &res, &err) == CF_OK, "%s", err.msg);
    check_invariants("b737 flipped", &in, &res);
    CHECK(res.transform.rotated, "b737 flipped: rotated frame");
    CHECK(res.upper.n == 23 && res.lower.n == 23 && res.le_src == 0,
          "b737 flipped: %d/%d, LE source %d", res.upper.n, res.lower.n,
          res.le_src);
    CHECK(b.xu[22] == 1.0 && b.yu[22] == 0.0 && b.xl[22] == 1.0 &&
              b.yl[22] == 0.0,
          "b737 flipped: TE (%.17g, %.17g)", b.xu[22], b.yu[22]);
}

/* Runs in and checks the failure: code, message fragment, reset result. */
static void
expect_error(const char *name, const struct cf_normalize_input *in,
             struct cf_normalize_result *res, enum cf_status code,
             const char *fragment)
{
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status st = cf_normalize_run(in, res, &err);
    CHECK(st == code && err.code == code, "%s: status %d, want %d (%s)",
          name, st, code, err.msg);
    CHECK(strstr(err.msg, fragment) != NULL, "%s: message \"%s\" lacks \"%s\"",
          name, err.msg, fragment);
    if (res)
        CHECK(res->upper.n == 0 && res->lower.n == 0 && res->le_src == -1 &&
                  isnan(res->transform.dx) && !res->transform.rotated,
              "%s: result not reset", name);
    CHECK(cf_normalize_run(in, res, NULL) == code, "%s: NULL err", name);
}

/* Bad arguments and bad input values. */
static void
test_errors_input(void)
{
    static struct foil f, ok;
    static struct outbuf b;
    struct cf_normalize_result res;
    make_foil(&ok, false);
    struct cf_normalize_input in = view(&ok);
    bind(&res, &b);
    expect_error("NULL input", NULL, &res, CF_EINVAL, "NULL");
    expect_error("NULL result", &in, NULL, CF_EINVAL, "result is NULL");
    res.lower.y = NULL;
    expect_error("NULL array", &in, &res, CF_EINVAL, "result array is NULL");
    bind(&res, &b);
    res.capacity = 2 * NS - 1;
    expect_error("capacity", &in, &res, CF_EINVAL,
                 "result capacity 121 < n_upper + n_lower = 122");
    bind(&res, &b);

    f = ok;
    f.nu = 4;
    in = view(&f);
    expect_error("few points", &in, &res, CF_EINVAL,
                 "upper surface: 4 points (at least 5 needed)");
    f.nu = CF_NORMALIZE_MAX_POINTS + 1;
    in = view(&f);
    expect_error("too many", &in, &res, CF_ELIMIT, "upper surface");
    f = ok;
    f.yl[2] = NAN;
    in = view(&f);
    expect_error("NaN", &in, &res, CF_EINVAL,
                 "lower surface: point 3 is not finite");
    f = ok;
    f.xu[7] = -HUGE_VAL;
    in = view(&f);
    expect_error("Inf", &in, &res, CF_EINVAL,
                 "upper surface: point 8 is not finite");

    f.nu = f.nl = 6;
    for (int i = 0; i < 6; i++) {
        f.xu[i] = f.xl[i] = 0.37;
        f.yu[i] = f.yl[i] = -0.25;
    }
    in = view(&f);
    expect_error("zero chord", &in, &res, CF_EINVAL, "zero chord");
}

/* Geometry no frame can normalize: messages name surface and point. */
static void
test_errors_geometry(void)
{
    static struct foil f, ok;
    static struct outbuf b;
    struct cf_normalize_result res;
    make_foil(&ok, false);
    bind(&res, &b);

    /* lower x folds back at its 4th point; no frame can fix that */
    static const double fx[6] = {0.0, 0.2, 0.4, 0.3, 0.7, 1.0};
    static const double fy[6] = {0.0, -0.04, -0.05, -0.045, -0.03, 0.0};
    static const double ux[5] = {0.0, 0.1, 0.3, 0.6, 1.0};
    static const double uy[5] = {0.0, 0.05, 0.07, 0.05, 0.0};
    struct cf_normalize_input fold = {5, ux, uy, 6, fx, fy};
    expect_error("fold", &fold, &res, CF_EINVAL,
                 "lower surface: x not increasing at point 4 after "
                 "normalization");

    /* the point farthest from M (and of smallest x) is the 3rd contour
     * point: the upper surface would keep only 3 points */
    static const double hx[5] = {0.0, 0.1, -0.5, 0.6, 1.0};
    static const double hy[5] = {0.0, 0.05, 0.2, 0.06, 0.01};
    static const double lx[5] = {0.0, 0.1, 0.3, 0.6, 1.0};
    static const double ly[5] = {0.0, -0.04, -0.05, -0.03, -0.01};
    struct cf_normalize_input hookback = {5, hx, hy, 5, lx, ly};
    expect_error("few after", &hookback, &res, CF_EINVAL,
                 "upper surface: 3 points after normalization");

    /* equal x at upper points 3 and 4 (a vertical step): x must rise
     * strictly, and the rotated frame (angle 0 here) cannot help */
    static const double sx[5] = {0.0, 0.1, 0.3, 0.3, 1.0};
    static const double sy[5] = {0.0, 0.05, 0.07, 0.06, 0.0};
    static const double sly[5] = {0.0, -0.04, -0.05, -0.03, 0.0};
    struct cf_normalize_input step = {5, sx, sy, 5, lx, sly};
    expect_error("step", &step, &res, CF_EINVAL,
                 "upper surface: x not increasing at point 4 after "
                 "normalization");

    /* a chord of 1e-170 whose square underflows; the upper TE moved left
     * of the LE rules out the caller's frame */
    transform_foil(&f, &ok, 0.0, 1e-170, 0.0, 0.0);
    f.xu[NS - 1] = -1e-171;
    struct cf_normalize_input in = view(&f);
    expect_error("tiny chord", &in, &res, CF_EINVAL, "chord out of range");
}

int
main(void)
{
    test_already_normalized();
    test_shifted_scaled(2.385, -0.731, 1.213);
    test_shifted_scaled(49.0, 0.0, 0.0);
    test_twist_kept_frame();
    test_rotated("hooked nose, 5 deg twist", true, -5.0);
    test_rotated("flipped, 185 deg", false, 185.0);
    test_hook_needs_rotation();
    test_duplicates();
    test_unshared_le();
    test_b737();
    test_b737_flipped();
    test_errors_input();
    test_errors_geometry();
    return check_summary("test_normalize");
}
