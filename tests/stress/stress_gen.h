/*
 * stress_gen.h - the stress test's deterministic population: one
 * realistic airfoil file (shape families and spacings of stress_shape.h;
 * 25-5000 points per surface; open or closed TE; no noise, Gaussian noise
 * or digitising bumps; rounded to 4-6 decimals or full precision; Selig,
 * Lednicer or JSON; canonical, rotated, scaled or translated frame) plus
 * random recipes. Case i of seed S comes from its own random stream
 * (S, i), so any case can be regenerated alone. A draw that its own check
 * of method.md 1 (frame kept or rotated, x strictly increasing, surfaces
 * not crossing, no duplicate points) finds invalid is redrawn with more
 * decimals, then less noise, or rejected. Reentrant.
 */
#ifndef CFACS_TESTS_STRESS_GEN_H
#define CFACS_TESTS_STRESS_GEN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Most recipes per case (recipe 0 is always the cleanup preset). */
#define STRESS_MAX_RECIPES 8
/* Default seed of the population. */
#define STRESS_DEFAULT_SEED 20261218u

/* One generated case. Caller-owned; stress_case_clear frees it. */
struct stress_case {
    char id[16];    /* "g00012": the case index */
    char desc[256]; /* family, thickness, points, spacing, TE, noise... */
    char *text;     /* the file exactly as cfacs reads it (NUL-ended) */
    size_t len;     /* its length */
    bool json;      /* text is a JSON airfoil document */
    int n_upper;    /* points per surface after normalization */
    int n_lower;
    int n_recipes;                    /* recipes in use */
    char *recipe[STRESS_MAX_RECIPES]; /* JSON texts; [0] the preset */
};

/* Generates case index (>= 0) of seed with n_recipes recipes (1 ..
 * STRESS_MAX_RECIPES) and at most max_points points per surface (25 ..
 * 5000; the count is drawn log-uniform in [25, max_points]). Allocates
 * c's texts (c is overwritten; clear it with stress_case_clear).
 * Returns 0, 1 when the draw was rejected (c then empty), -1 out of
 * memory. */
int stress_gen_case(uint64_t seed, int index, int n_recipes, int max_points,
                    struct stress_case *c);

/* Frees what c owns and empties it; NULL is a no-op. */
void stress_case_clear(struct stress_case *c);

#endif /* CFACS_TESTS_STRESS_GEN_H */
