/* SPDX-License-Identifier: MIT */
/* t-line -- rotation about a line (article section 6): agreement with the
   MPFR reference, normwise and componentwise, and the article's geometric
   facts, on seeded random inputs, for every line function (the batch
   functions included), both styles, all three precisions.
   AXISROT_SEED=N AXISROT_ITERATION=I replays one sample. */
#define BODY "line-body.h"
#define SAMPLE line_sample
#define SUITE "line"
#define SAMPLES 1500
#include "random-suite.h"
