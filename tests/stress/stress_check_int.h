/*
 * stress_check_int.h - what the checker's two files share: recording a
 * violation, and the checks of one surface step and one LE step
 * (stress_step.c). Test code only; reentrant.
 */
#ifndef CFACS_TESTS_STRESS_CHECK_INT_H
#define CFACS_TESTS_STRESS_CHECK_INT_H

#include "stress_check.h"

#include "core/airfoil.h"

/* Records a broken promise of step k (-1: the run) in rep. */
void stress_violate(struct stress_report *rep, enum stress_promise p, int k,
                    const char *fmt, ...) CF_PRINTF(4, 5);

/* Checks one upper/lower CFACS step: before and after are the geometry
 * it received and produced, info its diagnostics; fills st and records
 * violations in rep. */
void stress_check_surface(const struct recipe_step *step, int k,
                          const struct cf_airfoil *before,
                          const struct cf_airfoil *after,
                          const struct cf_step_info *info,
                          struct stress_step_stat *st,
                          struct stress_report *rep);

/* Checks one LE section step likewise. */
void stress_check_le(const struct recipe_step *step, int k,
                     const struct cf_airfoil *before,
                     const struct cf_airfoil *after,
                     const struct cf_step_info *info,
                     struct stress_step_stat *st, struct stress_report *rep);

/* Data of one smoothing problem as the checker sees it (borrowed). */
struct stress_problem {
    int n;                           /* points */
    const double *t;                 /* sites */
    const double *y;                 /* step input values */
    const double *v;                 /* step output values */
    const unsigned char *fixed;      /* 1 where the value may not move */
    int n0;                          /* first reduced row (1-based), 0 none */
    double epsilon;                  /* target */
    bool n0_dense;                   /* check n0 minimality with the dense bound
                          * (auto knot reduction, n0 > 1, no exact
                          * stations) */
    const struct cf_step_info *info; /* diagnostics */
};

/* The checks common to both kinds of step: untouched points, (12), (13),
 * epsilon and outcome, and with pb->n0_dense the dense n0 bound; fills
 * st->jump_worst and st->n0_check (PROVED, VIOLATED or INCONCLUSIVE).
 * Returns false when the reference could not be set up (sites not
 * strictly increasing), which is itself recorded. */
bool stress_check_problem(const struct stress_problem *pb, int k,
                          struct stress_step_stat *st,
                          struct stress_report *rep);

#endif /* CFACS_TESTS_STRESS_CHECK_INT_H */
