/*
 * refcheck.c - the reference-case runner behind `cfacs check`.
 *
 * Reads each case with cJSON, maps its options onto core settings
 * (normalize: false, the data are used exactly as given), runs the step
 * and compares with the reference solution under the tolerance of
 * refcheck.h. A case that cannot be run (bad fields, core error) fails
 * with a note; it never aborts the whole file.
 */
#include "refcheck.h"

#include "core/baseline.h"
#include "core/smoother.h"

#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define REFCHECK_NESTING 64
#define CDISC_TOL 1e-9 /* cdisc: deterministic, agreement near rounding */

/* Reads a numeric array member into a malloc'd buffer. */
static double *
read_array(const cJSON *obj, const char *key, int *n)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(obj, key);
    *n = 0;
    if (!cJSON_IsArray(arr))
        return NULL;
    int len = cJSON_GetArraySize(arr);
    if (len <= 0 || len > CF_MAX_POINTS)
        return NULL;
    double *v = malloc(sizeof(double) * (size_t)len);
    if (!v)
        return NULL;
    int i = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, arr)
    {
        if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble)) {
            free(v);
            return NULL;
        }
        v[i++] = it->valuedouble;
    }
    *n = len;
    return v;
}

static double
num_or(const cJSON *obj, const char *key, double dflt)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    return cJSON_IsNumber(it) ? it->valuedouble : dflt;
}

/* The reference n0 (0 for null). */
static int
ref_n0(const cJSON *c)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(c, "n0");
    return cJSON_IsNumber(it) ? it->valueint : 0;
}

/* True when the reference history shows n0 - 1 or n0 + 1 within 1e-6
 * relative of the target, so an adjacent choice is a rounding-level tie. */
static bool
n0_tie(const cJSON *c, int ours, double target)
{
    const cJSON *h = cJSON_GetObjectItemCaseSensitive(c, "n0_history");
    const cJSON *it;
    cJSON_ArrayForEach(it, h)
    {
        const cJSON *k = cJSON_GetArrayItem(it, 0),
                    *e = cJSON_GetArrayItem(it, 1);
        if (!cJSON_IsNumber(k) || !cJSON_IsNumber(e))
            continue;
        if ((k->valueint == ours || k->valueint == ours - 1 ||
             k->valueint == ours + 1) &&
            fabs(e->valuedouble - target) <= 1e-6 * target)
            return true;
    }
    return false;
}

/* The thickness_x option (a number or an array) into stations. */
static int
read_stations(const cJSON *opt, double *stations)
{
    int ns = 0;
    const cJSON *th = cJSON_GetObjectItemCaseSensitive(opt, "thickness_x");
    const cJSON *it;
    cJSON_ArrayForEach(it, th)
    {
        if (cJSON_IsNumber(it) && ns < CF_MAX_STATIONS)
            stations[ns++] = it->valuedouble;
    }
    if (cJSON_IsNumber(th))
        stations[ns++] = th->valuedouble;
    return ns;
}

static void
settings_from_options(const cJSON *opt, struct cf_surface_settings *s)
{
    cf_surface_settings_default(s);
    s->epsilon = num_or(opt, "eps", 0.0);
    s->x_start = num_or(opt, "xstart", 0.0);
    s->x_end = num_or(opt, "xend", 1.0);
    const cJSON *kr = cJSON_GetObjectItemCaseSensitive(opt, "knot_reduction");
    if (cJSON_IsString(kr) && strcmp(kr->valuestring, "off") == 0)
        s->knot_reduction = CF_KNOTS_OFF;
    else if (cJSON_IsNumber(kr)) {
        s->knot_reduction = CF_KNOTS_FIXED;
        s->n0 = kr->valueint;
    } else if (cJSON_IsFalse(kr) || cJSON_IsNull(kr))
        s->knot_reduction = CF_KNOTS_OFF;
    s->n_stations = read_stations(opt, s->stations);
}

