/*
 * stress_gen.c - one case of the stress population (stress_gen.h): shape,
 * degradations, frame, file text and recipes, from one random stream.
 *
 * The order of draws is fixed (shape, counts, spacing, noise, rounding,
 * format, frame, recipes), so a case depends only on (seed, index). The
 * validity check is this file's own reading of method.md 1, independent
 * of core/normalize.c: a case the api then rejects is a finding.
 */
#include "stress_gen.h"

#include "stress_rng.h"
#include "stress_shape.h"

#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.141592653589793

enum fmt_kind { F_SELIG, F_LEDNICER, F_JSON_COORDS, F_JSON_SURF, F_JSON_TEXT };

/* Everything drawn for one case. */
struct draw {
    struct stress_shape shape; /* the shape */
    int nu, nl;                /* points per surface */
    enum stress_spacing spacing;
    double *xu, *yu, *xl, *yl; /* canonical surfaces */
    int noise;                 /* 0 none, 1 gaussian, 2 bumps, 3 both */
    double sigma;              /* Gaussian sigma */
    int n_bumps;               /* digitising bumps */
    int bump_upper[4];         /* bump on the upper surface */
    double bump_c[4], bump_w[4], bump_a[4]; /* centre, width, amplitude */
    double *zu, *zl;                        /* unit normal deviates per point */
    int dec;                                /* decimals, -1 full precision */
    enum fmt_kind fmt;                      /* file format */
    bool rot, scl, tra;                     /* frame changes */
    double angle, scale, tx, ty;            /* their values */
    bool crlf, split_le;       /* line ends; lower without the LE point */
    int style;                 /* Selig column style */
    double *ux, *uy, *lx, *ly; /* final values as written */
    int nl_out;                /* lower points written */
    double *nxu, *nxl;         /* normalized x of the accepted draw */
    int nu_n, nl_n;            /* their counts */
};

static double
round_dec(double v, int dec)
{
    if (dec < 0)
        return v;
    char b[64];
    snprintf(b, sizeof b, "%.*f", dec, v);
    double r = strtod(b, NULL);
    return r == 0.0 ? 0.0 : r; /* no "-0.0000" */
}

/* ------------------------------------------------------------------ */
/* validity: method.md 1 read independently                            */

static bool
increasing(const double *x, int n)
{
    for (int i = 1; i < n; i++)
        if (!(x[i] > x[i - 1]))
            return false;
    return n >= 5;
}

/* Linear interpolation of (x, y) at s within its range. */
static double
interp(const double *x, const double *y, int n, double s)
{
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (x[mid] <= s)
            lo = mid;
        else
            hi = mid;
    }
    return y[lo] + (s - x[lo]) / (x[hi] - x[lo]) * (y[hi] - y[lo]);
}

static bool
crossing(const double *ux, const double *uy, int nu, const double *lx,
         const double *ly, int nl)
{
    double xb = fmin(ux[nu - 1], lx[nl - 1]);
    for (int s = 0; s < 2; s++) {
        const double *x = s ? lx : ux;
        for (int i = 1; i < (s ? nl : nu); i++)
            if (x[i] > 0.0 && x[i] < xb &&
                interp(ux, uy, nu, x[i]) - interp(lx, ly, nl, x[i]) <= 0.0)
                return true;
    }
    return interp(ux, uy, nu, xb) - interp(lx, ly, nl, xb) < 0.0;
}

/* Splits contour (cx, cy, m points) at le in the given frame into
 * upper/lower and tests x order and crossing. */
static bool
split_ok(const double *cx, const double *cy, int m, int le, double *buf,
         int *nu, int *nl)
{
    double *ux = buf, *uy = buf + m, *lx = buf + 2 * m, *ly = buf + 3 * m;
    *nu = le + 1;
    *nl = m - le;
    for (int i = 0; i <= le; i++) {
        ux[i] = cx[le - i];
        uy[i] = cy[le - i];
    }
    for (int i = 0; i < *nl; i++) {
        lx[i] = cx[le + i];
        ly[i] = cy[le + i];
    }
    return increasing(ux, *nu) && increasing(lx, *nl) &&
           !crossing(ux, uy, *nu, lx, ly, *nl);
}

