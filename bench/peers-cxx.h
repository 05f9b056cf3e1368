/* SPDX-License-Identifier: MIT */
/* peers-cxx.h -- the real peers, Eigen 3.4 and GLM 0.9.9 from Debian,
   called as their users call them (bench/peers-cxx.cpp), behind C
   functions for the benchmark and the audit.  Matrices come back row-major,
   m[i][j] row i, column j, as axisrot's.  The axis must be a unit vector. */
#ifndef AXISROT_BENCH_PEERS_CXX_H
#define AXISROT_BENCH_PEERS_CXX_H

#ifdef __cplusplus
extern "C" {
#endif

/* Eigen: (Translation3d(p) * AngleAxisd(theta, axis) * Translation3d(-p)).matrix() */
void peer_eigen_line(double m[4][4], double a, double b, double c, double u, double v, double w,
		     double theta);
/* Eigen: AngleAxisd(theta, axis).toRotationMatrix() */
void peer_eigen_axis(double m[3][3], double u, double v, double w, double theta);
/* the same in float (Translation3f, AngleAxisf) */
void peer_eigen_linef(float m[4][4], float a, float b, float c, float u, float v, float w, float theta);
/* GLM: translate(p) * rotate(theta, axis) * translate(-p), dmat4 */
void peer_glm_line(double m[4][4], double a, double b, double c, double u, double v, double w,
		   double theta);
/* the same in float (mat4) */
void peer_glm_linef(float m[4][4], float a, float b, float c, float u, float v, float w, float theta);

#ifdef __cplusplus
}
#endif

#endif
