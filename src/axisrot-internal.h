/* SPDX-License-Identifier: MIT */
/* axisrot-internal.h -- helpers of the generated code; not installed */
#ifndef AXISROT_INTERNAL_H
#define AXISROT_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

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
