/* SPDX-License-Identifier: MIT */
/* product-harness -- a product of the data file's own, emitted by
   axisrot-gen as PREFIX_yxz(m, alpha, beta, gamma), against R_y(beta)
   R_x(alpha) R_z(gamma) multiplied out in MPFR (128 bits) from the
   elementary rotations, on seeded angles.  Built by t-products.sh with
   GENERATED (the header). */
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>

#include GENERATED

#define PREC 128

/* R_x, R_y, R_z (k = 0, 1, 2) of angle t, as the article writes them */
static void rotation(mpfr_t m[3][3], int k, double t)
{
	mpfr_t c, s, th;
	int i = (k + 1) % 3, j = (k + 2) % 3;
	mpfr_inits2(PREC, c, s, th, (mpfr_ptr)0);
	mpfr_set_d(th, t, MPFR_RNDN);
	mpfr_sin_cos(s, c, th, MPFR_RNDN);
	for (int r = 0; r < 3; r++)
		for (int q = 0; q < 3; q++)
			mpfr_set_si(m[r][q], r == q, MPFR_RNDN);
	mpfr_set(m[i][i], c, MPFR_RNDN);
	mpfr_set(m[j][j], c, MPFR_RNDN);
	mpfr_neg(m[i][j], s, MPFR_RNDN);
	mpfr_set(m[j][i], s, MPFR_RNDN);
	mpfr_clears(c, s, th, (mpfr_ptr)0);
}

static void multiply(mpfr_t out[3][3], mpfr_t a[3][3], mpfr_t b[3][3])
{
	mpfr_t t, r[3][3];
	mpfr_init2(t, PREC);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			mpfr_init2(r[i][j], PREC);
			mpfr_set_zero(r[i][j], 1);
			for (int k = 0; k < 3; k++) {
				mpfr_mul(t, a[i][k], b[k][j], MPFR_RNDN);
				mpfr_add(r[i][j], r[i][j], t, MPFR_RNDN);
			}
		}
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			mpfr_set(out[i][j], r[i][j], MPFR_RNDN);
			mpfr_clear(r[i][j]);
		}
	mpfr_clear(t);
}

int main(void)
{
	unsigned long long state = 20261212;
	double worst = 0;
	int failures = 0;
	mpfr_t x[3][3], y[3][3], z[3][3], p[3][3];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			mpfr_inits2(PREC, x[i][j], y[i][j], z[i][j], p[i][j], (mpfr_ptr)0);
	for (int n = 0; n < 2000; n++) {
		double angle[3], m[4][4];
		for (int k = 0; k < 3; k++) {
			state = state * 6364136223846793005ULL + 1442695040888963407ULL;
			angle[k] = ((double)(state >> 11) / 9007199254740992.0) * 8 - 4;
		}
		my_yxz(m, angle[0], angle[1], angle[2]);
		rotation(x, 0, angle[0]);
		rotation(y, 1, angle[1]);
		rotation(z, 2, angle[2]);
		multiply(p, x, z);
		multiply(p, y, p);
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				double want = i < 3 && j < 3 ? mpfr_get_d(p[i][j], MPFR_RNDN) : i == j;
				/* error in ulps of 1, the entries' scale */
				double err = fabs(m[i][j] - want) / DBL_EPSILON;
				if (err > worst)
					worst = err;
				/* in double-word, rounded once: within a quarter of an
				   ulp of 1 and a little of the exact entry (as xyz's,
				   proved within 0.2514), so within half of MPFR's
				   rounding of it, and a little */
				if (err > 0.51) {
					printf("product-harness: FAIL: yxz(%a, %a, %a) m[%d][%d] = %a, MPFR %a\n",
					       angle[0], angle[1], angle[2], i, j, m[i][j], want);
					failures++;
				}
			}
	}
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			mpfr_clears(x[i][j], y[i][j], z[i][j], p[i][j], (mpfr_ptr)0);
	printf("product-harness: yxz against R_y R_x R_z in MPFR, 2000 samples: worst %.3g ulp of 1\n", worst);
	return failures != 0;
}
