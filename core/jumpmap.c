/*
 * jumpmap.c - O(n) row maxima of the dense jump map J B^-1.
 *
 * Row r of J B^-1 is z^T with B^T z = J_r^T. B is totally positive, so its
 * LU factorization without pivoting is stable (de Boor and Pinkus, 1977)
 * and keeps the band. With B = L U the solve is U^T w = J_r^T (forward,
 * starting at the first column of J_r) and L^T z = w (backward). Both
 * sweeps are cut off once three consecutive entries (the band width) fall
 * below CF__JUMPMAP_DECAY (1e-8) of the running maximum: the entries decay
 * geometrically on both sides of their peak, so smaller ones cannot
 * change the maximum, and the forward sweep's neglected tail moves the
 * backward sweep's peak by about DECAY^2 = 1e-16 relative, far below the
 * 1e-12 the weights need (they only scale the objective). Rows of short
 * splines simply run to the ends.
 */
#include "jumpmap_int.h"

#include <math.h>
#include <string.h>

#define BW 3 /* kl = ku of the collocation matrix */
#define WIDTH (2 * BW + 1)

size_t
cf__jumpmap_scratch_size(int n_max)
{
    size_t n = (size_t)(n_max > 5 ? n_max : 5);
    return sizeof(double) * (WIDTH * n + 2 * n);
}

/* Band entry (i, j) of the row-major band array: lu[i*WIDTH + (j-i+BW)]. */
static double *
band_at(double *lu, int i, int j)
{
    return lu + (size_t)i * WIDTH + (j - i + BW);
}

static enum cf_status
factor_no_pivot(const struct cf__spline *sp, double *lu, struct cf_error *err)
{
    int n = sp->n;
    memset(lu, 0, sizeof(double) * WIDTH * (size_t)n);
    double scale = 0.0;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < 4; j++) {
            int c = sp->col_start[i] + j;
            double v = sp->col[4 * i + j];
            if (v != 0.0)
                *band_at(lu, i, c) = v;
            if (fabs(v) > scale)
                scale = fabs(v);
        }
    }
    for (int k = 0; k < n; k++) {
        double piv = *band_at(lu, k, k);
        if (!(fabs(piv) > 1e-14 * scale))
            return CF_ERROR(err, CF_ENUMERIC,
                            "collocation pivot %d vanishes (%g)", k + 1, piv);
        int iend = k + BW < n - 1 ? k + BW : n - 1;
        for (int i = k + 1; i <= iend; i++) {
            double *lik = band_at(lu, i, k);
            if (*lik == 0.0)
                continue;
            *lik /= piv;
            int jend = k + BW < n - 1 ? k + BW : n - 1;
            for (int j = k + 1; j <= jend; j++)
                *band_at(lu, i, j) -= *lik * *band_at(lu, k, j);
        }
    }
    return CF_OK;
}

/* Largest |entry| of row r of J B^-1; w and z are zero on entry and are
 * left zero on return. */
static double
row_max(const struct cf__spline *sp, double *lu, int r, double *w, double *z)
{
    int n = sp->n;
    const double *jr = sp->jump + 5 * r;
    double wmax = 0.0;
    int last = n - 1, quiet = 0;
    for (int k = r; k < n; k++) {
        double s = (k - r < 5) ? jr[k - r] : 0.0;
        int j0 = k - BW > r ? k - BW : r;
        for (int j = j0; j < k; j++)
            s -= *band_at(lu, j, k) * w[j];
        w[k] = s / *band_at(lu, k, k);
        double a = fabs(w[k]);
        if (a > wmax)
            wmax = a;
        quiet = (k > r + 4 && a <= CF__JUMPMAP_DECAY * wmax) ? quiet + 1 : 0;
        if (quiet >= BW) {
            last = k;
            break;
        }
    }
    double zmax = 0.0;
    int first = 0;
    quiet = 0;
    for (int k = last; k >= 0; k--) {
        double s = w[k];
        int j1 = k + BW < last ? k + BW : last;
        for (int j = k + 1; j <= j1; j++)
            s -= *band_at(lu, j, k) * z[j];
        z[k] = s;
        double a = fabs(s);
        if (a > zmax)
            zmax = a;
        quiet = (k < r && a <= CF__JUMPMAP_DECAY * zmax) ? quiet + 1 : 0;
        if (quiet >= BW) {
            first = k;
            break;
        }
    }
    for (int k = r; k <= last; k++)
        w[k] = 0.0;
    for (int k = first; k <= last; k++)
        z[k] = 0.0;
    return zmax;
}

enum cf_status
cf__jumpmap_weights(const struct cf__spline *sp, void *scratch, double *weight,
                    struct cf_error *err)
{
    int n = sp->n;
    double *lu = scratch;
    double *w = lu + WIDTH * (size_t)n;
    double *z = w + n;
    enum cf_status st = factor_no_pivot(sp, lu, err);
    if (st != CF_OK)
        return st;
    memset(w, 0, sizeof(double) * 2 * (size_t)n);
    for (int r = 0; r < n - 4; r++) {
        double mx = row_max(sp, lu, r, w, z);
        if (!(mx > 0.0) || !isfinite(mx))
            return CF_ERROR(err, CF_ENUMERIC,
                            "jump map row %d has no finite nonzero entry",
                            r + 1);
        weight[r] = 1.0 / mx;
    }
    return CF_OK;
}
