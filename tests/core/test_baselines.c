/*
 * test_baselines.c - the two baseline smoothers of method.md 6.
 *
 * Smoothing spline: the shipped reference case (values, rho, abar), the
 * epsilon search on real files and a synthetic noisy surface (E meets
 * epsilon, endpoints and held points bit-identical), the values checked
 * against an independent dense solution of the same problem at the
 * reported rho (values form g' Q R^-1 Q' g, no Reinsch system), the limits
 * epsilon -> 0 (rho grows, the interpolant) and epsilon too large (the
 * straight line in t), noise removal. CDISC: the reference case to
 * rounding level, one sweep against an independent Akima evaluation,
 * points outside the segment bit-identical, lambda = 1 the identity, the
 * early stop at the first sweep reaching the target, invariance of data
 * linear in t under CF_CDISC_PARAM_T, thickness rescaling. Both: the
 * workspace stays good for CFACS steps, and every error path.
 */
#include "../check.h"
#include "core/baseline.h"
#include "core/smoother.h"
#include "testutil.h"

#include <cJSON.h>
#include <stdio.h>
#include <string.h>

static cf_smoother *sm;

/* ---------------------------------------------------------------- utils */

static double *
read_array(const cJSON *obj, const char *key, int *n)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(obj, key);
    *n = cJSON_GetArraySize(arr);
    if (*n <= 0)
        return NULL;
    double *v = malloc(sizeof(double) * (size_t)*n);
    int i = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, arr) { v[i++] = it->valuedouble; }
    return v;
}

static char *
slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long sz = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)sz + 1);
    if (buf && fread(buf, 1, (size_t)sz, f) != (size_t)sz) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf)
        buf[sz] = '\0';
    return buf;
}

static double
epsilon_of(const double *v, const double *y, int n)
{
    double ss = 0.0;
    for (int i = 0; i < n; i++)
        ss += (v[i] - y[i]) * (v[i] - y[i]);
    return 100.0 * sqrt(ss / n);
}

static double
max_diff(const double *a, const double *b, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static bool
same_bits(const double *a, const double *b)
{
    return memcmp(a, b, sizeof(double)) == 0;
}

/* Dense Cholesky of an SPD m x m matrix (row-major, lower in place). */
static int
dense_cholesky(double *a, int m)
{
    for (int j = 0; j < m; j++) {
        double d = a[j * m + j];
        for (int k = 0; k < j; k++)
            d -= a[j * m + k] * a[j * m + k];
        if (!(d > 0.0))
            return -1;
        a[j * m + j] = sqrt(d);
        for (int i = j + 1; i < m; i++) {
            double s = a[i * m + j];
            for (int k = 0; k < j; k++)
                s -= a[i * m + k] * a[j * m + k];
            a[i * m + j] = s / a[j * m + j];
        }
    }
    return 0;
}

static void
dense_cholesky_solve(const double *l, int m, double *b)
{
    for (int i = 0; i < m; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= l[i * m + k] * b[k];
        b[i] = s / l[i * m + i];
    }
    for (int i = m - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < m; k++)
            s -= l[k * m + i] * b[k];
        b[i] = s / l[i * m + i];
    }
}

/* The natural smoothing spline at rho by the values form (Green and
 * Silverman 1994, Thm 2.1): int f''^2 = g' K g, K = Q R^-1 Q'; minimise
 * rho sum_free (y - g)^2 + g'Kg with g = y at held points, i.e.
 * (rho I + K_FF) g_F = rho y_F - K_FH y_H, dense. 0 on success. */
static int
dense_spline(const double *t, const double *y, const bool *held, int n,
             double rho, double *g)
{
    int m = n - 2;
    double *q = calloc((size_t)n * m, sizeof(double)); /* n x m */
    double *r = calloc((size_t)m * m, sizeof(double));
    double *x = malloc(sizeof(double) * (size_t)m * n); /* R^-1 Q', m x n */
    double *k = calloc((size_t)n * n, sizeof(double));
    double *col = malloc(sizeof(double) * (size_t)m);
    int *fidx = malloc(sizeof(int) * (size_t)n), nf = 0;
    for (int j = 0; j < m; j++) {
        int c = j + 1;
        double h0 = t[c] - t[c - 1], h1 = t[c + 1] - t[c];
        q[(c - 1) * m + j] = 1.0 / h0;
        q[c * m + j] = -1.0 / h0 - 1.0 / h1;
        q[(c + 1) * m + j] = 1.0 / h1;
        r[j * m + j] = (h0 + h1) / 3.0;
        if (j + 1 < m)
            r[j * m + j + 1] = r[(j + 1) * m + j] = h1 / 6.0;
    }
    int rc = dense_cholesky(r, m);
    for (int i = 0; i < n && rc == 0; i++) {
        for (int j = 0; j < m; j++)
            col[j] = q[i * m + j];
        dense_cholesky_solve(r, m, col);
        for (int j = 0; j < m; j++)
            x[j * n + i] = col[j];
    }
    for (int i = 0; i < n && rc == 0; i++)
        for (int l = 0; l < n; l++) {
            double s = 0.0;
            for (int j = 0; j < m; j++)
                s += q[i * m + j] * x[j * n + l];
            k[i * n + l] = s;
        }
    for (int i = 0; i < n; i++)
        if (!held[i])
            fidx[nf++] = i;
    double *a = malloc(sizeof(double) * (size_t)nf * nf);
    double *b = malloc(sizeof(double) * (size_t)nf);
    for (int p = 0; p < nf && rc == 0; p++) {
        int i = fidx[p];
        b[p] = rho * y[i];
        for (int l = 0; l < n; l++)
            if (held[l])
                b[p] -= k[i * n + l] * y[l];
        for (int s2 = 0; s2 < nf; s2++)
            a[p * nf + s2] = k[i * n + fidx[s2]] + (p == s2 ? rho : 0.0);
    }
    if (rc == 0)
        rc = tu_dense_solve(a, b, nf);
    for (int i = 0; i < n; i++)
        g[i] = y[i];
    for (int p = 0; p < nf && rc == 0; p++)
        g[fidx[p]] = b[p];
    free(q);
    free(r);
    free(x);
    free(k);
    free(col);
    free(fidx);
    free(a);
    free(b);
    return rc;
}

