/* SPDX-License-Identifier: MIT */
/* axisrot-internal.h -- helpers of the generated code; not installed */
#ifndef AXISROT_INTERNAL_H
#define AXISROT_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* 2^-e, for e the binary exponent of max(|u|,|v|,|w|) > 0 (as frexp gives
   it), raised to -1020 at least: the scaled largest component lies in
   [0.5, 1), or in [2^-54, 0.5) if it is below 2^-1021, so that no square of
   the scaled direction overflows, their sum does not underflow, and no
   product of a scaled component by a position (at most MAX/32) overflows.
   Multiplying by it is exact, but for a component more than 2^1021 times
   smaller than the largest, which may lose low bits to gradual underflow;
   it is then below 2^-1021 of the length.  Read from the bits, with no libm
   call; above 2^1020 it is subnormal, the product of two powers of two. */
static inline double axisrot__scale(double u, double v, double w)
{
	double m = fabs(u) > fabs(v) ? fabs(u) : fabs(v), s, t = 1;
	uint64_t bits;
	int e;
	m = m > fabs(w) ? m : fabs(w);
	memcpy(&bits, &m, sizeof bits);
	e = (int)((bits >> 52) & 0x7ff) - 1022;    /* frexp's exponent; subnormals: -1022 */
	e = e < -1020 ? -1020 : e;
	if (e > 1020) {
		bits = (uint64_t)(1023 - (e - 1020)) << 52;
		memcpy(&t, &bits, sizeof t);
		e = 1020;
	}
	bits = (uint64_t)(1023 - e) << 52;
	memcpy(&s, &bits, sizeof s);
	return s * t;
}

/* The same in long double, where ldexpl gives the subnormal powers. */
static inline long double axisrot__scalel(long double u, long double v, long double w)
{
	long double m = fabsl(u) > fabsl(v) ? fabsl(u) : fabsl(v);
	int e;
	m = m > fabsl(w) ? m : fabsl(w);
	(void)frexpl(m, &e);
	e = e < -16380 ? -16380 : e;
	return ldexpl(1, -e);
}

/* 2^-e for e the binary exponent of max(|a|,|b|,|c|) if it is negative
   (at least -1020), else 1: scales positions below 1 up, exactly, so that
   what they make in double-word arithmetic stays out of the subnormal
   range, and leaves the others. */
static inline double axisrot__scale_up(double a, double b, double c)
{
	double m = fabs(a) > fabs(b) ? fabs(a) : fabs(b), s;
	uint64_t bits;
	int e;
	m = m > fabs(c) ? m : fabs(c);
	memcpy(&bits, &m, sizeof bits);
	e = (int)((bits >> 52) & 0x7ff) - 1022;    /* frexp's exponent; subnormals: -1022 */
	if (e >= 0 || m == 0)
		return 1;
	e = e < -1020 ? -1020 : e;
	bits = (uint64_t)(1023 - e) << 52;
	memcpy(&s, &bits, sizeof s);
	return s;
}

static inline long double axisrot__scale_upl(long double a, long double b, long double c)
{
	long double m = fabsl(a) > fabsl(b) ? fabsl(a) : fabsl(b);
	int e;
	m = m > fabsl(c) ? m : fabsl(c);
	(void)frexpl(m, &e);
	if (e >= 0 || m == 0)
		return 1;
	e = e < -16380 ? -16380 : e;
	return ldexpl(1, -e);
}

/* The batch functions and the double-word ones are compiled for the CPU
   they run on: AVX-512 (x86-64 v4) and AVX2 with FMA (v3) where the CPU
   has them, chosen at load time; so are the fast style's rotations, for
   the VEX encoding (three operands: fewer moves).  The double-word
   products are one fma instruction there (AXISROT__FMA: a call to fma in
   the default version, and Dekker's split where the library is built
   without the clones; all are exact, so all agree).  No version contracts
   a*b + c (ISO C's default; fp-contract=off holds it under -std=gnu11
   too, whose default contracts), so every version computes the same
   results, bit for bit -- with gcc 12 only if its
   SLP vectorizer stays off in the clones: with it, tests/t-regen.sh finds
   results one ulp apart from the portable build's (in the paper style's
   batch functions, and in the double-word code); the loops are written
   for the loop vectorizer, which keeps them identical.  Sanitizer builds
   (address, thread) get the portable code: their runtimes do not run the
   clones' resolvers, which are called before they start (ThreadSanitizer
   crashes in them). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) \
	&& !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define AXISROT__CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), \
	optimize("no-tree-slp-vectorize", "fp-contract=off")))
#define AXISROT__FMA 1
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
