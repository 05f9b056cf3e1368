/* SPDX-License-Identifier: MIT */
/* peers.h -- the peers no C or C++ library provides, written here from
   their formulas for the benchmark and the accuracy audit, and labelled
   hand-written there: the rotation about a point as Gohlke's
   transformations.py (Python) writes it, and the article's algorithm done
   numerically.  Eigen, GLM and cglm are the libraries themselves
   (peers-cxx.cpp, cglm's header). */
#ifndef AXISROT_BENCH_PEERS_H
#define AXISROT_BENCH_PEERS_H

#include <math.h>

/* Rodrigues' formula: t = 1 - cos, the unit axis times t on the outer
   product, cos on the diagonal, sin times the axis off it. */
static inline void peer_rotation(double r[3][3], double u, double v, double w, double theta)
{
	double cs = cos(theta), sn = sin(theta), t = 1 - cs;
	r[0][0] = cs + u * u * t, r[0][1] = u * v * t - w * sn, r[0][2] = u * w * t + v * sn;
	r[1][0] = v * u * t + w * sn, r[1][1] = cs + v * v * t, r[1][2] = v * w * t - u * sn;
	r[2][0] = w * u * t - v * sn, r[2][1] = w * v * t + u * sn, r[2][2] = cs + w * w * t;
}

/* About a point as Gohlke's transformations.py rotation_matrix(angle,
   direction, point) writes it: R, and the translation p - R p.  u, v, w
   must be a unit vector. */
static inline void peer_rodrigues(double m[4][4], double a, double b, double c, double u,
				  double v, double w, double theta)
{
	double r[3][3];
	double p[3] = {a, b, c};
	peer_rotation(r, u, v, w, theta);
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			m[i][j] = r[i][j];
		m[i][3] = p[i] - (r[i][0] * a + r[i][1] * b + r[i][2] * c);
		m[3][i] = 0;
	}
	m[3][3] = 1;
}

static inline void mat4_mul(double out[4][4], double x[4][4], double y[4][4])
{
	double t[4][4];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			t[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j] + x[i][3] * y[3][j];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out[i][j] = t[i][j];
}


/* The article's seven steps, multiplied out numerically: T_P1^-1 T_xz^-1
   T_z^-1 R_z(theta) T_z T_xz T_P1 (u, v not both zero). */
static inline void peer_product(double m[4][4], double a, double b, double c, double u, double v,
				double w, double theta)
{
	double r = sqrt(u * u + v * v), l = sqrt(u * u + v * v + w * w);
	double cs = cos(theta), sn = sin(theta);
	double tp1[4][4] = {{1, 0, 0, -a}, {0, 1, 0, -b}, {0, 0, 1, -c}, {0, 0, 0, 1}};
	double tp1i[4][4] = {{1, 0, 0, a}, {0, 1, 0, b}, {0, 0, 1, c}, {0, 0, 0, 1}};
	double txz[4][4] = {{u / r, v / r, 0, 0}, {-v / r, u / r, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
	double txzi[4][4] = {{u / r, -v / r, 0, 0}, {v / r, u / r, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
	double tz[4][4] = {{w / l, 0, -r / l, 0}, {0, 1, 0, 0}, {r / l, 0, w / l, 0}, {0, 0, 0, 1}};
	double tzi[4][4] = {{w / l, 0, r / l, 0}, {0, 1, 0, 0}, {-r / l, 0, w / l, 0}, {0, 0, 0, 1}};
	double rz[4][4] = {{cs, -sn, 0, 0}, {sn, cs, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
	mat4_mul(m, txz, tp1);
	mat4_mul(m, tz, m);
	mat4_mul(m, rz, m);
	mat4_mul(m, tzi, m);
	mat4_mul(m, txzi, m);
	mat4_mul(m, tp1i, m);
}

#endif
