/* axisrot-internal.h -- helpers of the generated code; not installed */
#ifndef AXISROT_INTERNAL_H
#define AXISROT_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* 2^-e, for e the binary exponent of max(|u|,|v|,|w|) > 0 (as frexp gives
   it), clamped to [-1020, 1020] so that 2^-e is a normal number: the scaled
   largest component lies in [2^-54, 16], so no square of the scaled
   direction overflows and their sum does not underflow.  Multiplying by it
   is exact, but for a component more than 2^1022 times smaller than the
   largest, which may lose low bits to gradual underflow; it is then below
   2^-1022 of the length.  Read from the bits, with no libm call. */
static inline double axisrot__scale(double u, double v, double w)
{
	double m = fabs(u) > fabs(v) ? fabs(u) : fabs(v), s;
	uint64_t bits;
	int e;
	m = m > fabs(w) ? m : fabs(w);
	memcpy(&bits, &m, sizeof bits);
	e = (int)((bits >> 52) & 0x7ff) - 1022;    /* frexp's exponent; subnormals: -1022 */
	e = e > 1020 ? 1020 : e < -1020 ? -1020 : e;
	bits = (uint64_t)(1023 - e) << 52;
	memcpy(&s, &bits, sizeof s);
	return s;
}

static inline long double axisrot__scalel(long double u, long double v, long double w)
{
	long double m = fabsl(u) > fabsl(v) ? fabsl(u) : fabsl(v);
	int e;
	m = m > fabsl(w) ? m : fabsl(w);
	(void)frexpl(m, &e);
	e = e > 16380 ? 16380 : e < -16380 ? -16380 : e;
	return ldexpl(1, -e);
}

/* The batch functions and the double-word ones are compiled for the CPU
   they run on: x86-64-v4 (AVX-512) and v3 (AVX2 and FMA) where the CPU has
   them, chosen at load time.  C11 does not contract a*b + c, and the only
   fma is the exact product of the double-word arithmetic (a libm call in
   the default version), so every version computes the same results, bit
   for bit. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) \
	&& !defined(__SANITIZE_ADDRESS__)
#define AXISROT__CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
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
