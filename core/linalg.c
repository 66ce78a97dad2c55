/*
 * linalg.c - LAPACK band routines behind core/linalg.h.
 *
 * The Fortran symbols are declared here and nowhere else in core/, so the
 * choice of LAPACK (reference, OpenBLAS) stays a link-time matter. All
 * arguments are passed by pointer per the Fortran calling convention; the
 * character arguments carry their hidden length (gfortran ABI).
 */
#include "linalg.h"

#include <stddef.h>

void dpbtrf_(const char *uplo, const int *n, const int *kd, double *ab,
             const int *ldab, int *info, size_t uplo_len);
void dpbtrs_(const char *uplo, const int *n, const int *kd, const int *nrhs,
             const double *ab, const int *ldab, double *b, const int *ldb,
             int *info, size_t uplo_len);
void dtbsv_(const char *uplo, const char *trans, const char *diag, const int *n,
            const int *k, const double *a, const int *lda, double *x,
            const int *incx, size_t uplo_len, size_t trans_len,
            size_t diag_len);
void dgbtrf_(const int *m, const int *n, const int *kl, const int *ku,
             double *ab, const int *ldab, int *ipiv, int *info);
void dgbtrs_(const char *trans, const int *n, const int *kl, const int *ku,
             const int *nrhs, const double *ab, const int *ldab,
             const int *ipiv, double *b, const int *ldb, int *info,
             size_t trans_len);

enum cf_status
cf__linalg_band_cholesky(int n, int kd, double *ab, int ldab,
                         struct cf_error *err)
{
    int info = 0;
    dpbtrf_("L", &n, &kd, ab, &ldab, &info, 1);
    if (info > 0)
        return CF_ERROR(err, CF_ENUMERIC,
                        "dpbtrf info=%d: band matrix not positive definite",
                        info);
    if (info < 0)
        return CF_ERROR(err, CF_EINTERNAL, "dpbtrf: argument %d invalid",
                        -info);
    return CF_OK;
}

enum cf_status
cf__linalg_band_cholesky_solve(int n, int kd, const double *ab, int ldab,
                               double *b, struct cf_error *err)
{
    int info = 0;
    const int nrhs = 1;
    dpbtrs_("L", &n, &kd, &nrhs, ab, &ldab, b, &n, &info, 1);
    if (info != 0)
        return CF_ERROR(err, CF_EINTERNAL, "dpbtrs: argument %d invalid",
                        -info);
    return CF_OK;
}

enum cf_status
cf__linalg_band_cholesky_solve_from(int n, int kd, const double *ab, int ldab,
                                    double *b, int first, struct cf_error *err)
{
    if (n < 0 || kd < 0 || ldab < kd + 1 || first < 0 || first > n)
        return CF_ERROR(err, CF_EINTERNAL,
                        "band solve: n=%d kd=%d ldab=%d first=%d invalid", n,
                        kd, ldab, first);
    /* dpbtrs with uplo 'L' is L y = b (dtbsv 'N') then L' x = y ('T');
     * the rows of L y = b before first see only zeros */
    cf__linalg_band_triangular_solve(n - first, kd, ab + (size_t)ldab * first,
                                     ldab, 0, b + first);
    cf__linalg_band_triangular_solve(n, kd, ab, ldab, 1, b);
    return CF_OK;
}

void
cf__linalg_band_triangular_solve(int n, int kd, const double *ab, int ldab,
                                 int trans, double *x)
{
    const int inc = 1;
    if (n > 0)
        dtbsv_("L", trans ? "T" : "N", "N", &n, &kd, ab, &ldab, x, &inc, 1, 1,
               1);
}

enum cf_status
cf__linalg_band_lu(int n, int kl, int ku, double *ab, int ldab, int *ipiv,
                   struct cf_error *err)
{
    int info = 0;
    dgbtrf_(&n, &n, &kl, &ku, ab, &ldab, ipiv, &info);
    if (info > 0)
        return CF_ERROR(err, CF_ENUMERIC,
                        "dgbtrf info=%d: band matrix singular", info);
    if (info < 0)
        return CF_ERROR(err, CF_EINTERNAL, "dgbtrf: argument %d invalid",
                        -info);
    return CF_OK;
}

enum cf_status
cf__linalg_band_lu_solve(int n, int kl, int ku, int trans, const double *ab,
                         int ldab, const int *ipiv, double *b,
                         struct cf_error *err)
{
    int info = 0;
    const int nrhs = 1;
    dgbtrs_(trans ? "T" : "N", &n, &kl, &ku, &nrhs, ab, &ldab, ipiv, b, &n,
            &info, 1);
    if (info != 0)
        return CF_ERROR(err, CF_EINTERNAL, "dgbtrs: argument %d invalid",
                        -info);
    return CF_OK;
}
