/* axisrot.h -- rotation about an arbitrary axis or line in three dimensions,
   after G. Murray, "Rotation About an Arbitrary Axis in 3 Dimensions".

   Conventions, for every function:
   - Points are column vectors (x, y, z, 1); a matrix acts on the left,
     p' = M p, as in the article.  Matrices are row-major: m[i][j] is row i,
     column j.  A 3x3 matrix is the 4x4 one without its last row and column.
   - theta is in radians.  Positive theta turns counterclockwise when seen
     from the tip of <u,v,w> looking back at the line (right-hand rule):
     (1,1,0) about the x axis by pi/2 goes to (1,0,1).
   - Each function comes in double, float (suffix f) and long double
     (suffix l), as libm's do.  The plain names are the accurate style; the
     article's own formulas, as published, are axisrot_paper_<same name>.
   - Functions that return int return AXISROT_OK, or an error status and
     then leave their output untouched.  The _unit functions trust their
     caller: <u,v,w> must be a unit vector (|<u,v,w>|^2 within 2^-20 of 1:
     the accurate style corrects that to its full accuracy) and every input
     finite; they check nothing and return nothing.

   The accurate style is correctly rounded but for a few hundredths of an
   ulp (docs/accuracy.md: at most 0.51 ulp normwise, in every type and over
   every domain measured).  In double and long double it computes each
   entry in double-word arithmetic, with its own double-word sin and cos of
   theta/2, and rounds it once; float is computed in double.  The general
   form scales <u,v,w> by a power of two, so that any finite non-zero
   direction works; the _unit forms take the direction's rounding into
   account (to second order in |<u,v,w>|^2 - 1), so that a direction
   normalized in the type costs nothing.  The batch functions take R - I
   from that code, rounded, and apply it to each point in plain arithmetic
   (a few ulps).  The paper style, two to four times faster, computes the
   article's formulas in plain arithmetic with libm's sin and cos (up to
   about 7 ulps), and fails with AXISROT_ERANGE where L = u^2 + v^2 + w^2
   over- or underflows. */
#ifndef AXISROT_H
#define AXISROT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
	AXISROT_OK = 0,
	AXISROT_EZERO = 1,      /* the direction <u,v,w> is zero, or P1 = P2 */
	AXISROT_EINVAL = 2,     /* an input is NaN or infinite */
	AXISROT_ERANGE = 3,     /* a coordinate exceeds MAX/32 in magnitude (below that no
				   result overflows); paper style: L = u^2+v^2+w^2 or a
				   result out of the range of the type */
	AXISROT_EPARALLEL = 4   /* T_xz, T_z: <u,v,w> is parallel to the z axis */
};

/* A short English description of a status; never NULL. */
const char *axisrot_strerror(int status);

/* ---- Rotation about the line through (a,b,c) with direction <u,v,w>
   (article section 6).  Any non-zero direction; _unit: a unit one. */

int axisrot_line_matrix(double m[4][4], double a, double b, double c,
	double u, double v, double w, double theta);
int axisrot_line_matrixf(float m[4][4], float a, float b, float c,
	float u, float v, float w, float theta);
int axisrot_line_matrixl(long double m[4][4], long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);
void axisrot_line_matrix_unit(double m[4][4], double a, double b, double c,
	double u, double v, double w, double theta);
void axisrot_line_matrix_unitf(float m[4][4], float a, float b, float c,
	float u, float v, float w, float theta);
void axisrot_line_matrix_unitl(long double m[4][4], long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);

/* p = f(x,y,z,a,b,c,u,v,w,theta), the point (x,y,z) rotated. */
int axisrot_line_point(double p[3], double x, double y, double z,
	double a, double b, double c, double u, double v, double w, double theta);
int axisrot_line_pointf(float p[3], float x, float y, float z,
	float a, float b, float c, float u, float v, float w, float theta);
int axisrot_line_pointl(long double p[3], long double x, long double y, long double z,
	long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);
void axisrot_line_point_unit(double p[3], double x, double y, double z,
	double a, double b, double c, double u, double v, double w, double theta);
void axisrot_line_point_unitf(float p[3], float x, float y, float z,
	float a, float b, float c, float u, float v, float w, float theta);
void axisrot_line_point_unitl(long double p[3], long double x, long double y, long double z,
	long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);

