/*
 * recipe_int.h - internal to api/: the table-driven walk over a JSON
 * object and the value checks that recipe validation (recipe.c) and the
 * comparison request (compare_request.c) share. Implemented in
 * recipe_walk.c. Every function appends its errors to a recipe_errors
 * list (NULL-safe, see recipe.h) and never stops at the first one; no
 * allocation, no state, reentrant.
 */
#ifndef CFACS_API_RECIPE_INT_H
#define CFACS_API_RECIPE_INT_H

#include "api/recipe.h"

#include <cJSON.h>
#include <stdbool.h>
#include <stddef.h>

/* Bytes of a user-supplied name or value quoted in a message. */
#define QUOTE_MAX 40
/* Largest fixed n0 accepted; the real bound (n - 4) needs the data. */
#define RECIPE_N0_MAX (CF_MAX_POINTS - 4)

/* Parses one field value v found at pointer ptr (its key is name) into
 * target, recording type and range errors. */
typedef void field_fn(const cJSON *v, const char *ptr, const char *name,
                      void *target, struct recipe_errors *errs);

/* A known field of an object. */
struct field_spec {
    const char *name; /* key, compared case-sensitively */
    unsigned where;   /* bits: the kinds of object it applies to */
    field_fn *parse;  /* validates and stores the value */
};

/* Walks obj's members in document order (ptr is obj's pointer): a member
 * whose key is in spec (at most 32 entries) and whose `where` bits meet
 * `allow` is parsed into target; unknown keys, repeated keys (the first
 * occurrence is used) and fields that do not apply are recorded, naming
 * the object as kind ("a step", "an \"le\" step"). Returns the bit set of
 * the fields present (1u << spec index). */
unsigned recipe__walk_object(const cJSON *obj, const char *ptr,
                             const struct field_spec *spec, int n_spec,
                             unsigned allow, const char *kind, void *target,
                             struct recipe_errors *errs);

/* Records an error that is a count limit (errs->n_limit counts it too,
 * so recipe_parse can answer CF_ELIMIT). */
void recipe__add_limit(struct recipe_errors *errs, const char *pointer,
                       const char *fmt, ...) CF_PRINTF(3, 4);

/* A finite number into *out; false (and an error) otherwise. */
bool recipe__get_number(const cJSON *v, const char *ptr, const char *name,
                        struct recipe_errors *errs, double *out);

/* A finite number > 0 into *out, or an error (out untouched). */
void recipe__get_positive(const cJSON *v, const char *ptr, const char *name,
                          struct recipe_errors *errs, double *out);

/* A boolean into *out, or an error (out untouched). */
void recipe__get_bool(const cJSON *v, const char *ptr, const char *name,
                      struct recipe_errors *errs, bool *out);

/* Index of v's string among the NULL-terminated words, or -1 with an
 * error listing them as `choices` ("\"x\" or \"t\""). */
int recipe__get_word(const cJSON *v, const char *ptr, const char *name,
                     const char *const *words, const char *choices,
                     struct recipe_errors *errs);

/* An integer lo..hi into *out, or an error (out untouched). */
void recipe__get_int(const cJSON *v, const char *ptr, const char *name, int lo,
                     int hi, struct recipe_errors *errs, int *out);

/* "epsilon": a number in (0, 100] (percent of chord) into *out; false
 * (and an error) otherwise. */
bool recipe__get_epsilon(const cJSON *v, const char *ptr, const char *name,
                         struct recipe_errors *errs, double *out);

/* "segment": [x_start, x_end], both in [0, 1], x_start < x_end, into
 * *x_start and *x_end (untouched on error). */
void recipe__get_segment(const cJSON *v, const char *ptr, const char *name,
                         struct recipe_errors *errs, double *x_start,
                         double *x_end);

/* Thickness "at": an array of at most CF_MAX_STATIONS distinct numbers in
 * (0, 1), appended to stations[*n] (the valid ones, in order; the rest
 * are recorded errors). */
void recipe__get_stations(const cJSON *v, const char *ptr, const char *name,
                          struct recipe_errors *errs, double *stations, int *n);

/* "knot_reduction": "auto", "off" or an integer n0 in 1..RECIPE_N0_MAX
 * into *mode (and *n0 for a fixed one). */
void recipe__get_knots(const cJSON *v, const char *ptr, const char *name,
                       struct recipe_errors *errs, enum cf_knot_reduction *mode,
                       int *n0);

/* "target": {"max_extrema": K, "monotone": [[x_a, x_b], ...]} (at least
 * one of the two; optional "accept_bounds": bool) into *out, whose max_extrema must be preset (-1: none) and
 * n_monotone 0; false (and errors) when invalid. The search range is
 * the caller's. */
bool recipe__get_target(const cJSON *v, const char *ptr, const char *name,
                        struct recipe_errors *errs, struct recipe_target *out);

/* Copies src into dst (capacity cap >= 8), shortened to QUOTE_MAX bytes at
 * a UTF-8 character boundary with "..." appended, for quoting user text
 * in a message. Returns dst. */
const char *recipe__quote(char *dst, size_t cap, const char *src);

/* base + "/" + key (escaped per RFC 6901) into out, RECIPE_POINTER_SIZE
 * bytes, cut at a character boundary when too long. */
void recipe__ptr_key(char *out, const char *base, const char *key);

/* base + "/" + index into out (RECIPE_POINTER_SIZE bytes). */
void recipe__ptr_index(char *out, const char *base, int index);

/* "a string", "an array", "null", ... for a message about the type of v.
 * Static string. */
const char *recipe__type_name(const cJSON *v);

#endif /* CFACS_API_RECIPE_INT_H */
