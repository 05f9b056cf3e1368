/* SPDX-License-Identifier: MIT */
/* t-elementary -- R_x, R_y, R_z, the composed rotations (article section
   3) and the step matrices (sections 2 and 4): agreement with the MPFR
   reference and the article's facts, on seeded random angles and
   directions, both styles, all three precisions.
   AXISROT_SEED=N AXISROT_ITERATION=I replays one sample. */
#define BODY "elementary-body.h"
#define SAMPLE elementary_sample
#define SUITE "elementary"
#define SAMPLES 1500
#include "random-suite.h"
