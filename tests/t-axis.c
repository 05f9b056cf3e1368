/* SPDX-License-Identifier: MIT */
/* t-axis -- rotation about an axis through the origin (article section
   5): agreement with the MPFR reference, normwise and componentwise, and
   the article's geometric facts, on seeded random inputs, for every axis
   function, both styles, all three precisions.
   AXISROT_SEED=N AXISROT_ITERATION=I replays one sample. */
#define BODY "axis-body.h"
#define SAMPLE axis_sample
#define SUITE "axis"
#define SAMPLES 1500
#include "random-suite.h"