static bool
own_valid(struct draw *d, int *nu_n, int *nl_n)
{
    int m = 0, cap = d->nu + d->nl_out;
    double *c = malloc(sizeof(double) * 8 * (size_t)cap);
    if (!c)
        return false;
    double *cx = c, *cy = c + cap, *buf = c + 2 * cap;
    for (int i = d->nu - 1; i >= 0; i--, m++) {
        cx[m] = d->ux[i];
        cy[m] = d->uy[i];
    }
    int from = d->lx[0] == d->ux[0] && d->ly[0] == d->uy[0] ? 1 : 0;
    for (int i = from; i < d->nl_out; i++, m++) {
        cx[m] = d->lx[i];
        cy[m] = d->ly[i];
    }
    bool ok = true;
    for (int i = 1; i < m && ok; i++) /* duplicates are redrawn */
        ok = !(cx[i] == cx[i - 1] && cy[i] == cy[i - 1]);
    double mx = 0.5 * (cx[0] + cx[m - 1]), my = 0.5 * (cy[0] + cy[m - 1]);
    int le = 0, far = 0;
    for (int i = 1; i < m; i++) {
        double di = hypot(cx[i] - mx, cy[i] - my);
        if (cx[i] < cx[le] ||
            (cx[i] == cx[le] && di > hypot(cx[le] - mx, cy[le] - my)))
            le = i;
        if (di > hypot(cx[far] - mx, cy[far] - my))
            far = i;
    }
    double *nx = c + 6 * cap, *ny = c + 7 * cap; /* normalized contour */
    double ax = mx - cx[le];
    bool kept = false;
    if (ok && ax > 0.0) {
        for (int i = 0; i < m; i++) {
            nx[i] = (cx[i] - cx[le]) / ax;
            ny[i] = (cy[i] - cy[le]) / ax;
        }
        kept = split_ok(nx, ny, m, le, buf, nu_n, nl_n);
    }
    if (ok && !kept) {
        double bx = mx - cx[far], by = my - cy[far], c2 = bx * bx + by * by;
        for (int i = 0; i < m; i++) {
            double dx = cx[i] - cx[far], dy = cy[i] - cy[far];
            nx[i] = (bx * dx + by * dy) / c2;
            ny[i] = (bx * dy - by * dx) / c2;
        }
        ok = c2 > 0.0 && split_ok(nx, ny, m, far, buf, nu_n, nl_n);
    }
    if (ok) { /* keep the normalized x for the recipes' segments */
        memcpy(d->nxu, buf, sizeof(double) * (size_t)*nu_n);
        memcpy(d->nxl, buf + 2 * m, sizeof(double) * (size_t)*nl_n);
    }
    free(c);
    return ok;
}

/* ------------------------------------------------------------------ */
/* drawing and degrading                                               */

static void
draw_free(struct draw *d)
{
    free(d->xu); /* one block holds every array */
    memset(d, 0, sizeof *d);
}

static bool
draw_alloc(struct draw *d)
{
    size_t nu = (size_t)d->nu, nl = (size_t)d->nl;
    double *b = malloc(sizeof(double) * (9 * nu + 9 * nl));
    if (!b)
        return false;
    d->xu = b;
    d->yu = b + nu;
    d->zu = b + 2 * nu;
    d->ux = b + 3 * nu;
    d->uy = b + 4 * nu;
    d->xl = b + 7 * nu;
    d->yl = d->xl + nl;
    d->zl = d->xl + 2 * nl;
    d->lx = d->xl + 3 * nl;
    d->ly = d->xl + 4 * nl;
    d->nxu = d->xl + 7 * nl;   /* nu + nl entries */
    d->nxl = d->nxu + nu + nl; /* nu + nl entries */
    return true;
}