/* Held mask of a spline step from its info (segment, held stations). */
static void
held_mask(const struct cf_step_info *info, bool hold, int n, bool *held)
{
    for (int i = 0; i < n; i++)
        held[i] = i <= info->n1 - 1 || i >= info->n2 - 1;
    if (hold)
        for (int k = 0; k < info->n_stations; k++)
            held[info->station_index[k] - 1] = true;
}

/* Checks v against the dense solution at the reported rho. */
static void
check_dense(const char *what, const double *x, const double *y,
            const double *v, int n, const struct cf_step_info *info,
            bool hold)
{
    double *t = malloc(sizeof(double) * (size_t)n);
    double *g = malloc(sizeof(double) * (size_t)n);
    bool *held = malloc(sizeof(bool) * (size_t)n);
    for (int i = 0; i < n; i++)
        t[i] = i == 0 ? 0.0 : pow(x[i] - x[0], info->alpha_bar);
    held_mask(info, hold, n, held);
    int rc = dense_spline(t, y, held, n, info->rho, g);
    CHECK(rc == 0, "%s: dense solve", what);
    double dev = max_diff(v, g, n), chg = max_diff(v, y, n);
    CHECK(rc == 0 && dev <= 1e-7 * chg,
          "%s: differs from the dense solution by %.3g (change %.3g)", what,
          dev, chg);
    free(t);
    free(g);
    free(held);
}

/* A noisy NACA-like surface on a cosine grid: y = clean + noise. */
static void
synthetic(int n, double amp, double *x, double *y, double *clean)
{
    unsigned long s = 2385u;
    for (int i = 0; i < n; i++) {
        double xi = 0.5 * (1.0 - cos(M_PI * i / (n - 1)));
        double c = 0.6 * (0.2969 * sqrt(xi) - 0.126 * xi - 0.3516 * xi * xi +
                          0.2843 * xi * xi * xi - 0.1036 * xi * xi * xi * xi);
        s = s * 6364136223846793005ul + 1442695040888963407ul;
        double u = (double)(s >> 11) / 9007199254740992.0; /* [0, 1) */
        x[i] = xi;
        clean[i] = c;
        y[i] = (i == 0 || i == n - 1) ? c : c + amp * (2.0 * u - 1.0);
    }
}

static struct cf_airfoil
one_surface(enum cf_surface s, const double *x, const double *y, int n)
{
    struct cf_airfoil af = {0};
    if (s == CF_UPPER) {
        af.n_upper = n, af.xu = x, af.yu = y;
    } else {
        af.n_lower = n, af.xl = x, af.yl = y;
    }
    return af;
}

/* ----------------------------------------------------- reference cases */

static void
test_reference(void)
{
    char *text = slurp("tests/data/reference/cases.json");
    cJSON *all = text ? cJSON_Parse(text) : NULL;
    CHECK(all != NULL, "reference cases parse");
    int seen = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, all)
    {
        const char *kind =
            cJSON_GetObjectItemCaseSensitive(c, "kind")->valuestring;
        bool spline = strcmp(kind, "smoothing_spline") == 0;
        if (!spline && strcmp(kind, "cdisc") != 0)
            continue;
        seen++;
        int n, ny, nr;
        double *x = read_array(c, "x", &n), *y = read_array(c, "y", &ny);
        double *ref = read_array(c, "ybar", &nr);
        double *v = malloc(sizeof(double) * (size_t)n);
        const cJSON *opt = cJSON_GetObjectItemCaseSensitive(c, "options");
        bool lower = strcmp(cJSON_GetObjectItemCaseSensitive(c, "surface")
                                ->valuestring,
                            "lower") == 0;
        enum cf_surface surf = lower ? CF_LOWER : CF_UPPER;
        struct cf_airfoil af = one_surface(surf, x, y, n);
        struct cf_step_info info;
        struct cf_error err;
        cf_error_init(&err);
        double den = max_diff(y, ref, n);
        double eps_ref =
            cJSON_GetObjectItemCaseSensitive(c, "eps_achieved")->valuedouble;
        if (spline) {
            struct cf_smoothing_spline_settings s;
            cf_smoothing_spline_settings_default(&s);
            s.surface = surf;
            s.epsilon =
                cJSON_GetObjectItemCaseSensitive(opt, "eps")->valuedouble;
            enum cf_status st =
                cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
            CHECK(st == CF_OK, "reference spline: %s", err.msg);
            double dev = max_diff(v, ref, n) / den;
            CHECK(dev <= 1e-4, "reference spline deviation %.3g", dev);
            CHECK(info.reached, "reference spline reached");
            CHECK_REL(info.epsilon_achieved, s.epsilon, 1e-6, "spline E");
            CHECK_REL(info.rho,
                      cJSON_GetObjectItemCaseSensitive(c, "rho")->valuedouble,
                      1e-4, "spline rho vs reference");
            CHECK_REL(info.alpha_bar,
                      cJSON_GetObjectItemCaseSensitive(c, "abar")->valuedouble,
                      1e-14, "spline abar");
            CHECK(same_bits(&v[0], &y[0]) && same_bits(&v[n - 1], &y[n - 1]),
                  "reference spline endpoints bit-identical");
            check_dense("reference spline", x, y, v, n, &info, false);
            printf("reference spline: deviation %.3g, rho %.9g, %d "
                   "factorizations, %.3f ms\n",
                   dev, info.rho, info.factorizations, info.elapsed_ms);
        } else {
            struct cf_cdisc_settings s;
            cf_cdisc_settings_default(&s);
            s.surface = surf;
            s.lambda =
                cJSON_GetObjectItemCaseSensitive(opt, "lam")->valuedouble;
            s.sweeps = cJSON_GetObjectItemCaseSensitive(opt, "iters")->valueint;
            s.x_start =
                cJSON_GetObjectItemCaseSensitive(opt, "xstart")->valuedouble;
            s.x_end =
                cJSON_GetObjectItemCaseSensitive(opt, "xend")->valuedouble;
            struct cf_cdisc_info ci;
            enum cf_status st =
                cf_smoother_cdisc(sm, &af, &s, v, &info, &ci, &err);
            CHECK(st == CF_OK, "reference cdisc: %s", err.msg);
            double dev = max_diff(v, ref, n) / den;
            CHECK(dev <= 1e-9, "reference cdisc deviation %.3g", dev);
            CHECK_REL(info.epsilon_achieved, eps_ref, 1e-9, "cdisc E");
            CHECK(ci.sweeps == s.sweeps, "cdisc ran %d sweeps", ci.sweeps);
            bool outside = true;
            for (int i = 0; i < n; i++)
                if ((i <= info.n1 - 1 || i >= info.n2 - 1) &&
                    !same_bits(&v[i], &y[i]))
                    outside = false;
            CHECK(outside && info.n1 == 7 && info.n2 == 93,
                  "reference cdisc: outside [%d, %d] bit-identical", info.n1,
                  info.n2);
            printf("reference cdisc: deviation %.3g, E %.12g, %.3f ms\n", dev,
                   info.epsilon_achieved, info.elapsed_ms);
        }
        free(x);
        free(y);
        free(ref);
        free(v);
    }
    CHECK(seen == 2, "both baseline reference cases seen (%d)", seen);
    cJSON_Delete(all);
    free(text);
}

