/* SPDX-License-Identifier: MIT */
/* t-degrees -- the functions whose angles are in degrees (axisrot_*_deg):
   against the MPFR reference in degrees at random angles of every
   magnitude, exact at every multiple of 90 degrees, correctly rounded at
   30, 45 and 60; both styles, all three precisions.
   AXISROT_SEED=N AXISROT_ITERATION=I replays one sample. */
#include <string.h>

#define BODY "degrees-body.h"
#define SAMPLE degrees_sample
#define SUITE "degrees"
#define SAMPLES 1500
#include "random-suite.h"
