/* axisrot-internal.h -- helpers of the generated code; not installed */
#ifndef AXISROT_INTERNAL_H
#define AXISROT_INTERNAL_H

#include <math.h>
#include <stddef.h>

/* The binary exponent e of max(|u|,|v|,|w|) > 0, so that ldexp(u, -e) is
   below 1 in magnitude and the largest is at least 1/2: squares of the
   scaled components can neither overflow nor all underflow.  A component
   more than 2^1022 times smaller than the largest may lose low bits to
   gradual underflow when scaled; it is then below 2^-1022 of the length. */
static inline int axisrot__expo(double u, double v, double w)
{
	int e;
	(void)frexp(fmax(fmax(fabs(u), fabs(v)), fabs(w)), &e);
	return e;
}

static inline int axisrot__expol(long double u, long double v, long double w)
{
	int e;
	(void)frexpl(fmaxl(fmaxl(fabsl(u), fabsl(v)), fabsl(w)), &e);
	return e;
}

/* The batch functions are compiled for the CPU they run on: AVX2 and
   AVX-512 where the CPU has them, chosen at load time.  No fma is enabled
   and C11 does not contract a*b + c, so every path computes the same
   results, bit for bit. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) \
	&& !defined(__SANITIZE_ADDRESS__)
#define AXISROT__CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define AXISROT__CLONES
#endif

/* Are all n values finite? */
static inline int axisrot__finite(const double *x, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(x[i]))
			return 0;
	return 1;
}

static inline int axisrot__finitef(const float *x, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(x[i]))
			return 0;
	return 1;
}

static inline int axisrot__finitel(const long double *x, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(x[i]))
			return 0;
	return 1;
}

#endif