/* ------------------------------------------------------ smoothing spline */

/* One full-chord (or segment) spline step on a surface; checks the search
 * and the exactness properties, and the dense solution. */
static void
spline_case(const char *what, const struct cf_airfoil *af, enum cf_surface s,
            double eps, double xs, double xe, int n_st, const double *st,
            bool hold)
{
    const double *x = s == CF_UPPER ? af->xu : af->xl;
    const double *y = s == CF_UPPER ? af->yu : af->yl;
    int n = s == CF_UPPER ? af->n_upper : af->n_lower;
    double *v = malloc(sizeof(double) * (size_t)n);
    struct cf_smoothing_spline_settings ss;
    cf_smoothing_spline_settings_default(&ss);
    ss.surface = s;
    ss.epsilon = eps;
    ss.x_start = xs;
    ss.x_end = xe;
    ss.n_stations = n_st;
    for (int k = 0; k < n_st; k++)
        ss.stations[k] = st[k];
    ss.hold_stations = hold;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status rc = cf_smoother_smoothing_spline(sm, af, &ss, v, &info,
                                                     &err);
    CHECK(rc == CF_OK, "%s: %s", what, err.msg);
    if (rc != CF_OK) {
        free(v);
        return;
    }
    double e = epsilon_of(v, y, n);
    CHECK(info.reached && fabs(e / eps - 1.0) <= 1e-6,
          "%s: E %.10g for epsilon %g (outcome %d)", what, e, eps,
          (int)info.outcome);
    CHECK_REL(info.epsilon_achieved, e, 1e-9, "reported E");
    bool fixed_ok = true;
    for (int i = 0; i < n; i++) {
        bool held = i <= info.n1 - 1 || i >= info.n2 - 1;
        for (int k = 0; hold && k < info.n_stations; k++)
            held = held || i == info.station_index[k] - 1;
        if (held && !same_bits(&v[i], &y[i]))
            fixed_ok = false;
    }
    CHECK(same_bits(&v[0], &y[0]) && same_bits(&v[n - 1], &y[n - 1]) &&
              fixed_ok,
          "%s: endpoints and held points bit-identical", what);
    CHECK(info.factorizations >= 1 && info.factorizations <= 20,
          "%s: %d factorizations", what, info.factorizations);
    CHECK_REL(info.theta + info.one_minus_theta, 1.0, 1e-15, "theta");
    check_dense(what, x, y, v, n, &info, hold);
    printf("spline %-28s eps %-6g rho %-12.6g %2d factorizations  S %.3g "
           "-> %.3g  extrema %d -> %d\n",
           what, eps, info.rho, info.factorizations, info.roughness_before,
           info.roughness_after, info.extrema_before, info.extrema_after);
    free(v);
}

static void
test_spline_files(void)
{
    const char *files[] = {"sc20714.dat", "rae2822.dat"};
    for (int f = 0; f < 2; f++) {
        struct tu_airfoil a;
        if (tu_load_normalized(files[f], &a) != 0) {
            CHECK(0, "cannot load %s", files[f]);
            continue;
        }
        char what[64];
        double eps[] = {0.001, 0.01, 0.05};
        for (int k = 0; k < 3; k++) {
            snprintf(what, sizeof what, "%s upper", files[f]);
            spline_case(what, &a.view, CF_UPPER, eps[k], 0.0, 1.0, 0, NULL,
                        false);
            snprintf(what, sizeof what, "%s lower", files[f]);
            spline_case(what, &a.view, CF_LOWER, eps[k], 0.0, 1.0, 0, NULL,
                        false);
        }
        double st[] = {0.15, 0.6};
        snprintf(what, sizeof what, "%s upper seg+held", files[f]);
        spline_case(what, &a.view, CF_UPPER, 0.01, 0.05, 0.9, 2, st, true);
        snprintf(what, sizeof what, "%s lower seg", files[f]);
        spline_case(what, &a.view, CF_LOWER, 0.005, 0.2, 0.7, 0, NULL, false);
        tu_airfoil_free(&a);
    }
}