/* Shape, counts and spacing; false when no realistic shape was found. */
static bool
draw_shape(struct stress_rng *r, int max_points, struct draw *d)
{
    static const double fam_p[] = {0.28, 0.20, 0.32, 0.20};
    static const double sp_p[] = {0.34, 0.16, 0.14, 0.16, 0.20};
    enum stress_family f = (enum stress_family)stress_rng_pick(r, fam_p, 4);
    double tc = f == STRESS_SUPERCRITICAL ? stress_rng_range(r, 0.08, 0.17)
                                          : stress_rng_range(r, 0.04, 0.21);
    double gap =
        stress_rng_uniform(r) < 0.4 ? 0.0 : stress_rng_range(r, 0.001, 0.01);
    d->nu = (int)lround(stress_rng_log(r, 25.0, (double)max_points));
    d->nl = stress_rng_uniform(r) < 0.5
                ? d->nu
                : (int)lround(d->nu * stress_rng_range(r, 0.7, 1.3));
    d->nl = d->nl < 25 ? 25 : (d->nl > max_points ? max_points : d->nl);
    d->spacing = (enum stress_spacing)stress_rng_pick(r, sp_p, 5);
    if (!stress_shape_draw(r, f, tc, gap, &d->shape) || !draw_alloc(d))
        return false;
    double *su = d->ux, *sl = d->lx; /* stations, overwritten later */
    stress_spacing(r, d->spacing, d->nu, su);
    if (d->nl == d->nu && stress_rng_uniform(r) < 0.7)
        memcpy(sl, su, sizeof(double) * (size_t)d->nu);
    else
        stress_spacing(r, d->spacing, d->nl, sl);
    stress_shape_surface(&d->shape, true, su, d->nu, d->xu, d->yu);
    stress_shape_surface(&d->shape, false, sl, d->nl, d->xl, d->yl);
    if (gap == 0.0) { /* closed TE: one point, shared exactly */
        d->xl[d->nl - 1] = d->xu[d->nu - 1];
        d->yl[d->nl - 1] = d->yu[d->nu - 1];
    }
    return true;
}

/* Noise, rounding, format and frame parameters. */
static void
draw_degradations(struct stress_rng *r, struct draw *d)
{
    static const double noise_p[] = {0.3, 0.35, 0.2, 0.15};
    static const double dec_p[] = {0.45, 0.3, 0.25};
    static const double fmt_p[] = {0.38, 0.22, 0.14, 0.14, 0.12};
    static const double scales[] = {250.0, 1000.0, 0.3, 100.0, 1.5};
    d->noise = stress_rng_pick(r, noise_p, 4);
    d->sigma = stress_rng_log(r, 1e-5, 3e-4);
    d->n_bumps = stress_rng_int(r, 1, 4);
    for (int b = 0; b < d->n_bumps; b++) {
        d->bump_upper[b] = stress_rng_uniform(r) < 0.5;
        d->bump_c[b] = stress_rng_range(r, 0.03, 0.95);
        d->bump_w[b] = stress_rng_range(r, 0.005, 0.05);
        d->bump_a[b] = stress_rng_range(r, 2e-5, 3e-4) *
                       (stress_rng_uniform(r) < 0.5 ? -1.0 : 1.0);
    }
    for (int i = 0; i < d->nu; i++)
        d->zu[i] = stress_rng_normal(r);
    for (int i = 0; i < d->nl; i++)
        d->zl[i] = stress_rng_normal(r);
    d->dec =
        stress_rng_uniform(r) < 0.55 ? 4 + stress_rng_pick(r, dec_p, 3) : -1;
    d->fmt = (enum fmt_kind)stress_rng_pick(r, fmt_p, 5);
    if (stress_rng_uniform(r) < 0.4) {
        int ch = stress_rng_int(r, 0, 3);
        d->tra = ch == 0 || ch == 3;
        d->scl = ch == 1 || ch == 3;
        d->rot = ch == 2 || ch == 3 || stress_rng_uniform(r) < 0.3;
        d->tx = round(stress_rng_range(r, -0.3, 0.6) * 1e4) / 1e4;
        d->ty = round(stress_rng_range(r, -0.05, 0.05) * 1e4) / 1e4;
        d->scale = scales[stress_rng_int(r, 0, 4)];
        d->angle = round(stress_rng_range(r, 1.0, 5.0) * 1e2) / 1e2 *
                   (stress_rng_uniform(r) < 0.5 ? -1.0 : 1.0);
    }
    d->crlf = stress_rng_uniform(r) < 0.08;
    d->style = stress_rng_int(r, 0, 2);
    d->split_le = (d->fmt == F_LEDNICER || d->fmt == F_JSON_SURF) &&
                  stress_rng_uniform(r) < 0.12;
}