/* max|v - ref| / max|y - ref| over n points. */
static double
deviation(const double *v, const double *y, const double *ref, int n)
{
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; i++) {
        num = fmax(num, fabs(v[i] - ref[i]));
        den = fmax(den, fabs(y[i] - ref[i]));
    }
    return den > 0.0 ? num / den : (num > 0.0 ? HUGE_VAL : 0.0);
}

/* A surface case's data (x, y, ybar, options) and an output array. */
struct surface_case {
    int n;                /* points */
    double *x, *y, *ref;  /* the case's arrays (malloc'd) */
    double *v;            /* our result */
    double *mirror;       /* y mirrored about the LE's y (thickness
                           * cases only; malloc'd) */
    bool lower;           /* surface is "lower" */
    const cJSON *opt;     /* options object (borrowed) */
    struct cf_airfoil af; /* view with the treated surface only */
};

static void
surface_case_free(struct surface_case *sc)
{
    free(sc->x);
    free(sc->y);
    free(sc->ref);
    free(sc->v);
    free(sc->mirror);
}

/* A case with thickness_x holds the point of the treated surface nearest
 * each station (the format's nearest mode), which needs no other surface;
 * the core's step reads the other surface only for the thickness it
 * reports, so the mirror image of the treated one (y reflected about the
 * LE point's y: same x, same LE) stands in, and the figures it gives are
 * not compared. For the kinds whose stations are held (CFACS, the
 * smoothing spline), not CDISC's rescaling, which needs the real one.
 * False (with a note) when out of memory. */
static bool
surface_case_mirror(struct surface_case *sc, struct refcheck_result *r)
{
    if (!cJSON_GetObjectItemCaseSensitive(sc->opt, "thickness_x"))
        return true;
    sc->mirror = malloc(sizeof(double) * (size_t)(sc->n > 0 ? sc->n : 1));
    if (!sc->mirror) {
        snprintf(r->note, sizeof r->note, "no memory for the case");
        return false;
    }
    for (int i = 0; i < sc->n; i++)
        sc->mirror[i] = 2.0 * sc->y[0] - sc->y[i];
    if (sc->lower) {
        sc->af.n_upper = sc->n, sc->af.xu = sc->x, sc->af.yu = sc->mirror;
    } else {
        sc->af.n_lower = sc->n, sc->af.xl = sc->x, sc->af.yl = sc->mirror;
    }
    return true;
}

/* Reads the fields every surface kind has; false (with a note) when one
 * is missing or malformed. */
static bool
surface_case_load(const cJSON *c, struct surface_case *sc,
                  struct refcheck_result *r)
{
    int ny = 0, nr = 0;
    memset(sc, 0, sizeof *sc);
    sc->x = read_array(c, "x", &sc->n);
    sc->y = read_array(c, "y", &ny);
    sc->ref = read_array(c, "ybar", &nr);
    sc->v = malloc(sizeof(double) * (size_t)(sc->n > 0 ? sc->n : 1));
    const cJSON *surf = cJSON_GetObjectItemCaseSensitive(c, "surface");
    sc->opt = cJSON_GetObjectItemCaseSensitive(c, "options");
    if (!sc->x || !sc->y || !sc->ref || !sc->v || sc->n != ny || sc->n != nr ||
        !cJSON_IsObject(sc->opt)) {
        snprintf(r->note, sizeof r->note, "case lacks x, y, ybar or options");
        return false;
    }
    sc->lower = cJSON_IsString(surf) && strcmp(surf->valuestring, "lower") == 0;
    if (sc->lower) {
        sc->af.n_lower = sc->n, sc->af.xl = sc->x, sc->af.yl = sc->y;
    } else {
        sc->af.n_upper = sc->n, sc->af.xu = sc->x, sc->af.yu = sc->y;
    }
    return true;
}