/* Noise removal and the two limits on a synthetic noisy surface. */
static void
test_spline_synthetic(void)
{
    enum { N = 151 };
    double x[N], y[N], clean[N], v[N];
    synthetic(N, 1e-4, x, y, clean);
    struct cf_airfoil af = one_surface(CF_UPPER, x, y, N);
    spline_case("synthetic noisy", &af, CF_UPPER, 0.005, 0.0, 1.0, 0, NULL,
                false);
    struct cf_smoothing_spline_settings s;
    cf_smoothing_spline_settings_default(&s);
    s.surface = CF_UPPER;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    /* at about the noise level the result is closer to the clean shape */
    s.epsilon = 0.004;
    enum cf_status rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info,
                                                     &err);
    double before = epsilon_of(y, clean, N), after = epsilon_of(v, clean, N);
    CHECK(rc == CF_OK && after < 0.6 * before,
          "noise removed: RMS to the clean shape %.3g -> %.3g", before,
          after);
    /* epsilon -> 0: rho grows monotonically and the result tends to the
     * data (the interpolant), with the roughness S(v) -> S(y) */
    double last_rho = 0.0, last_dev = HUGE_VAL;
    bool mono = true;
    double epss[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
    for (int k = 0; k < 5; k++) {
        s.epsilon = epss[k];
        rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
        double dev = max_diff(v, y, N);
        if (rc != CF_OK || !info.reached || !(info.rho > last_rho) ||
            !(dev < last_dev))
            mono = false;
        last_rho = info.rho;
        last_dev = dev;
    }
    CHECK(mono, "epsilon -> 0: rho increases, max change decreases");
    CHECK(last_dev < 1e-7, "epsilon 1e-6: max change %.3g", last_dev);
    CHECK_REL(info.roughness_after, info.roughness_before, 1e-2,
              "epsilon 1e-6: S(v) ~ S(y)");
    /* epsilon beyond the straight line in t: "too large", the line */
    s.epsilon = 50.0;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.outcome == CF_EPSILON_TOO_LARGE &&
              !info.reached && info.epsilon_achieved < 50.0,
          "epsilon 50: too large (outcome %d, E %.4g)", (int)info.outcome,
          info.epsilon_achieved);
    double tn = pow(x[N - 1], info.alpha_bar), lin = 0.0;
    for (int i = 0; i < N; i++) {
        double t = pow(x[i], info.alpha_bar);
        lin = fmax(lin, fabs(v[i] - (y[0] + (y[N - 1] - y[0]) * t / tn)));
    }
    CHECK(lin <= 1e-6 * max_diff(y, v, N),
          "epsilon too large: the line in t through the endpoints (%.3g)",
          lin);
    /* epsilon = that E_max exactly: reached at the limit, theta = 0 */
    double emax = info.epsilon_achieved;
    s.epsilon = emax;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.reached && info.theta == 0.0 &&
              info.one_minus_theta == 1.0,
          "epsilon = E_max: reached with theta 0 (outcome %d)",
          (int)info.outcome);
    /* just below it: a positive rho, E still met */
    s.epsilon = 0.999 * emax;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.reached && info.rho > 0.0 &&
              fabs(epsilon_of(v, y, N) / s.epsilon - 1.0) <= 1e-6,
          "epsilon 0.999 E_max: reached at rho %.3g", info.rho);
    /* epsilon below what rho -> infinity resolves: too small */
    s.epsilon = 1e-30;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.outcome == CF_EPSILON_TOO_SMALL &&
              !info.reached && info.epsilon_achieved > 1e-30,
          "epsilon 1e-30: too small (outcome %d)", (int)info.outcome);
    /* a time limit already spent: the search stops after one solve */
    s.epsilon = 0.005;
    s.time_limit_ms = 1e-9;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.outcome == CF_SEARCH_LIMIT &&
              info.qp_solves == 1,
          "time limit: search limit after %d solves", info.qp_solves);
    s.time_limit_ms = 0.0;
    /* a segment whose held points are not collinear: too large gives the
     * natural spline through them, checked densely */
    s.epsilon = 50.0;
    s.x_start = 0.3;
    s.x_end = 0.6;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.outcome == CF_EPSILON_TOO_LARGE,
          "segment, epsilon 50: too large");
    check_dense("segment too large", x, y, v, N, &info, false);
    s.epsilon = 0.99 * info.epsilon_achieved;
    rc = cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
    CHECK(rc == CF_OK && info.reached && info.rho > 0.0,
          "segment, epsilon 0.99 E_max: reached at rho %.3g (outcome %d)",
          info.rho, (int)info.outcome);
    check_dense("segment near E_max", x, y, v, N, &info, false);
    /* O(n): a large grid takes no more solves */
    enum { NB = 8001 };
    double *xb = malloc(sizeof(double) * NB), *yb = malloc(sizeof(double) * NB);
    double *cb = malloc(sizeof(double) * NB), *vb = malloc(sizeof(double) * NB);
    synthetic(NB, 1e-4, xb, yb, cb);
    cf_smoother *big = cf_smoother_create(NB, &err);
    struct cf_airfoil afb = one_surface(CF_UPPER, xb, yb, NB);
    s.x_start = 0.0;
    s.x_end = 1.0;
    s.epsilon = 0.005;
    rc = big ? cf_smoother_smoothing_spline(big, &afb, &s, vb, &info, &err)
             : CF_ENOMEM;
    CHECK(rc == CF_OK && info.reached && info.factorizations <= 20,
          "8001 points: reached with %d factorizations", info.factorizations);
    printf("spline 8001 points: %d factorizations, %.2f ms\n",
           info.factorizations, info.elapsed_ms);
    cf_smoother_destroy(big);
    free(xb);
    free(yb);
    free(cb);
    free(vb);
}

/* ----------------------------------------------------------------- cdisc */