/* Noise weight: fades over the first 0.2 % of chord (and near a closed
 * TE), where a digitising error moves a point along the surface. */
static double
fade(const double *x, int n, int i, bool closed)
{
    if (i == 0 || i == n - 1)
        return 0.0;
    double w = sqrt(fmin(1.0, fabs(x[i]) / 0.002));
    if (closed)
        w *= sqrt(fmin(1.0, fmax(0.0, (x[n - 1] - x[i]) / 0.002)));
    return w;
}

/* One surface degraded: noise times ns, frame, rounding. */
static void
degrade(const struct draw *d, bool upper, double ns, double *ox, double *oy)
{
    const double *x = upper ? d->xu : d->xl, *y = upper ? d->yu : d->yl;
    const double *z = upper ? d->zu : d->zl;
    int n = upper ? d->nu : d->nl;
    bool closed = d->shape.te_gap == 0.0;
    double ca = cos(d->angle * PI / 180.0), sa = sin(d->angle * PI / 180.0);
    for (int i = 0; i < n; i++) {
        double w = fade(x, n, i, closed), yy = y[i], xx = x[i];
        if (d->noise & 1)
            yy += ns * d->sigma * w * z[i];
        for (int b = 0; (d->noise & 2) && b < d->n_bumps; b++)
            if (d->bump_upper[b] == upper) {
                double q = (x[i] - d->bump_c[b]) / d->bump_w[b];
                yy += ns * d->bump_a[b] * w * exp(-q * q);
            }
        if (d->rot) {
            double rx = ca * xx - sa * yy, ry = sa * xx + ca * yy;
            xx = rx;
            yy = ry;
        }
        double sc = d->scl ? d->scale : 1.0;
        xx *= sc;
        yy *= sc;
        if (d->tra) {
            xx += d->tx * sc;
            yy += d->ty * sc;
        }
        ox[i] = round_dec(xx, d->dec);
        oy[i] = round_dec(yy, d->dec);
    }
}

/* Degrades until the own check accepts: more decimals first, then less
 * noise (8 attempts). */
static bool
degrade_valid(struct draw *d, int *nu_n, int *nl_n)
{
    double ns = 1.0;
    for (int attempt = 0; attempt < 8; attempt++) {
        degrade(d, true, ns, d->ux, d->uy);
        degrade(d, false, ns, d->lx, d->ly);
        d->nl_out = d->nl;
        if (d->split_le) { /* the lower surface without the LE point */
            memmove(d->lx, d->lx + 1, sizeof(double) * (size_t)(d->nl - 1));
            memmove(d->ly, d->ly + 1, sizeof(double) * (size_t)(d->nl - 1));
            d->nl_out--;
        }
        if (own_valid(d, nu_n, nl_n))
            return true;
        if (d->dec >= 0 && d->dec < 6)
            d->dec++;
        else if (d->dec >= 0)
            d->dec = -1;
        else
            ns *= 0.5;
    }
    return false;
}

/* ------------------------------------------------------------------ */
/* file text                                                           */

/* A growable text buffer. */
struct sbuf {
    char *s;    /* NUL-terminated text */
    size_t len; /* its length */
    size_t cap; /* bytes allocated */
    bool bad;   /* an allocation failed */
};

static void
sb_put(struct sbuf *b, const char *text)
{
    size_t n = strlen(text);
    if (b->bad)
        return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *s = realloc(b->s, cap);
        if (!s) {
            b->bad = true;
            return;
        }
        b->s = s;
        b->cap = cap;
    }
    memcpy(b->s + b->len, text, n + 1);
    b->len += n;
}

static void
fmt_num(char *out, size_t size, double v, int dec)
{
    if (dec < 0)
        snprintf(out, size, "%.17g", v);
    else
        snprintf(out, size, "%.*f", dec, v);
}