/* The line through P1 = (a,b,c) and P2 = (d,e,f): direction <d-a, e-b, f-c>.
   AXISROT_EZERO when P1 = P2. */
int axisrot_two_point_matrix(double m[4][4], double a, double b, double c,
	double d, double e, double f, double theta);
int axisrot_two_point_matrixf(float m[4][4], float a, float b, float c,
	float d, float e, float f, float theta);
int axisrot_two_point_matrixl(long double m[4][4], long double a, long double b, long double c,
	long double d, long double e, long double f, long double theta);

/* ---- Batch: n points about one line, each as axisrot_line_point computes
   it.  axisrot_line_points reads and writes (x,y,z) triples (out may equal
   in); axisrot_line_points_soa rotates three arrays in place.  Every
   argument and every coordinate is checked before anything is written:
   AXISROT_EINVAL (NaN or infinite), AXISROT_EZERO, or AXISROT_ERANGE when a
   magnitude exceeds the type's MAX / 32 (below that no result overflows). */

int axisrot_line_points(double (*out)[3], const double (*in)[3], size_t n, double a, double b,
	double c, double u, double v, double w, double theta);
int axisrot_line_pointsf(float (*out)[3], const float (*in)[3], size_t n, float a, float b,
	float c, float u, float v, float w, float theta);