static void
run_surface_case(const cJSON *c, cf_smoother *sm, struct refcheck_result *r)
{
    struct surface_case sc;
    if (!surface_case_load(c, &sc, r) || !surface_case_mirror(&sc, r))
        goto done;
    struct cf_surface_settings s;
    settings_from_options(sc.opt, &s);
    s.surface = sc.lower ? CF_LOWER : CF_UPPER;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    if (cf_smoother_surface(sm, &sc.af, &s, sc.v, &info, &err) != CF_OK) {
        snprintf(r->note, sizeof r->note, "core error: %s", err.msg);
        goto done;
    }
    r->max_dev_rel = deviation(sc.v, sc.y, sc.ref, sc.n);
    r->n0 = info.n0;
    r->n0_ref = ref_n0(c);
    bool n0_ok = r->n0 == r->n0_ref || (abs(r->n0 - r->n0_ref) == 1 &&
                                        n0_tie(c, r->n0, 0.05 * s.epsilon));
    r->ok = r->max_dev_rel <= 1e-4 && n0_ok;
    if (!r->ok)
        snprintf(r->note, sizeof r->note, "%s%s",
                 r->max_dev_rel > 1e-4 ? "deviation above 1e-4 " : "",
                 n0_ok ? "" : "n0 differs");
done:
    surface_case_free(&sc);
}

/* The smoothing spline (method.md 6): eps, xstart/xend; thickness_x are
 * held stations. Agreement as for CFACS (equal epsilon), and the outcome
 * must be "reached" unless the case says otherwise. */
static void
run_spline_case(const cJSON *c, cf_smoother *sm, struct refcheck_result *r)
{
    struct surface_case sc;
    r->n0 = r->n0_ref = -1;
    if (!surface_case_load(c, &sc, r) || !surface_case_mirror(&sc, r))
        goto done;
    struct cf_smoothing_spline_settings s;
    cf_smoothing_spline_settings_default(&s);
    s.surface = sc.lower ? CF_LOWER : CF_UPPER;
    s.epsilon = num_or(sc.opt, "eps", 0.0);
    s.x_start = num_or(sc.opt, "xstart", 0.0);
    s.x_end = num_or(sc.opt, "xend", 1.0);
    s.n_stations = read_stations(sc.opt, s.stations);
    s.hold_stations = s.n_stations > 0;
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    if (cf_smoother_smoothing_spline(sm, &sc.af, &s, sc.v, &info, &err) !=
        CF_OK) {
        snprintf(r->note, sizeof r->note, "core error: %s", err.msg);
        goto done;
    }
    const cJSON *reached = cJSON_GetObjectItemCaseSensitive(c, "reached");
    bool want = cJSON_IsBool(reached) ? cJSON_IsTrue(reached) : true;
    r->max_dev_rel = deviation(sc.v, sc.y, sc.ref, sc.n);
    r->ok = r->max_dev_rel <= 1e-4 && info.reached == want;
    if (!r->ok)
        snprintf(r->note, sizeof r->note, "%s%s",
                 r->max_dev_rel > 1e-4 ? "deviation above 1e-4 " : "",
                 info.reached == want ? "" : "reached differs");
done:
    surface_case_free(&sc);
}

/* CDISC (method.md 6): lam, iters, xstart/xend, param ("x"; "t" for t =
 * x^abar; "sqrt" for Campbell's t = sqrt(x)), eps (stop at the first
 * sweep reaching it), thickness_x (rescaling stations). Deterministic, no
 * search: agreement to CDISC_TOL, near rounding level. */