/* Akima's slope at point 3 of five points, his Eq. (1). */
static double
akima_t(const double *px, const double *py)
{
    double m[4];
    for (int j = 0; j < 4; j++)
        m[j] = (py[j + 1] - py[j]) / (px[j + 1] - px[j]);
    double a = fabs(m[3] - m[2]), b = fabs(m[1] - m[0]);
    if (a + b == 0.0)
        return 0.5 * (m[1] + m[2]);
    return (a * m[1] + b * m[2]) / (a + b);
}

/* Independent Akima interpolant of four points at xe: the two extra points
 * per end from the parabola through the three end points, at Akima's
 * abscissae x5 - x3 = x4 - x2 = x3 - x1, then his slopes on the extended
 * eight points and the cubic in Hermite basis form. */
static double
akima_reference(const double *px, const double *py, double xe)
{
    double ex[8], ey[8];
    for (int k = 0; k < 4; k++) {
        ex[k + 2] = px[k];
        ey[k + 2] = py[k];
    }
    for (int side = 0; side < 2; side++) {
        /* Akima's points 1, 2, 3 with 3 the end: the right end is ex[3..5],
         * the left end the mirror ex[4], ex[3], ex[2] */
        int i1 = side == 0 ? 3 : 4, i2 = side == 0 ? 4 : 3;
        int i3 = side == 0 ? 5 : 2;
        double x1 = ex[i1], x2 = ex[i2], x3 = ex[i3];
        double y1 = ey[i1], y2 = ey[i2], y3 = ey[i3];
        /* the parabola through them (Newton form) */
        double d1 = (y2 - y1) / (x2 - x1), d2 = (y3 - y2) / (x3 - x2);
        double c2 = (d2 - d1) / (x3 - x1);
        double x4 = x2 + (x3 - x1), x5 = x3 + (x3 - x1);
        double y4 = y1 + d1 * (x4 - x1) + c2 * (x4 - x1) * (x4 - x2);
        double y5 = y1 + d1 * (x5 - x1) + c2 * (x5 - x1) * (x5 - x2);
        int j4 = side == 0 ? 6 : 1, j5 = side == 0 ? 7 : 0;
        ex[j4] = x4;
        ey[j4] = y4;
        ex[j5] = x5;
        ey[j5] = y5;
    }
    int k = 2; /* interval [ex[k], ex[k+1]] holding xe */
    while (k < 4 && xe > ex[k + 1])
        k++;
    double tl = akima_t(ex + k - 2, ey + k - 2);
    double tr = akima_t(ex + k - 1, ey + k - 1);
    double h = ex[k + 1] - ex[k], u = (xe - ex[k]) / h;
    double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    return h00 * ey[k] + h10 * h * tl + h01 * ey[k + 1] + h11 * h * tr;
}

static void
test_cdisc_one_sweep(void)
{
    enum { N = 9 };
    const double x[N] = {0.0, 0.013, 0.061, 0.155, 0.32, 0.47, 0.66, 0.83,
                         1.0};
    const double y[N] = {0.0, 0.0213, 0.0447, 0.0602, 0.0688, 0.0671, 0.0573,
                         0.0362, 0.0019};
    double v[N], want[N];
    struct cf_airfoil af = one_surface(CF_UPPER, x, y, N);
    struct cf_cdisc_settings s;
    cf_cdisc_settings_default(&s);
    s.surface = CF_UPPER;
    s.sweeps = 1;
    s.lambda = 0.3;
    struct cf_step_info info;
    struct cf_cdisc_info ci;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status rc = cf_smoother_cdisc(sm, &af, &s, v, &info, &ci, &err);
    CHECK(rc == CF_OK && ci.sweeps == 1, "one sweep: %s", err.msg);
    for (int i = 0; i < N; i++) {
        want[i] = y[i];
        if (i == 0 || i == N - 1)
            continue;
        int lo = i - 2 < 0 ? 0 : (i - 2 > N - 5 ? N - 5 : i - 2);
        double px[4], py[4];
        int k = 0;
        for (int j = lo; j < lo + 5; j++)
            if (j != i) {
                px[k] = x[j];
                py[k++] = y[j];
            }
        want[i] = 0.3 * y[i] + 0.7 * akima_reference(px, py, x[i]);
    }
    double dev = max_diff(v, want, N), chg = max_diff(v, y, N);
    CHECK(dev <= 1e-14 * 0.07 && chg > 1e-4,
          "one sweep = independent Akima (dev %.3g, change %.3g)", dev, chg);
    CHECK(same_bits(&v[0], &y[0]) && same_bits(&v[N - 1], &y[N - 1]),
          "one sweep: endpoints bit-identical");
}

