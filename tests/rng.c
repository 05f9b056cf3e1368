/* SPDX-License-Identifier: MIT */
/* rng -- the tests' seeded random numbers and input domains */
#include "rng.h"

uint64_t rng_seed = DEFAULT_SEED;
static uint64_t state;

void rng_start_at(int iteration)
{
	const char *env = getenv("AXISROT_SEED");
	if (env)
		rng_seed = strtoull(env, NULL, 0);
	state = rng_seed + (uint64_t)iteration * 0xd1b54a32d192ed03u;
}

void rng_range(int n, int *first, int *end)
{
	const char *env = getenv("AXISROT_ITERATION"), *cap = getenv("AXISROT_SAMPLES");
	int most = cap ? atoi(cap) : 0;
	*first = 0;
	*end = most > 0 && most < n ? most : n;
	if (env) {
		*first = atoi(env);
		*end = *first + 1;
	}
}

uint64_t rnd_u64_from(uint64_t *s)
{
	/* splitmix64 */
	uint64_t z = (*s += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

uint64_t rnd_u64(void)
{
	return rnd_u64_from(&state);
}

long double rnd_unit(void)
{
	return (long double)(rnd_u64() >> 11) * 0x1p-53L;
}

long double rnd_gauss(void)
{
	long double u1 = rnd_unit(), u2 = rnd_unit();
	if (u1 < 1e-300L)
		u1 = 1e-300L;
	return sqrtl(-2 * logl(u1)) * cosl(6.283185307179586476925L * u2);
}

int rnd_int(int lo, int hi)
{
	return lo + (int)(rnd_u64() % (uint64_t)(hi - lo + 1));
}

long double rnd_logu(long double lo, long double hi)
{
	long double x = expl(logl(lo) + (logl(hi) - logl(lo)) * rnd_unit());
	return rnd_u64() & 1 ? x : -x;
}

void rnd_direction(long double d[3])
{
	long double n = 0;
	int near = rnd_int(0, 5);       /* 0-2: near that axis; else anywhere */
	for (int k = 0; k < 3; k++) {
		d[k] = rnd_gauss();
		if (near < 3 && k != near)
			d[k] *= powl(10, -12 * rnd_unit());
		n += d[k] * d[k];
	}
	n = sqrtl(n);
	for (int k = 0; k < 3; k++)
		d[k] /= n;
}
