/* SPDX-License-Identifier: MIT */
/* contract-status -- the emitted checks under a compiler that contracts
   a*b + c into fma (GCC in C++ and its GNU modes of C, with -mfma): a
   position past MAX/32 beside one of the other sign is still
   AXISROT_ERANGE, in every order, and at MAX/32 each succeeds.  Built by
   tests/t-regen.sh from the double header of the fast and accurate
   styles (prefix ct_). */
#include <float.h>
#include <stdio.h>

#include GENERATED

static int fails;

static void expect(const char *what, int got, int want)
{
	if (got != want) {
		printf("contract-status: FAIL: %s: status %d, not %d\n", what, got, want);
		fails++;
	}
}

int main(void)
{
	const double lim = DBL_MAX / 32, big = 1.5 * lim;
	double p[3], m[4][4];
	for (int k = 0; k < 2; k++) {
		double x = k ? -lim : big, y = k ? big : -lim;
		expect("fast_line_point", ct_fast_line_point(p, x, y, 0, 0, 0, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("line_point", ct_line_point(p, x, y, 0, 0, 0, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("fast_line_point (P1)", ct_fast_line_point(p, 0, 0, 0, x, y, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("fast_line_matrix", ct_fast_line_matrix(m, x, y, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("line_matrix", ct_line_matrix(m, x, y, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("fast_two_point_matrix", ct_fast_two_point_matrix(m, x, y, 0, 0, 0, 1, 1), CT_ERANGE);
		expect("fast_axis_point", ct_fast_axis_point(p, x, y, 0, 0, 0, 1, 1), CT_ERANGE);
	}
	expect("fast_line_point at MAX/32", ct_fast_line_point(p, lim, -lim, lim, -lim, lim, -lim, 0, 0, 1, 1), CT_OK);
	expect("fast_line_matrix at MAX/32", ct_fast_line_matrix(m, lim, -lim, lim, 0, 0, 1, 1), CT_OK);
	printf("contract-status: %s\n", fails ? "failed" : "every status right under contraction");
	return fails != 0;
}
