/* SPDX-License-Identifier: MIT */
/* axisrot_strerror -- the text of a status */
#include "axisrot.h"

const char *axisrot_strerror(int status)
{
	switch (status) {
	case AXISROT_OK: return "success";
	case AXISROT_EZERO: return "the direction is zero (or P1 = P2)";
	case AXISROT_EINVAL: return "an input is NaN or infinite";
	case AXISROT_ERANGE: return "a result is out of the floating-point range";
	case AXISROT_EPARALLEL: return "the direction is parallel to the z axis (u = v = 0)";
	default: return "unknown status";
	}
}