static void
test_cdisc_properties(void)
{
    struct tu_airfoil a;
    if (tu_load_normalized("sc20714.dat", &a) != 0) {
        CHECK(0, "cannot load sc20714.dat");
        return;
    }
    const struct cf_airfoil *af = &a.view;
    int n = af->n_upper;
    const double *y = af->yu;
    double *v = malloc(sizeof(double) * (size_t)n);
    double *w = malloc(sizeof(double) * (size_t)n);
    struct cf_cdisc_settings s;
    cf_cdisc_settings_default(&s);
    s.surface = CF_UPPER;
    s.x_start = 0.1;
    s.x_end = 0.6;
    struct cf_step_info info;
    struct cf_cdisc_info ci;
    struct cf_error err;
    cf_error_init(&err);
    /* outside the segment bit-identical, inside changed */
    enum cf_status rc = cf_smoother_cdisc(sm, af, &s, v, &info, &ci, &err);
    CHECK(rc == CF_OK, "cdisc segment: %s", err.msg);
    bool outside = true, inside = true;
    for (int i = 0; i < n; i++) {
        bool fixed = i <= info.n1 - 1 || i >= info.n2 - 1;
        if (fixed && !same_bits(&v[i], &y[i]))
            outside = false;
        if (!fixed && v[i] == y[i])
            inside = false;
    }
    CHECK(outside, "cdisc: points outside [%d, %d] bit-identical", info.n1,
          info.n2);
    CHECK(inside, "cdisc: every free point moved");
    CHECK(info.reached && info.theta == 0.0 && info.alpha_bar == 1.0 &&
              info.factorizations == 0,
          "cdisc info: no smoothing parameter");
    /* lambda = 1 is the identity, bit for bit, full chord */
    s.lambda = 1.0;
    s.x_start = 0.0;
    s.x_end = 1.0;
    rc = cf_smoother_cdisc(sm, af, &s, v, &info, NULL, &err);
    CHECK(rc == CF_OK && memcmp(v, y, sizeof(double) * (size_t)n) == 0 &&
              info.epsilon_achieved == 0.0,
          "lambda = 1 changes nothing");
    /* the wall-time budget: a tiny one stops after the first sweep with
     * CF_SEARCH_LIMIT; a negative one is refused */
    s.lambda = 0.5;
    s.sweeps = 100000;
    s.time_limit_ms = 1e-6;
    rc = cf_smoother_cdisc(sm, af, &s, v, &info, &ci, &err);
    CHECK(rc == CF_OK && info.outcome == CF_SEARCH_LIMIT && ci.sweeps == 1,
          "cdisc time limit: outcome %d after %d sweeps", (int)info.outcome,
          ci.sweeps);
    s.time_limit_ms = -1.0;
    CHECK(cf_smoother_cdisc(sm, af, &s, v, &info, &ci, &err) == CF_EINVAL,
          "negative cdisc time limit refused");
    s.time_limit_ms = 0.0;
    /* the early stop: the first sweep whose E reaches the target */
    s.lambda = 0.5;
    s.sweeps = 100;
    s.epsilon = 0.1;
    rc = cf_smoother_cdisc(sm, af, &s, v, &info, &ci, &err);
    int k = ci.sweeps;
    CHECK(rc == CF_OK && info.reached && k > 1 && k < 100 &&
              info.epsilon_achieved >= 0.1,
          "early stop after %d sweeps, E %.6g", k, info.epsilon_achieved);
    s.epsilon = 0.0;
    s.sweeps = k;
    rc = cf_smoother_cdisc(sm, af, &s, w, &info, &ci, &err);
    CHECK(rc == CF_OK && memcmp(v, w, sizeof(double) * (size_t)n) == 0,
          "early stop = the same number of plain sweeps");
    s.sweeps = k - 1;
    rc = cf_smoother_cdisc(sm, af, &s, w, &info, &ci, &err);
    CHECK(rc == CF_OK && info.epsilon_achieved < 0.1,
          "one sweep fewer stays below the target (E %.6g)",
          info.epsilon_achieved);
    /* a target out of reach in the sweeps: too large, every sweep run */
    s.sweeps = 20;
    s.epsilon = 10.0;
    rc = cf_smoother_cdisc(sm, af, &s, v, &info, &ci, &err);
    CHECK(rc == CF_OK && info.outcome == CF_EPSILON_TOO_LARGE &&
              !info.reached && ci.sweeps == 20,
          "unreachable target: too large after all sweeps");
    /* rescaling at stations: held thickness, shape moved ahead of the
     * segment (the paper's blunter LE), endpoints kept */
    s.epsilon = 0.0;
    s.sweeps = 100;
    s.x_start = 0.04;
    s.x_end = 0.9;
    s.n_stations = 2;
    s.stations[0] = 0.6;
    s.stations[1] = 0.15;
    s.thickness_max = true;
    rc = cf_smoother_cdisc(sm, af, &s, w, &info, &ci, &err);
    CHECK(rc == CF_OK, "cdisc with stations: %s", err.msg);
    double loss = 0.0;
    for (int q = 0; q < info.n_stations; q++)
        loss = fmax(loss, info.thickness_before[q] - info.thickness_after[q]);
    s.rescale_thickness = true;
    struct cf_step_info si;
    rc = cf_smoother_cdisc(sm, af, &s, v, &si, &ci, &err);
    CHECK(rc == CF_OK && ci.n_scaled == 3, "rescaled: %s (%d points)",
          err.msg, ci.n_scaled);
    bool held = true, rising = true, ahead = false;
    double left = 0.0;
    for (int q = 0; q < ci.n_scaled; q++) {
        int i = ci.scale_index[q] - 1;
        held = held && same_bits(&v[i], &y[i]);
        rising = rising &&
                 (q == 0 || ci.scale_index[q] > ci.scale_index[q - 1]);
    }
    for (int q = 0; q < si.n_stations; q++)
        left = fmax(left, fabs(si.thickness_before[q] - si.thickness_after[q]));
    for (int i = 1; i < si.n1 - 1; i++)
        ahead = ahead || v[i] > y[i];
    CHECK(held && rising, "rescaled: station points get their y back");
    CHECK(loss > 1e-4 && left < 0.05 * loss,
          "rescaled thickness error %.3g vs %.3g unscaled", left, loss);
    CHECK(ahead && ci.scale[0] > 1.0,
          "rescaling moves the shape ahead of the segment (s_1 = %.6f)",
          ci.scale[0]);
    CHECK(same_bits(&v[0], &y[0]) && same_bits(&v[n - 1], &y[n - 1]),
          "rescaled: endpoints bit-identical");
    CHECK(ci.epsilon_smoothed > 0.0 &&
              si.epsilon_achieved != ci.epsilon_smoothed,
          "E before (%.4g) and after (%.4g) the rescaling reported",
          ci.epsilon_smoothed, si.epsilon_achieved);
    printf("cdisc rescaling: scales");
    for (int q = 0; q < ci.n_scaled; q++)
        printf(" %.6f@%d", ci.scale[q], ci.scale_index[q]);
    printf(", thickness error %.3g (unscaled %.3g)\n", left, loss);
    free(v);
    free(w);
    tu_airfoil_free(&a);
}

