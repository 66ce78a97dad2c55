/*
 * stress_rng.h - the generator's deterministic random numbers (header
 * only): xoshiro256** (Blackman and Vigna, 2018) seeded through
 * splitmix64 from (seed, stream), so each case has its own independent
 * stream and can be regenerated alone. Same numbers on every platform;
 * normal deviates by Box-Muller. A state is used by one thread at a time.
 */
#ifndef CFACS_TESTS_STRESS_RNG_H
#define CFACS_TESTS_STRESS_RNG_H

#include <math.h>
#include <stdint.h>

/* Generator state. */
struct stress_rng {
    uint64_t s[4]; /* xoshiro256** state, never all zero */
};

static inline uint64_t
stress_rng_splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* Seeds r from (seed, stream). */
static inline void
stress_rng_seed(struct stress_rng *r, uint64_t seed, uint64_t stream)
{
    uint64_t x =
        seed ^ (stream * 0xd1b54a32d192ed03ULL + 0x2545f4914f6cdd1dULL);
    for (int i = 0; i < 4; i++)
        r->s[i] = stress_rng_splitmix(&x);
}

static inline uint64_t
stress_rng_next(struct stress_rng *r)
{
    uint64_t *s = r->s;
    uint64_t v = s[1] * 5;
    uint64_t out = ((v << 7) | (v >> 57)) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    return out;
}

/* Uniform in [0, 1), 53 random bits. */
static inline double
stress_rng_uniform(struct stress_rng *r)
{
    return (double)(stress_rng_next(r) >> 11) * 0x1.0p-53;
}

/* Uniform in [lo, hi). */
static inline double
stress_rng_range(struct stress_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * stress_rng_uniform(r);
}

/* Uniform integer in [lo, hi] (hi >= lo). */
static inline int
stress_rng_int(struct stress_rng *r, int lo, int hi)
{
    return lo + (int)(stress_rng_uniform(r) * (double)(hi - lo + 1));
}

/* Log-uniform in [lo, hi]. */
static inline double
stress_rng_log(struct stress_rng *r, double lo, double hi)
{
    return exp(stress_rng_range(r, log(lo), log(hi)));
}

/* Standard normal deviate (Box-Muller, one of the pair). */
static inline double
stress_rng_normal(struct stress_rng *r)
{
    double u = 1.0 - stress_rng_uniform(r), v = stress_rng_uniform(r);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

/* Index drawn with probabilities p[0..k-1] (summing to 1). */
static inline int
stress_rng_pick(struct stress_rng *r, const double *p, int k)
{
    double u = stress_rng_uniform(r), c = 0.0;
    for (int i = 0; i < k - 1; i++) {
        c += p[i];
        if (u < c)
            return i;
    }
    return k - 1;
}

#endif /* CFACS_TESTS_STRESS_RNG_H */