static void
run_cdisc_case(const cJSON *c, cf_smoother *sm, struct refcheck_result *r)
{
    struct surface_case sc;
    r->n0 = r->n0_ref = -1;
    if (!surface_case_load(c, &sc, r))
        goto done;
    struct cf_cdisc_settings s;
    cf_cdisc_settings_default(&s);
    s.surface = sc.lower ? CF_LOWER : CF_UPPER;
    s.lambda = num_or(sc.opt, "lam", s.lambda);
    double iters = num_or(sc.opt, "iters", s.sweeps);
    /* out of range (or not finite) becomes a count the core refuses */
    s.sweeps = iters >= 1.0 && iters <= CF_CDISC_MAX_SWEEPS ? (int)iters : 0;
    s.x_start = num_or(sc.opt, "xstart", 0.0);
    s.x_end = num_or(sc.opt, "xend", 1.0);
    s.epsilon = num_or(sc.opt, "eps", 0.0);
    s.n_stations = read_stations(sc.opt, s.stations);
    s.rescale_thickness = s.n_stations > 0;
    const cJSON *param = cJSON_GetObjectItemCaseSensitive(sc.opt, "param");
    if (cJSON_IsString(param) && strcmp(param->valuestring, "t") == 0) {
        s.param = CF_CDISC_PARAM_T;
    } else if (cJSON_IsString(param) &&
               strcmp(param->valuestring, "sqrt") == 0) {
        s.param = CF_CDISC_PARAM_T;
        s.alpha_bar = 0.5;
    } else if (param && !(cJSON_IsString(param) &&
                          strcmp(param->valuestring, "x") == 0)) {
        snprintf(r->note, sizeof r->note, "unknown cdisc param");
        goto done;
    }
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    if (cf_smoother_cdisc(sm, &sc.af, &s, sc.v, &info, NULL, &err) != CF_OK) {
        snprintf(r->note, sizeof r->note, "core error: %s", err.msg);
        goto done;
    }
    r->max_dev_rel = deviation(sc.v, sc.y, sc.ref, sc.n);
    r->ok = r->max_dev_rel <= CDISC_TOL;
    if (!r->ok)
        snprintf(r->note, sizeof r->note, "deviation above %g", CDISC_TOL);
done:
    surface_case_free(&sc);
}

static void
run_le_case(const cJSON *c, cf_smoother *sm, struct refcheck_result *r)
{
    int nu = 0, nl = 0, k1 = 0, k2 = 0, k3 = 0, k4 = 0;
    double *xu = read_array(c, "xu", &nu), *yu = read_array(c, "yu", &k1);
    double *xl = read_array(c, "xl", &nl), *yl = read_array(c, "yl", &k2);
    double *xub = read_array(c, "xu_bar", &k3),
           *xlb = read_array(c, "xl_bar", &k4);
    double *ou = malloc(sizeof(double) * (size_t)(nu > 0 ? nu : 1));
    double *ol = malloc(sizeof(double) * (size_t)(nl > 0 ? nl : 1));
    const cJSON *opt = cJSON_GetObjectItemCaseSensitive(c, "options");
    r->n0 = r->n0_ref = -1;
    if (!xu || !yu || !xl || !yl || !xub || !xlb || !ou || !ol || nu != k1 ||
        nl != k2 || nu != k3 || nl != k4 || !cJSON_IsObject(opt)) {
        snprintf(r->note, sizeof r->note, "case lacks LE section fields");
        goto done;
    }
    struct cf_le_settings s;
    cf_le_settings_default(&s);
    s.epsilon = num_or(opt, "eps", 0.0);
    s.beta = num_or(opt, "beta", s.beta);
    s.delta = num_or(opt, "delta", s.delta);
    struct cf_airfoil af = {nu, xu, yu, nl, xl, yl};
    struct cf_step_info info;
    struct cf_error err;
    cf_error_init(&err);
    if (cf_smoother_le(sm, &af, &s, ou, ol, &info, &err) != CF_OK) {
        snprintf(r->note, sizeof r->note, "core error: %s", err.msg);
        goto done;
    }
    double num = 0.0, den = 0.0;
    for (int i = 0; i < nu; i++) {
        num = fmax(num, fabs(ou[i] - xub[i]));
        den = fmax(den, fabs(xu[i] - xub[i]));
    }
    for (int i = 0; i < nl; i++) {
        num = fmax(num, fabs(ol[i] - xlb[i]));
        den = fmax(den, fabs(xl[i] - xlb[i]));
    }
    r->max_dev_rel = den > 0.0 ? num / den : (num > 0.0 ? HUGE_VAL : 0.0);
    bool k_ok = info.k1_lower == (int)num_or(c, "k1L", -1) &&
                info.k2_lower == (int)num_or(c, "k2L", -1) &&
                info.k1_upper == (int)num_or(c, "k1U", -1) &&
                info.k2_upper == (int)num_or(c, "k2U", -1);
    r->ok = r->max_dev_rel <= 1e-4 && k_ok;
    if (!r->ok)
        snprintf(r->note, sizeof r->note, "%s%s",
                 r->max_dev_rel > 1e-4 ? "deviation above 1e-4 " : "",
                 k_ok ? "" : "section indices differ");
done:
    free(xu);
    free(yu);
    free(xl);
    free(yl);
    free(xub);
    free(xlb);
    free(ou);
    free(ol);
}

