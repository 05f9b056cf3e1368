/* SPDX-License-Identifier: MIT */
/* api-table.h -- the random suites' tables of functions, built from the
   catalog (tests/catalog.h): a suite defines API_FIELD_<SIG>(name, style, f)
   for each signature, as "[style].name = f," for the functions it tests
   (the field named after the function) and as nothing for the others; then

	static const api_t apis[API_NSTYLES] = {API_STYLES, AXISROT_CATALOG(API_ENTRY)};

   fills apis[0] with the accurate style, apis[1] with the paper style and
   apis[2] with the fast style.
   A new signature is a compile error until every suite says what it does
   with it. */
#ifndef AXISROT_API_TABLE_H
#define AXISROT_API_TABLE_H

#include "catalog.h"

#define API_STYLE_accurate 0
#define API_STYLE_paper 1
#define API_STYLE_fast 2
#define API_NSTYLES 3
#define API_STYLES [0].style = "accurate", [1].style = "paper", [2].style = "fast"
/* the paper style alone has a range (L = u^2 + v^2 + w^2 must not over-
   or underflow) */
#define API_HAS_RANGE(api) (strcmp((api)->style, "paper") == 0)
#define API_ENTRY(name, style, sym, sig, ret, form) API_FIELD_##sig(name, API_STYLE_##style, SFX(sym))
#define API_TAKE(name, style, f) [style].name = f,
#define API_SKIP(name, style, f)

#endif
