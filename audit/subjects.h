/* SPDX-License-Identifier: MIT */
/* subjects.h -- what the audit measures: every matrix and point function
   of axisrot in each precision and style, and the peers users would pick
   instead, behind one calling convention.  Inputs arrive in long double;
   each subject rounds them to its type, normalizes the direction in its
   type for the unit forms, and returns its outputs in long double. */
#ifndef AXISROT_AUDIT_SUBJECTS_H
#define AXISROT_AUDIT_SUBJECTS_H

typedef struct {
	long double a, b, c, u, v, w, x, y, z, theta;
} sample_t;

/* the derivatives: a point and its Jacobian about a line (J[3][10], q = x,
   y, z, a, b, c, u, v, w, theta) or an axis (J[3][7], q = x, y, z, u, v, w,
   theta), and dM/dtheta of the 4x4 matrix about a line */
typedef enum { OUT_MATRIX4, OUT_MATRIX3, OUT_POINT, OUT_JACOBIAN, OUT_DTHETA } out_kind_t;

/* the most outputs of a subject: p and a 3x10 Jacobian */
#define SUBJECT_OUT 33

typedef struct {
	const char *name;      /* "line_matrix", "peer: Rodrigues (GLM, Eigen)" */
	const char *style;     /* "accurate", "paper", "peer" */
	int prec;              /* 0 double, 1 float, 2 long double */
	out_kind_t kind;
	int unit;              /* takes a unit direction */
	int line;              /* about a line (a, b, c), not the origin */
	/* out: 16 (matrices, row-major 4x4; 3x3 padded), 3 values (points)
	   or 3 + 3 n (a point, then its Jacobian row by row); the
	   inputs as the subject saw them go to seen (rounded, normalized).
	   Returns 0, a status, or -1 when the type cannot hold the input */
	int (*run)(long double out[SUBJECT_OUT], const sample_t *in, sample_t *seen);
	int degrees;           /* theta in degrees (the sample's, converted) */
} subject_t;

extern const subject_t subjects[];
extern const int nsubjects;

#endif