/* Data linear in t are a fixed point of the sweeps in t (Akima reproduces
 * straight lines), not in x. */
static void
test_cdisc_param(void)
{
    enum { N = 41 };
    double x[N], y[N], v[N];
    for (int i = 0; i < N; i++) {
        x[i] = pow((double)i / (N - 1), 1.7);
        y[i] = 0.0731 * pow(x[i], 0.45);
    }
    struct cf_airfoil af = one_surface(CF_UPPER, x, y, N);
    struct cf_cdisc_settings s;
    cf_cdisc_settings_default(&s);
    s.param = CF_CDISC_PARAM_T;
    s.alpha_bar = 0.45;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    enum cf_status rc = cf_smoother_cdisc(sm, &af, &s, v, &info, NULL, &err);
    CHECK(rc == CF_OK && max_diff(v, y, N) <= 1e-15 && info.alpha_bar == 0.45,
          "linear in t: unchanged in t (%.3g)", max_diff(v, y, N));
    s.param = CF_CDISC_PARAM_X;
    rc = cf_smoother_cdisc(sm, &af, &s, v, &info, NULL, &err);
    CHECK(rc == CF_OK && max_diff(v, y, N) > 1e-5,
          "linear in t: changed in x (%.3g)", max_diff(v, y, N));
}

/* ------------------------------------------------------------- workspace */

/* A CFACS step on a workspace that ran the baselines gives the same bits
 * as on a fresh one. */
static void
test_workspace_shared(void)
{
    struct tu_airfoil a;
    if (tu_load_normalized("sc20714.dat", &a) != 0) {
        CHECK(0, "cannot load sc20714.dat");
        return;
    }
    int n = a.view.n_upper;
    double *v1 = malloc(sizeof(double) * (size_t)n);
    double *v2 = malloc(sizeof(double) * (size_t)n);
    double *tmp = malloc(sizeof(double) * (size_t)n);
    struct cf_error err;
    cf_error_init(&err);
    cf_smoother *fresh = cf_smoother_create(n, &err);
    struct cf_surface_settings cs;
    cf_surface_settings_default(&cs);
    cs.surface = CF_UPPER;
    cs.epsilon = 0.01;
    cs.n_stations = 1;
    cs.stations[0] = 0.3;
    struct cf_step_info info;
    enum cf_status rc = cf_smoother_surface(fresh, &a.view, &cs, v1, &info,
                                            &err);
    struct cf_smoothing_spline_settings ss;
    cf_smoothing_spline_settings_default(&ss);
    ss.surface = CF_UPPER;
    ss.epsilon = 0.02;
    ss.thickness_max = true;
    struct cf_cdisc_settings cd;
    cf_cdisc_settings_default(&cd);
    cd.surface = CF_LOWER;
    cd.n_stations = 1;
    cd.stations[0] = 0.4;
    cd.rescale_thickness = true;
    if (rc == CF_OK)
        rc = cf_smoother_smoothing_spline(sm, &a.view, &ss, tmp, &info, &err);
    int cnt = -1;
    CHECK(rc == CF_OK && cf_smoother_jump_multipliers(sm, &cnt) == NULL &&
              cnt == 0,
          "after a baseline there are no CFACS multipliers");
    if (rc == CF_OK)
        rc = cf_smoother_cdisc(sm, &a.view, &cd, tmp, &info, NULL, &err);
    if (rc == CF_OK)
        rc = cf_smoother_surface(sm, &a.view, &cs, v2, &info, &err);
    CHECK(rc == CF_OK && memcmp(v1, v2, sizeof(double) * (size_t)n) == 0,
          "CFACS after the baselines is bit-identical: %s", err.msg);
    cf_smoother_destroy(fresh);
    free(v1);
    free(v2);
    free(tmp);
    tu_airfoil_free(&a);
}

/* ---------------------------------------------------------------- errors */

static enum cf_status
run_spline(const double *x, const double *y, int n,
           const struct cf_smoothing_spline_settings *s, struct cf_error *err)
{
    double v[64];
    struct cf_step_info info;
    struct cf_airfoil af = one_surface(CF_UPPER, x, y, n);
    cf_error_init(err);
    return cf_smoother_smoothing_spline(sm, &af, s, v, &info, err);
}

static enum cf_status
run_cdisc(const double *x, const double *y, int n,
          const struct cf_cdisc_settings *s, struct cf_error *err)
{
    double v[64];
    struct cf_step_info info;
    struct cf_airfoil af = one_surface(CF_UPPER, x, y, n);
    cf_error_init(err);
    return cf_smoother_cdisc(sm, &af, s, v, &info, NULL, err);
}

#define EXPECT(call, code, text, what)                                         \
    do {                                                                       \
        enum cf_status st_ = (call);                                           \
        CHECK(st_ == (code) && strstr(err.msg, (text)) != NULL,                \
              "%s: status %d, message '%s'", (what), (int)st_, err.msg);       \
    } while (0)