static void
put_point(struct sbuf *b, double x, double y, int dec, int style,
          const char *nl)
{
    char xs[40], ys[40], line[100];
    fmt_num(xs, sizeof xs, x, dec);
    fmt_num(ys, sizeof ys, y, dec);
    if (style == 1)
        snprintf(line, sizeof line, "  %10s  %11s%s", xs, ys, nl);
    else
        snprintf(line, sizeof line, "%s%s%s%s", xs, style == 2 ? "\t" : " ", ys,
                 nl);
    sb_put(b, line);
}

static void
selig_text(const struct draw *d, const char *name, struct sbuf *b)
{
    const char *nl = d->crlf ? "\r\n" : "\n";
    sb_put(b, name);
    sb_put(b, nl);
    for (int i = d->nu - 1; i >= 0; i--)
        put_point(b, d->ux[i], d->uy[i], d->dec, d->style, nl);
    for (int i = 1; i < d->nl_out; i++)
        put_point(b, d->lx[i], d->ly[i], d->dec, d->style, nl);
}

static void
lednicer_text(const struct draw *d, const char *name, struct sbuf *b)
{
    const char *nl = d->crlf ? "\r\n" : "\n";
    char line[200];
    snprintf(line, sizeof line, "%.64s%s%s       %d.       %d.%s%s", name, nl,
             nl, d->nu, d->nl_out, nl, nl);
    sb_put(b, line);
    for (int i = 0; i < d->nu; i++)
        put_point(b, d->ux[i], d->uy[i], d->dec, 0, nl);
    sb_put(b, nl);
    for (int i = 0; i < d->nl_out; i++)
        put_point(b, d->lx[i], d->ly[i], d->dec, 0, nl);
}

static cJSON *
points_json(const double *x, const double *y, int from, int to, int step)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = from; a && i != to; i += step) {
        cJSON *p = cJSON_CreateArray();
        cJSON_AddItemToArray(p, cJSON_CreateNumber(x[i]));
        cJSON_AddItemToArray(p, cJSON_CreateNumber(y[i]));
        cJSON_AddItemToArray(a, p);
    }
    return a;
}

/* The file text of d in its format. */
static char *
file_text(const struct draw *d, const char *name, size_t *len)
{
    struct sbuf b = {NULL, 0, 0, false};
    if (d->fmt == F_SELIG || d->fmt == F_JSON_TEXT)
        selig_text(d, name, &b);
    else if (d->fmt == F_LEDNICER)
        lednicer_text(d, name, &b);
    if (b.bad) {
        free(b.s);
        return NULL;
    }
    if (d->fmt == F_SELIG || d->fmt == F_LEDNICER) {
        *len = b.len;
        return b.s;
    }
    cJSON *o = cJSON_CreateObject();
    if (d->fmt == F_JSON_TEXT) {
        cJSON_AddStringToObject(o, "text", b.s);
        cJSON_AddStringToObject(o, "format", "auto");
    } else if (d->fmt == F_JSON_COORDS) {
        cJSON_AddStringToObject(o, "name", name);
        cJSON *c = points_json(d->ux, d->uy, d->nu - 1, -1, -1);
        cJSON *l = points_json(d->lx, d->ly, 1, d->nl_out, 1);
        while (l && cJSON_GetArraySize(l) > 0)
            cJSON_AddItemToArray(c, cJSON_DetachItemFromArray(l, 0));
        cJSON_Delete(l);
        cJSON_AddItemToObject(o, "coordinates", c);
    } else {
        cJSON_AddStringToObject(o, "name", name);
        cJSON_AddItemToObject(o, "upper",
                              points_json(d->ux, d->uy, 0, d->nu, 1));
        cJSON_AddItemToObject(o, "lower",
                              points_json(d->lx, d->ly, 0, d->nl_out, 1));
    }
    free(b.s);
    char *s = cJSON_PrintUnformatted(o);
    cJSON_Delete(o);
    *len = s ? strlen(s) : 0;
    return s;
}

/* ------------------------------------------------------------------ */
/* recipes                                                             */

/* 0-based index of the point of x nearest xs (first on a tie). */
static int
nearest(const double *x, int n, double xs)
{
    int best = 0;
    for (int i = 1; i < n; i++)
        if (fabs(x[i] - xs) < fabs(x[best] - xs))
            best = i;
    return best;
}

