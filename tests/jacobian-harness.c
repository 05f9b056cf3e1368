/* SPDX-License-Identifier: MIT */
/* jacobian-harness -- what axisrot-gen c --jacobian emits, against central
   differences of the functions it differentiates (emitted beside them):
   a product of the data file (yxz), a point (line_point), a 3x3 matrix
   (axis_matrix).  Compiled by tests/t-products.sh with GENERATED the
   header. */
#include <stdio.h>
#include <math.h>
#include GENERATED
static int bad;
static void near(const char *what, double got, double want, double scale)
{
	if (!(fabs(got - want) <= 1e-7 * scale)) { printf("%s: %.17g, central differences %.17g\n", what, got, want); bad = 1; }
}
int main(void)
{
	/* yxz: D[k] = dm/d(alpha, beta, gamma) */
	double q[3] = {0.3, -1.1, 2.2}, m[4][4], D[3][4][4], mp[4][4], mm[4][4], h = 1e-6;
	my_yxz_jacobian(m, D, q[0], q[1], q[2]);
	for (int k = 0; k < 3; k++) {
		double a[3] = {q[0], q[1], q[2]}, b[3] = {q[0], q[1], q[2]};
		a[k] += h, b[k] -= h;
		my_yxz(mp, a[0], a[1], a[2]);
		my_yxz(mm, b[0], b[1], b[2]);
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				near("yxz", D[k][i][j], (mp[i][j] - mm[i][j]) / (2 * h), 1);
	}
	my_yxz(mp, q[0], q[1], q[2]);
	for (int i = 0; i < 16; i++)
		near("yxz m", (&m[0][0])[i], (&mp[0][0])[i], 1);
	/* line_point: J[3][10] */
	{
		double x[10] = {1.5, -2, 0.25, 0.5, 1, -1.5, 0.3, -0.4, 1.2, 0.9}, p[3], J[3][10], pp[3], pm[3];
		if (my_line_point_jacobian(p, J, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9]))
			return 1;
		for (int k = 0; k < 10; k++) {
			double a[10], b[10];
			for (int i = 0; i < 10; i++)
				a[i] = b[i] = x[i];
			a[k] += h, b[k] -= h;
			my_line_point(pp, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9]);
			my_line_point(pm, b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9]);
			for (int i = 0; i < 3; i++)
				near("line_point", J[i][k], (pp[i] - pm[i]) / (2 * h), 10);
		}
	}
	/* axis_matrix: D[4][3][3] in (u, v, w, theta) */
	{
		double x[4] = {0.3, -0.4, 1.2, 0.9}, m3[3][3], D3[4][3][3], ap[3][3], am[3][3];
		if (my_axis_matrix_jacobian(m3, D3, x[0], x[1], x[2], x[3]))
			return 1;
		for (int k = 0; k < 4; k++) {
			double a[4] = {x[0], x[1], x[2], x[3]}, b[4] = {x[0], x[1], x[2], x[3]};
			a[k] += h, b[k] -= h;
			my_axis_matrix(ap, a[0], a[1], a[2], a[3]);
			my_axis_matrix(am, b[0], b[1], b[2], b[3]);
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++)
					near("axis_matrix", D3[k][i][j], (ap[i][j] - am[i][j]) / (2 * h), 1);
		}
	}
	if (!bad)
		printf("every derivative agrees with central differences\n");
	return bad;
}
