/*
 * smoother.c - creation and destruction of the cf_smoother workspace,
 * settings defaults, and small airfoil helpers.
 *
 * The workspace is one block carved into arrays for n_max points, so a
 * step never allocates and a failed creation leaves nothing behind.
 */
#include "smoother_int.h"

#include "jumpmap_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void *
default_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void
default_release(void *ctx, void *p)
{
    (void)ctx;
    free(p);
}

void
cf_surface_settings_default(struct cf_surface_settings *s)
{
    memset(s, 0, sizeof *s);
    s->surface = CF_UPPER;
    s->epsilon = 0.0;
    s->x_start = 0.0;
    s->x_end = 1.0;
    s->thickness_mode = CF_THICKNESS_NEAREST;
    s->knot_reduction = CF_KNOTS_AUTO;
    s->tau0 = 1e-6;
    s->tau = CF_TAU_PAPER;
    s->alpha_bar = 0.0;
    s->max_qp_solves = 400;
}

void
cf_le_settings_default(struct cf_le_settings *s)
{
    memset(s, 0, sizeof *s);
    s->beta = 1.0;
    s->delta = 0.001;
    s->fix_le_point = false;
    s->caller_slope = 0.0;
    s->max_qp_solves = 400;
}

static size_t
align8(size_t bytes)
{
    return (bytes + 7u) & ~(size_t)7u;
}

/* Lays the arrays out in mem (or only counts bytes when mem is NULL). */
static size_t
layout(cf_smoother *sm, char *mem, int n_max)
{
    size_t n = (size_t)n_max, d = sizeof(double), off = 0;
    int m_max = CF__FIT_ROWS(n_max);
    double **vec[] = {
        &sm->t,         &sm->y,        &sm->w,        &sm->dw,
        &sm->ay,        &sm->c,        &sm->q,        &sm->v,
        &sm->aux_a,     &sm->scratch1, &sm->scratch2, &sm->kap_before,
        &sm->kap_after, &sm->qf,       &sm->qfu,      &sm->e,
        &sm->v_lo,      &sm->v_hi,     &sm->v_best,   &sm->v_above,
        &sm->xsurf,     &sm->a_ref,    &sm->gap_other};
    for (size_t k = 0; k < sizeof vec / sizeof vec[0]; k++) {
        if (mem)
            *vec[k] = (double *)(void *)(mem + off);
        off += align8(d * n);
    }
    double **band[] = {&sm->p1, &sm->p1u, &sm->p2};
    for (size_t k = 0; k < 3; k++) {
        if (mem)
            *band[k] = (double *)(void *)(mem + off);
        off += align8(d * CF__QP_LDAB * n);
    }
    if (mem)
        sm->fixed = (unsigned char *)(mem + off);
    off += align8(n);
    if (mem)
        sm->y_save = (double *)(void *)(mem + off);
    off += align8(3 * d * (size_t)m_max);
    sm->m_save = m_max;
    if (mem)
        sm->act_save = (signed char *)(mem + off);
    off += align8((size_t)m_max);
    if (mem)
        cf__spline_bind(&sm->sp, mem + off, n_max);
    off += align8(cf__spline_size(n_max));
    if (mem)
        cf__spline_bind(&sm->aux, mem + off, n_max);
    off += align8(cf__spline_size(n_max));
    if (mem)
        cf__spline_bind(&sm->red, mem + off, n_max);
    off += align8(cf__spline_size(n_max));
    if (mem)
        sm->jm_scratch = mem + off;
    off += align8(cf__jumpmap_scratch_size(n_max));
    if (mem)
        cf__qp_bind(&sm->qp, mem + off, n_max, m_max);
    off += align8(cf__qp_size(n_max, m_max));
    return off;
}

cf_smoother *
cf_smoother_create_with(int n_max, const struct cf_allocator *a,
                        struct cf_error *err)
{
    struct cf_allocator al = {default_alloc, default_release, NULL};
    if (a && a->alloc && a->release)
        al = *a;
    if (n_max < 5 || n_max > CF_MAX_POINTS) {
        CF_ERROR(err, n_max < 5 ? CF_EINVAL : CF_ELIMIT,
                 "workspace size %d outside [5, %d]", n_max, CF_MAX_POINTS);
        return NULL;
    }
    cf_smoother *sm = al.alloc(al.ctx, sizeof *sm);
    if (!sm) {
        CF_ERROR(err, CF_ENOMEM, "cannot allocate the smoother");
        return NULL;
    }
    memset(sm, 0, sizeof *sm);
    sm->alloc = al;
    sm->n_max = n_max;
    size_t bytes = layout(sm, NULL, n_max);
    sm->block = al.alloc(al.ctx, bytes);
    if (!sm->block) {
        al.release(al.ctx, sm);
        CF_ERROR(err, CF_ENOMEM, "cannot allocate %zu bytes of workspace",
                 bytes);
        return NULL;
    }
    memset(sm->block, 0, bytes);
    layout(sm, sm->block, n_max);
    return sm;
}

cf_smoother *
cf_smoother_create(int n_max, struct cf_error *err)
{
    return cf_smoother_create_with(n_max, NULL, err);
}

void
cf_smoother_destroy(cf_smoother *sm)
{
    if (!sm)
        return;
    struct cf_allocator al = sm->alloc;
    al.release(al.ctx, sm->block);
    al.release(al.ctx, sm);
}

const double *
cf_smoother_jump_multipliers(const cf_smoother *sm, int *count)
{
    int rows = sm->nj;
    if (count)
        *count = rows > 0 ? rows : 0;
    return rows > 0 ? sm->qp.y : NULL;
}

const double *
cf_smoother_row_weights(const cf_smoother *sm, int *count)
{
    int rows = sm->n - 4;
    if (count)
        *count = rows > 0 ? rows : 0;
    return sm->dw;
}

enum cf_status
cf_airfoil_check_surface(const double *x, const double *y, int n,
                         const char *name, struct cf_error *err)
{
    if (!x || !y)
        return CF_ERROR(err, CF_EINVAL, "%s surface: no coordinates", name);
    if (n < 5)
        return CF_ERROR(err, CF_EINVAL,
                        "%s surface: %d points, at least 5 needed", name, n);
    if (n > CF_MAX_POINTS)
        return CF_ERROR(err, CF_ELIMIT, "%s surface: %d points exceed %d", name,
                        n, CF_MAX_POINTS);
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface: point %d is not finite", name, i + 1);
        if (i > 0 && !(x[i] > x[i - 1]))
            return CF_ERROR(err, CF_EINVAL,
                            "%s surface: x not strictly increasing at point %d "
                            "(%.17g after %.17g)",
                            name, i + 1, x[i], x[i - 1]);
    }
    return CF_OK;
}

bool
cf_airfoil_alpha_bar(const double *x, const double *y, int n, double *abar)
{
    *abar = 0.5;
    if (n < 3)
        return false;
    double x2 = x[1] - x[0], x3 = x[2] - x[0];
    double y2 = fabs(y[1] - y[0]), y3 = fabs(y[2] - y[0]);
    if (!(x2 > 0.0) || !(x3 > x2) || !(y2 > 0.0) || !(y3 > 0.0))
        return false;
    double alpha = (log(y3) - log(y2)) / (log(x3) - log(x2));
    double a = (1.0 + alpha) / 3.0;
    if (!isfinite(a) || !(a > 0.0))
        return false;
    *abar = a;
    return true;
}