int axisrot_line_pointsl(long double (*out)[3], const long double (*in)[3], size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
void axisrot_line_points_unit(double (*out)[3], const double (*in)[3], size_t n, double a,
	double b, double c, double u, double v, double w, double theta);
void axisrot_line_points_unitf(float (*out)[3], const float (*in)[3], size_t n, float a, float b,
	float c, float u, float v, float w, float theta);
void axisrot_line_points_unitl(long double (*out)[3], const long double (*in)[3], size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
int axisrot_line_points_soa(double *x, double *y, double *z, size_t n, double a, double b,
	double c, double u, double v, double w, double theta);
int axisrot_line_points_soaf(float *x, float *y, float *z, size_t n, float a, float b, float c,
	float u, float v, float w, float theta);
int axisrot_line_points_soal(long double *x, long double *y, long double *z, size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
void axisrot_line_points_soa_unit(double *x, double *y, double *z, size_t n, double a, double b,
	double c, double u, double v, double w, double theta);
void axisrot_line_points_soa_unitf(float *x, float *y, float *z, size_t n, float a, float b,
	float c, float u, float v, float w, float theta);
void axisrot_line_points_soa_unitl(long double *x, long double *y, long double *z, size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);

/* ---- Rotation about the axis <u,v,w> through the origin (section 5). */

int axisrot_axis_matrix(double m[3][3], double u, double v, double w, double theta);
int axisrot_axis_matrixf(float m[3][3], float u, float v, float w, float theta);
int axisrot_axis_matrixl(long double m[3][3], long double u, long double v, long double w,
	long double theta);
void axisrot_axis_matrix_unit(double m[3][3], double u, double v, double w, double theta);
void axisrot_axis_matrix_unitf(float m[3][3], float u, float v, float w, float theta);
void axisrot_axis_matrix_unitl(long double m[3][3], long double u, long double v, long double w,
	long double theta);

/* p = f(x,y,z,u,v,w,theta). */
int axisrot_axis_point(double p[3], double x, double y, double z,
	double u, double v, double w, double theta);
int axisrot_axis_pointf(float p[3], float x, float y, float z,
	float u, float v, float w, float theta);
int axisrot_axis_pointl(long double p[3], long double x, long double y, long double z,
	long double u, long double v, long double w, long double theta);
void axisrot_axis_point_unit(double p[3], double x, double y, double z,
	double u, double v, double w, double theta);
void axisrot_axis_point_unitf(float p[3], float x, float y, float z,
	float u, float v, float w, float theta);
void axisrot_axis_point_unitl(long double p[3], long double x, long double y, long double z,
	long double u, long double v, long double w, long double theta);

/* ---- Elementary rotations (section 3), as 4x4 matrices. */

void axisrot_rx(double m[4][4], double alpha);
void axisrot_rxf(float m[4][4], float alpha);
void axisrot_rxl(long double m[4][4], long double alpha);
void axisrot_ry(double m[4][4], double beta);
void axisrot_ryf(float m[4][4], float beta);
void axisrot_ryl(long double m[4][4], long double beta);
void axisrot_rz(double m[4][4], double gamma);
void axisrot_rzf(float m[4][4], float gamma);
void axisrot_rzl(long double m[4][4], long double gamma);
/* R_z(gamma) R_y(beta) R_x(alpha): about x, then y, then z. */
void axisrot_xyz(double m[4][4], double alpha, double beta, double gamma);
void axisrot_xyzf(float m[4][4], float alpha, float beta, float gamma);
void axisrot_xyzl(long double m[4][4], long double alpha, long double beta, long double gamma);
/* R_x(alpha) R_y(beta) R_z(gamma): about z, then y, then x. */
void axisrot_zyx(double m[4][4], double alpha, double beta, double gamma);
void axisrot_zyxf(float m[4][4], float alpha, float beta, float gamma);
void axisrot_zyxl(long double m[4][4], long double alpha, long double beta, long double gamma);

/* ---- The article's step matrices (sections 2 and 4). */

/* T_P1: the translation that takes P1 = (a,b,c) to the origin. */
void axisrot_t_p1(double m[4][4], double a, double b, double c);
void axisrot_t_p1f(float m[4][4], float a, float b, float c);
void axisrot_t_p1l(long double m[4][4], long double a, long double b, long double c);
/* T_xz: about z, taking <u,v,w> into the xz plane.  T_z: about y, taking
   T_xz <u,v,w> onto the z axis, so that T_z T_xz <u,v,w> = (0, 0, sqrt(L)).
   Both are undefined for u = v = 0: AXISROT_EPARALLEL (AXISROT_EZERO if w
   is zero too). */
int axisrot_t_xz(double m[4][4], double u, double v, double w);
int axisrot_t_xzf(float m[4][4], float u, float v, float w);
int axisrot_t_xzl(long double m[4][4], long double u, long double v, long double w);
int axisrot_t_z(double m[4][4], double u, double v, double w);
int axisrot_t_zf(float m[4][4], float u, float v, float w);
int axisrot_t_zl(long double m[4][4], long double u, long double v, long double w);

/* ---- The paper style: the article's published formulas, evaluated as
   written (cos and sin of theta, 1 - cos theta, division by L), in the
   argument type.  Same contracts as above. */

int axisrot_paper_line_matrix(double m[4][4], double a, double b, double c,
	double u, double v, double w, double theta);
int axisrot_paper_line_matrixf(float m[4][4], float a, float b, float c,
	float u, float v, float w, float theta);
int axisrot_paper_line_matrixl(long double m[4][4], long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);
void axisrot_paper_line_matrix_unit(double m[4][4], double a, double b, double c,
	double u, double v, double w, double theta);
void axisrot_paper_line_matrix_unitf(float m[4][4], float a, float b, float c,
	float u, float v, float w, float theta);
void axisrot_paper_line_matrix_unitl(long double m[4][4], long double a, long double b,
	long double c, long double u, long double v, long double w, long double theta);
int axisrot_paper_line_point(double p[3], double x, double y, double z,
	double a, double b, double c, double u, double v, double w, double theta);
int axisrot_paper_line_pointf(float p[3], float x, float y, float z,
	float a, float b, float c, float u, float v, float w, float theta);
int axisrot_paper_line_pointl(long double p[3], long double x, long double y, long double z,
	long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);
void axisrot_paper_line_point_unit(double p[3], double x, double y, double z,
	double a, double b, double c, double u, double v, double w, double theta);
void axisrot_paper_line_point_unitf(float p[3], float x, float y, float z,
	float a, float b, float c, float u, float v, float w, float theta);
void axisrot_paper_line_point_unitl(long double p[3], long double x, long double y, long double z,
	long double a, long double b, long double c,
	long double u, long double v, long double w, long double theta);
int axisrot_paper_two_point_matrix(double m[4][4], double a, double b, double c,
	double d, double e, double f, double theta);
int axisrot_paper_two_point_matrixf(float m[4][4], float a, float b, float c,
	float d, float e, float f, float theta);
int axisrot_paper_two_point_matrixl(long double m[4][4], long double a, long double b,
	long double c, long double d, long double e, long double f, long double theta);
int axisrot_paper_axis_matrix(double m[3][3], double u, double v, double w, double theta);
int axisrot_paper_axis_matrixf(float m[3][3], float u, float v, float w, float theta);
int axisrot_paper_axis_matrixl(long double m[3][3], long double u, long double v,
	long double w, long double theta);
void axisrot_paper_axis_matrix_unit(double m[3][3], double u, double v, double w, double theta);
void axisrot_paper_axis_matrix_unitf(float m[3][3], float u, float v, float w, float theta);
void axisrot_paper_axis_matrix_unitl(long double m[3][3], long double u, long double v,
	long double w, long double theta);
int axisrot_paper_axis_point(double p[3], double x, double y, double z,
	double u, double v, double w, double theta);
int axisrot_paper_axis_pointf(float p[3], float x, float y, float z,
	float u, float v, float w, float theta);
int axisrot_paper_axis_pointl(long double p[3], long double x, long double y, long double z,
	long double u, long double v, long double w, long double theta);
void axisrot_paper_axis_point_unit(double p[3], double x, double y, double z,
	double u, double v, double w, double theta);
void axisrot_paper_axis_point_unitf(float p[3], float x, float y, float z,
	float u, float v, float w, float theta);
void axisrot_paper_axis_point_unitl(long double p[3], long double x, long double y,
	long double z, long double u, long double v, long double w, long double theta);
int axisrot_paper_line_points(double (*out)[3], const double (*in)[3], size_t n, double a,
	double b, double c, double u, double v, double w, double theta);
int axisrot_paper_line_pointsf(float (*out)[3], const float (*in)[3], size_t n, float a,
	float b, float c, float u, float v, float w, float theta);
int axisrot_paper_line_pointsl(long double (*out)[3], const long double (*in)[3], size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
void axisrot_paper_line_points_unit(double (*out)[3], const double (*in)[3], size_t n, double a,
	double b, double c, double u, double v, double w, double theta);
void axisrot_paper_line_points_unitf(float (*out)[3], const float (*in)[3], size_t n, float a,
	float b, float c, float u, float v, float w, float theta);
void axisrot_paper_line_points_unitl(long double (*out)[3], const long double (*in)[3], size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
int axisrot_paper_line_points_soa(double *x, double *y, double *z, size_t n, double a, double b,
	double c, double u, double v, double w, double theta);
int axisrot_paper_line_points_soaf(float *x, float *y, float *z, size_t n, float a, float b,
	float c, float u, float v, float w, float theta);
int axisrot_paper_line_points_soal(long double *x, long double *y, long double *z, size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
void axisrot_paper_line_points_soa_unit(double *x, double *y, double *z, size_t n, double a,
	double b, double c, double u, double v, double w, double theta);
void axisrot_paper_line_points_soa_unitf(float *x, float *y, float *z, size_t n, float a,
	float b, float c, float u, float v, float w, float theta);
void axisrot_paper_line_points_soa_unitl(long double *x, long double *y, long double *z, size_t n,
	long double a, long double b, long double c, long double u, long double v, long double w,
	long double theta);
void axisrot_paper_rx(double m[4][4], double alpha);
void axisrot_paper_rxf(float m[4][4], float alpha);
void axisrot_paper_rxl(long double m[4][4], long double alpha);
void axisrot_paper_ry(double m[4][4], double beta);
void axisrot_paper_ryf(float m[4][4], float beta);
void axisrot_paper_ryl(long double m[4][4], long double beta);
void axisrot_paper_rz(double m[4][4], double gamma);
void axisrot_paper_rzf(float m[4][4], float gamma);
void axisrot_paper_rzl(long double m[4][4], long double gamma);
void axisrot_paper_xyz(double m[4][4], double alpha, double beta, double gamma);
void axisrot_paper_xyzf(float m[4][4], float alpha, float beta, float gamma);
void axisrot_paper_xyzl(long double m[4][4], long double alpha, long double beta,
	long double gamma);
void axisrot_paper_zyx(double m[4][4], double alpha, double beta, double gamma);
void axisrot_paper_zyxf(float m[4][4], float alpha, float beta, float gamma);
void axisrot_paper_zyxl(long double m[4][4], long double alpha, long double beta,
	long double gamma);

#ifdef __cplusplus
}
#endif

#endif