/* A segment [a, e] that leaves a free point on the surface x (n points:
 * n1 < n2 - 1, method.md 2.4 (10)); false after 20 draws. */
static bool
draw_segment(struct stress_rng *r, const double *x, int n, double *a, double *e)
{
    for (int k = 0; k < 20; k++) {
        *a = round(stress_rng_range(r, 0.0, 0.55) * 1e3) / 1e3;
        *e = stress_rng_uniform(r) < 0.3
                 ? 1.0
                 : round(stress_rng_range(r, *a + 0.08, 1.0) * 1e3) / 1e3;
        if (*a == 0.0 && *e == 1.0)
            *a = 0.02;
        int n1 = *a <= 0.0 ? 1 : nearest(x, n, *a) + 1;
        int n2 = *e >= 1.0 ? n : nearest(x, n, *e) + 1;
        if (n1 < n2 - 1)
            return true;
    }
    return false;
}

/* One random step appended to b, for the normalized surfaces of d. */
static void
random_step(struct stress_rng *r, const struct draw *d, struct sbuf *b)
{
    int nu = d->nu_n, nl = d->nl_n;
    static const double surf_p[] = {0.42, 0.42, 0.16};
    static const double betas[] = {0.5, 2.0, 5.0};
    static const char *const names[] = {"upper", "lower", "le"};
    int surf = stress_rng_pick(r, surf_p, 3);
    double eps = round(stress_rng_log(r, 5e-4, 5e-2) * 1e6) / 1e6;
    char t[200];
    snprintf(t, sizeof t, "{\"surface\":\"%s\",\"epsilon\":%.6f", names[surf],
             eps);
    sb_put(b, t);
    if (surf == 2) {
        if (stress_rng_uniform(r) < 0.15)
            sb_put(b, ",\"fix_le_point\":true");
        if (stress_rng_uniform(r) < 0.15) {
            snprintf(t, sizeof t, ",\"beta\":%g",
                     betas[stress_rng_int(r, 0, 2)]);
            sb_put(b, t);
        }
        sb_put(b, "}");
        return;
    }
    bool full = stress_rng_uniform(r) < 0.45, stations = false;
    double a, e;
    if (!full && draw_segment(r, surf == 0 ? d->nxu : d->nxl,
                              surf == 0 ? nu : nl, &a, &e)) {
        snprintf(t, sizeof t, ",\"segment\":[%.3f,%.3f]", a, e);
        sb_put(b, t);
    }
    if (stress_rng_uniform(r) < 0.35) {
        int k = stress_rng_int(r, 1, 3);
        double at[3];
        for (int i = 0; i < k; i++)
            at[i] = round(stress_rng_range(r, 0.05, 0.95) * 1e3) / 1e3;
        for (int i = 1; i < k; i++) /* sort (k <= 3) */
            for (int j = i; j > 0 && at[j] < at[j - 1]; j--) {
                double s = at[j];
                at[j] = at[j - 1];
                at[j - 1] = s;
            }
        sb_put(b, ",\"thickness\":{\"at\":[");
        for (int i = 0; i < k; i++) {
            if (i > 0 && at[i] == at[i - 1])
                continue;
            snprintf(t, sizeof t, "%s%.3f", i ? "," : "", at[i]);
            sb_put(b, t);
        }
        sb_put(b, "]");
        if (stress_rng_uniform(r) < 0.2)
            sb_put(b, ",\"max\":true");
        if (stress_rng_uniform(r) < 0.2)
            sb_put(b, ",\"mode\":\"exact\"");
        sb_put(b, "}");
        stations = true;
    } else if (stress_rng_uniform(r) < 0.08) {
        sb_put(b, ",\"thickness\":{\"max\":true}");
        stations = true;
    }
    double u = stress_rng_uniform(r);
    int n = surf == 0 ? nu : nl;
    if (full && !stations && u < 0.1) { /* an integer n0 */
        int lo = (n - 4) / 2 > 1 ? (n - 4) / 2 : 1;
        snprintf(t, sizeof t, ",\"knot_reduction\":%d",
                 stress_rng_int(r, lo, n - 4));
        sb_put(b, t);
    } else {
        sb_put(b, u < 0.6 ? ",\"knot_reduction\":\"auto\""
                          : ",\"knot_reduction\":\"off\"");
    }
    sb_put(b, "}");
}

