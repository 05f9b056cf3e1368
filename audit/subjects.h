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

typedef enum { OUT_MATRIX4, OUT_MATRIX3, OUT_POINT } out_kind_t;

typedef struct {
	const char *name;      /* "line_matrix", "peer: Rodrigues (GLM, Eigen)" */
	const char *style;     /* "accurate", "paper", "peer" */
	int prec;              /* 0 double, 1 float, 2 long double */
	out_kind_t kind;
	int unit;              /* takes a unit direction */
	int line;              /* about a line (a, b, c), not the origin */
	/* out: 16 (matrices, row-major 4x4; 3x3 padded) or 3 values; the
	   inputs as the subject saw them go to seen (rounded, normalized).
	   Returns 0, a status, or -1 when the type cannot hold the input */
	int (*run)(long double out[16], const sample_t *in, sample_t *seen);
	int degrees;           /* theta in degrees (the sample's, converted) */
} subject_t;

extern const subject_t subjects[];
extern const int nsubjects;

#endif
