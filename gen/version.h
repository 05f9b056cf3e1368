/* SPDX-License-Identifier: MIT */
/* version -- the version of axisrot, in one place (axisrot-gen --version,
   the header's AXISROT_VERSION, axisrot.pc) */
#ifndef AXISROT_GEN_VERSION_H
#define AXISROT_GEN_VERSION_H

#define AXISROT_VERSION_STRING "0.1.0"

#endif
