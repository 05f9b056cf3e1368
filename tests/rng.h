/* SPDX-License-Identifier: MIT */
/* rng.h -- the tests' seeded random numbers and input domains.  The seed
   is AXISROT_SEED (default below); every failure prints it. */
#ifndef AXISROT_TESTS_RNG_H
#define AXISROT_TESTS_RNG_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#define DEFAULT_SEED 20261212u

extern uint64_t rng_seed;

/* Start iteration i of a seeded loop: the state depends on the seed
   (AXISROT_SEED) and i alone, so any iteration replays by itself. */
void rng_start_at(int iteration);
/* The iterations to run: [0, n), the first AXISROT_SAMPLES of them if
   that is set and smaller (the sanitizers' run), or just
   AXISROT_ITERATION if set. */
void rng_range(int n, int *first, int *end);
uint64_t rnd_u64(void);
/* The same generator on a state of the caller's: draws that leave the
   iteration's own sequence as it was */
uint64_t rnd_u64_from(uint64_t *state);
long double rnd_unit(void);    /* uniform in [0, 1) */
long double rnd_gauss(void);   /* standard normal */
int rnd_int(int lo, int hi);   /* uniform in [lo, hi] */
/* |x| log-uniform in [lo, hi], random sign */
long double rnd_logu(long double lo, long double hi);

/* A direction: over the sphere, or (half the time) clustered near one
   axis with the other components as small as 1e-12; unit length. */
void rnd_direction(long double d[3]);

#endif