static void
test_errors(void)
{
    enum { N = 21 };
    double x[N], y[N], bad[N];
    for (int i = 0; i < N; i++) {
        x[i] = (double)i / (N - 1);
        y[i] = 0.1 * sqrt(x[i]) * (1.0 - x[i]) + 0.001 * (i % 3);
    }
    y[0] = 0.0;
    struct cf_error err;
    struct cf_smoothing_spline_settings s;
    cf_smoothing_spline_settings_default(&s);
    s.epsilon = 0.01;
    CHECK(run_spline(x, y, N, &s, &err) == CF_OK, "valid spline: %s", err.msg);
    EXPECT(run_spline(x, y, 4, &s, &err), CF_EINVAL, "at least 5", "n < 5");
    memcpy(bad, x, sizeof x);
    bad[7] = bad[6];
    EXPECT(run_spline(bad, y, N, &s, &err), CF_EINVAL, "strictly increasing",
           "repeated x");
    memcpy(bad, y, sizeof y);
    bad[5] = NAN;
    EXPECT(run_spline(x, bad, N, &s, &err), CF_EINVAL, "not finite", "NaN y");
    s.epsilon = 0.0;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "epsilon", "epsilon 0");
    s.epsilon = -1.0;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "epsilon", "epsilon < 0");
    s.epsilon = NAN;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "epsilon", "epsilon NaN");
    s.epsilon = 0.01;
    s.max_solves = 0;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "max_solves",
           "max_solves 0");
    s.max_solves = 1;
    {
        double v[N];
        struct cf_step_info info;
        struct cf_airfoil af = one_surface(CF_UPPER, x, y, N);
        enum cf_status st =
            cf_smoother_smoothing_spline(sm, &af, &s, v, &info, &err);
        CHECK(st == CF_OK && (info.outcome == CF_SEARCH_LIMIT ||
                              info.outcome == CF_REACHED) &&
                  info.factorizations == 1,
              "budget of one solve: outcome %d", (int)info.outcome);
    }
    s.max_solves = 200;
    s.time_limit_ms = -1.0;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "time_limit_ms",
           "negative time limit");
    s.time_limit_ms = 0.0;
    s.x_start = 0.5;
    s.x_end = 0.52;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "no free point",
           "segment without a free point");
    s.x_start = 0.6;
    s.x_end = 0.4;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "start < end",
           "reversed segment");
    s.x_start = 0.0;
    s.x_end = 1.0;
    s.n_stations = 1;
    s.stations[0] = 1.2;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "station 1",
           "station outside (0, 1)");
    s.stations[0] = 0.3;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "lower surface",
           "station without the other surface");
    s.n_stations = CF_MAX_STATIONS + 1;
    EXPECT(run_spline(x, y, N, &s, &err), CF_ELIMIT, "stations",
           "too many stations");
    s.n_stations = 0;
    s.alpha_bar = -0.5;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "alpha_bar",
           "negative alpha_bar");
    s.alpha_bar = 0.0;
    s.surface = (enum cf_surface)7;
    EXPECT(run_spline(x, y, N, &s, &err), CF_EINVAL, "surface", "bad surface");
    s.surface = CF_UPPER;
    {
        cf_smoother *small = cf_smoother_create(10, &err);
        double v[N];
        struct cf_step_info info;
        struct cf_airfoil af = one_surface(CF_UPPER, x, y, N);
        cf_error_init(&err);
        EXPECT(cf_smoother_smoothing_spline(small, &af, &s, v, &info, &err),
               CF_ELIMIT, "workspace", "more points than the workspace");
        EXPECT(cf_smoother_smoothing_spline(NULL, &af, &s, v, &info, &err),
               CF_EINVAL, "NULL", "NULL workspace");
        EXPECT(cf_smoother_cdisc(sm, &af, NULL, v, &info, NULL, &err),
               CF_EINVAL, "NULL", "NULL settings");
        EXPECT(cf_smoother_smoothing_spline(sm, &af, &s, v, NULL, &err),
               CF_EINVAL, "NULL", "NULL info");
        EXPECT(cf_smoother_cdisc(sm, NULL, NULL, v, &info, NULL, &err),
               CF_EINVAL, "NULL", "NULL airfoil");
        cf_smoother_destroy(small);
    }

    struct cf_cdisc_settings c;
    cf_cdisc_settings_default(&c);
    CHECK(run_cdisc(x, y, N, &c, &err) == CF_OK, "valid cdisc: %s", err.msg);
    EXPECT(run_cdisc(x, y, 4, &c, &err), CF_EINVAL, "at least 5", "cdisc n<5");
    memcpy(bad, x, sizeof x);
    bad[9] = bad[8] - 0.01;
    EXPECT(run_cdisc(bad, y, N, &c, &err), CF_EINVAL, "strictly increasing",
           "cdisc decreasing x");
    memcpy(bad, y, sizeof y);
    bad[3] = INFINITY;
    EXPECT(run_cdisc(x, bad, N, &c, &err), CF_EINVAL, "not finite",
           "cdisc infinite y");
    double lambdas[] = {0.0, -0.2, 1.5, NAN};
    for (int k = 0; k < 4; k++) {
        c.lambda = lambdas[k];
        EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "lambda",
               "lambda outside (0, 1]");
    }
    c.lambda = 0.5;
    c.sweeps = 0;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "sweeps", "sweeps 0");
    c.sweeps = CF_CDISC_MAX_SWEEPS + 1;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_ELIMIT, "sweeps", "sweeps limit");
    c.sweeps = 100;
    c.epsilon = -0.01;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "epsilon",
           "cdisc negative epsilon");
    c.epsilon = NAN;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "epsilon",
           "cdisc NaN epsilon");
    c.epsilon = 0.0;
    c.param = (enum cf_cdisc_param)5;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "parameterization",
           "bad param");
    c.param = CF_CDISC_PARAM_X;
    c.x_start = 0.3;
    c.x_end = 0.34;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "no free point",
           "cdisc segment without a free point");
    c.x_start = 0.0;
    c.x_end = 1.0;
    c.rescale_thickness = true;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "at least one station",
           "rescaling without stations");
    c.n_stations = 1;
    c.stations[0] = 0.5;
    EXPECT(run_cdisc(x, y, N, &c, &err), CF_EINVAL, "lower surface",
           "rescaling without the other surface");
}

int
main(void)
{
    struct cf_error err;
    cf_error_init(&err);
    sm = cf_smoother_create(400, &err);
    CHECK(sm != NULL, "workspace: %s", err.msg);
    if (!sm)
        return check_summary("test_baselines");
    test_reference();
    test_spline_files();
    test_spline_synthetic();
    test_cdisc_one_sweep();
    test_cdisc_properties();
    test_cdisc_param();
    test_workspace_shared();
    test_errors();
    cf_smoother_destroy(sm);
    return check_summary("test_baselines");
}
