/* SPDX-License-Identifier: MIT */
/* t-jacobian -- the derivatives (axisrot_line_point_jacobian,
   axisrot_axis_point_jacobian, axisrot_line_matrix_dtheta): against
   forward-mode dual numbers in MPFR over the article's seven steps, on
   seeded random inputs, both styles, all three precisions.
   AXISROT_SEED=N AXISROT_ITERATION=I replays one sample. */
#define BODY "jacobian-body.h"
#define SAMPLE jacobian_sample
#define SUITE "jacobian"
#define SAMPLES 1000
#include "random-suite.h"