static void
run_case(const cJSON *c, cf_smoother *sm, struct refcheck_result *r)
{
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(c, "kind");
    const cJSON *input = cJSON_GetObjectItemCaseSensitive(c, "input");
    const cJSON *surf = cJSON_GetObjectItemCaseSensitive(c, "surface");
    memset(r, 0, sizeof *r);
    r->max_dev_rel = NAN;
    snprintf(r->kind, sizeof r->kind, "%s",
             cJSON_IsString(kind) ? kind->valuestring : "?");
    snprintf(r->input, sizeof r->input, "%s%s%s",
             cJSON_IsString(input) ? input->valuestring : "?",
             cJSON_IsString(surf) ? ":" : "",
             cJSON_IsString(surf) ? surf->valuestring : "");
    if (strcmp(r->kind, "cfacs_surface") == 0)
        run_surface_case(c, sm, r);
    else if (strcmp(r->kind, "le_section") == 0)
        run_le_case(c, sm, r);
    else if (strcmp(r->kind, "smoothing_spline") == 0)
        run_spline_case(c, sm, r);
    else if (strcmp(r->kind, "cdisc") == 0)
        run_cdisc_case(c, sm, r);
    else {
        r->skipped = true;
        r->n0 = r->n0_ref = -1;
        snprintf(r->note, sizeof r->note, "method not implemented in core");
    }
}

enum cf_status
refcheck_run(const char *json, size_t len, struct refcheck_result **results,
             int *count, struct cf_error *err)
{
    *results = NULL;
    *count = 0;
    cJSON *root = cJSON_ParseWithLengthOpts(json, len, NULL, 0);
    if (!root)
        return CF_ERROR(err, CF_EPARSE, "cases file is not valid JSON");
    if (!cJSON_IsArray(root)) {
        cJSON_Delete(root);
        return CF_ERROR(err, CF_EPARSE, "cases file must be a JSON array");
    }
    int n = cJSON_GetArraySize(root);
    struct refcheck_result *res = calloc((size_t)(n > 0 ? n : 1), sizeof *res);
    /* one workspace, sized for the largest case */
    int n_max = 5;
    const cJSON *cs;
    cJSON_ArrayForEach(cs, root)
    {
        int nx = cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(cs, "x"));
        int nu = cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(cs, "xu"));
        int nl = cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(cs, "xl"));
        if (nx > n_max)
            n_max = nx;
        if (nu + nl > n_max)
            n_max = nu + nl;
    }
    if (n_max > CF_MAX_POINTS)
        n_max = CF_MAX_POINTS;
    cf_smoother *sm = cf_smoother_create(n_max, err);
    if (!res || !sm) {
        free(res);
        cf_smoother_destroy(sm);
        cJSON_Delete(root);
        return err && err->code != CF_OK
                   ? err->code
                   : CF_ERROR(err, CF_ENOMEM, "no memory");
    }
    int i = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, root)
    {
        run_case(c, sm, &res[i++]);
    }
    cf_smoother_destroy(sm);
    cJSON_Delete(root);
    *results = res;
    *count = n;
    return CF_OK;
}

void
refcheck_free(struct refcheck_result *results)
{
    free(results);
}
