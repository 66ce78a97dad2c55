/*
 * stress_shape.h - realistic airfoil shapes and point spacings for the
 * stress generator, in the canonical frame (LE at (0,0), chord along +x):
 * NACA 4-digit (thickness perpendicular to the camber line as in NACA
 * Report 460, or added vertically), NACA 5-digit (standard mean lines
 * 210..250, Abbott and von Doenhoff sec. 6.6), CST (Kulfan 2008, class
 * N1 = 0.5, N2 = 1) and supercritical-like aft-loaded CST. Plain structs,
 * no allocation; reentrant.
 */
#ifndef CFACS_TESTS_STRESS_SHAPE_H
#define CFACS_TESTS_STRESS_SHAPE_H

#include "stress_rng.h"

#include <stdbool.h>

/* Most CST coefficients per surface. */
#define STRESS_CST_MAX 12

enum stress_family {
    STRESS_NACA4 = 0,         /* NACA 4-digit */
    STRESS_NACA5 = 1,         /* NACA 5-digit */
    STRESS_CST = 2,           /* smooth random CST */
    STRESS_SUPERCRITICAL = 3, /* flat roof, aft-loaded CST */
    STRESS_FAMILIES = 4       /* number of families */
};

enum stress_spacing {
    STRESS_COSINE = 0,       /* 0.5 (1 - cos(pi s)) */
    STRESS_HALF_COSINE = 1,  /* 1 - cos(pi s / 2) */
    STRESS_UNIFORM = 2,      /* s */
    STRESS_LE_CLUSTERED = 3, /* s^p, p in [1.6, 3] */
    STRESS_IRREGULAR = 4,    /* jittered cosine with sparse/dense patches */
    STRESS_SPACINGS = 5      /* number of spacings */
};

/* One shape. */
struct stress_shape {
    enum stress_family family; /* which family */
    double tc;                 /* thickness / chord */
    double te_gap;             /* TE thickness (0: closed) */
    double m, p;               /* NACA 4: max camber and its position */
    int l5, p5;                /* NACA 5: design lift digit, camber pos. */
    bool perpendicular;        /* NACA: thickness normal to camber line */
    int n_cst;                 /* CST coefficients per surface */
    double au[STRESS_CST_MAX]; /* CST upper coefficients */
    double al[STRESS_CST_MAX]; /* CST lower coefficients */
};

/* Draws the parameters of a shape of the given family, thickness and TE
 * gap. For CST families the coefficients are redrawn until the shape is
 * realistic (positive thickness, maximum at 15-55 % chord, |camber| <=
 * 0.07, at most 4 inflections per surface); false if 200 draws fail. */
bool stress_shape_draw(struct stress_rng *r, enum stress_family f, double tc,
                       double te_gap, struct stress_shape *s);

/* Points of one surface at chord stations xs[0..n-1] (0 .. 1): x and y
 * (x = xs except for perpendicular NACA thickness); point 0 is (0, 0). */
void stress_shape_surface(const struct stress_shape *s, bool upper,
                          const double *xs, int n, double *x, double *y);

/* n chord stations 0 = x[0] < ... < x[n-1] = 1 of the given spacing. */
void stress_spacing(struct stress_rng *r, enum stress_spacing k, int n,
                    double *x);

/* Static names ("naca4", "cosine", ...). */
const char *stress_family_name(enum stress_family f);
const char *stress_spacing_name(enum stress_spacing k);

#endif /* CFACS_TESTS_STRESS_SHAPE_H */