static char *
random_recipe(struct stress_rng *r, const struct draw *d)
{
    static const double count_p[] = {0.45, 0.35, 0.20};
    int k = 1 + stress_rng_pick(r, count_p, 3);
    struct sbuf b = {NULL, 0, 0, false};
    sb_put(&b, "{\"steps\":[");
    for (int i = 0; i < k; i++) {
        if (i)
            sb_put(&b, ",");
        random_step(r, d, &b);
    }
    sb_put(&b, "]}");
    if (b.bad) {
        free(b.s);
        return NULL;
    }
    return b.s;
}

/* ------------------------------------------------------------------ */

static void
describe(const struct draw *d, struct stress_case *c)
{
    static const char *const noise[] = {"none", "gaussian", "bumps",
                                        "gaussian+bumps"};
    static const char *const fmts[] = {"selig", "lednicer", "json_coordinates",
                                       "json_surfaces", "json_text"};
    char frame[64] = "canonical";
    if (d->rot || d->scl || d->tra)
        snprintf(frame, sizeof frame, "%s%s%s", d->rot ? "rotated " : "",
                 d->scl ? "scaled " : "", d->tra ? "translated" : "");
    char dec[16] = "full";
    if (d->dec >= 0)
        snprintf(dec, sizeof dec, "%d", d->dec);
    snprintf(c->desc, sizeof c->desc,
             "%s t/c %.4f TE %s %d/%d points %s noise %s decimals %s %s %s%s",
             stress_family_name(d->shape.family), d->shape.tc,
             d->shape.te_gap > 0.0 ? "open" : "closed", d->nu, d->nl_out,
             stress_spacing_name(d->spacing), noise[d->noise], dec,
             fmts[d->fmt], frame, d->split_le ? " split-LE" : "");
}

void
stress_case_clear(struct stress_case *c)
{
    if (!c)
        return;
    free(c->text);
    for (int k = 0; k < STRESS_MAX_RECIPES; k++)
        free(c->recipe[k]);
    memset(c, 0, sizeof *c);
}

int
stress_gen_case(uint64_t seed, int index, int n_recipes, int max_points,
                struct stress_case *c)
{
    memset(c, 0, sizeof *c);
    struct stress_rng r;
    stress_rng_seed(&r, seed, (uint64_t)index);
    struct draw d;
    memset(&d, 0, sizeof d);
    max_points = max_points < 25 ? 25 : (max_points > 5000 ? 5000 : max_points);
    n_recipes =
        n_recipes < 1
            ? 1
            : (n_recipes > STRESS_MAX_RECIPES ? STRESS_MAX_RECIPES : n_recipes);
    if (!draw_shape(&r, max_points, &d)) {
        draw_free(&d);
        return 1;
    }
    draw_degradations(&r, &d);
    int nu_n = 0, nl_n = 0;
    if (!degrade_valid(&d, &nu_n, &nl_n)) {
        draw_free(&d);
        return 1;
    }
    snprintf(c->id, sizeof c->id, "g%05d", index);
    describe(&d, c);
    char name[64];
    snprintf(name, sizeof name, "%s stress %s",
             stress_family_name(d.shape.family), c->id);
    c->text = file_text(&d, name, &c->len);
    c->json = d.fmt != F_SELIG && d.fmt != F_LEDNICER;
    d.nu_n = nu_n;
    d.nl_n = nl_n;
    c->n_upper = nu_n;
    c->n_lower = nl_n;
    c->n_recipes = n_recipes;
    c->recipe[0] = strdup("{\"preset\":\"cleanup\"}");
    for (int k = 1; k < n_recipes; k++)
        c->recipe[k] = random_recipe(&r, &d);
    draw_free(&d);
    bool ok = c->text != NULL;
    for (int k = 0; k < n_recipes; k++)
        ok = ok && c->recipe[k];
    if (!ok) {
        stress_case_clear(c);
        return -1;
    }
    return 0;
}
