#!/bin/sh
# SPDX-License-Identifier: MIT
# t-bounds -- axisrot-gen bounds: docs/bounds.tsv is the code's (every
# row's fingerprint, every bounded function in it); a few rows computed
# again give the same numbers (a fast derivative's among them, its
# double-word part as the code has it); the bounds the analysis must
# find exactly (an elementary rotation's entries are libm's sin and cos:
# their error and no more: with exact ones, 0 but for the analysis's own
# rounding, below 1e-12 ulp); a stale row and bad options are reported.
# Usage: tests/t-bounds.sh GENERATOR
gen=$1
dir=build/t-bounds
rm -rf "$dir"
mkdir -p "$dir"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-bounds: FAIL: $*"; fail=$((fail + 1)); }
table=docs/bounds.tsv

"$gen" bounds --check $table gen/murray.txt > "$dir/check.log" 2>&1 && ok || { bad "--check $table"; cat "$dir/check.log"; }

# the same numbers again (the fingerprints hold the inputs, not the results)
"$gen" bounds --format tsv --only rx,axis_matrix --type double,float -o "$dir/again.tsv" gen/murray.txt \
	&& grep -v '^#' "$dir/again.tsv" | while IFS= read -r line; do
		grep -qxF "$line" $table || { echo "t-bounds: not in $table: $line"; exit 1; }
	done && ok || bad "rx and axis_matrix computed again differ from $table"

# a fast derivative, as the code has it: dM/dtheta's entries in
# double-word from libm's sin and cos, the same row again; modelled as
# plain arithmetic, its bound was 42 ulps, in double-word below 20
"$gen" bounds --format tsv --only line_matrix_dtheta --type double --style fast -o "$dir/dtheta.tsv" gen/murray.txt \
	&& line=$(grep -v '^#' "$dir/dtheta.tsv") && grep -qxF "$line" $table \
	&& echo "$line" | awk -F'\t' '{ exit !($5 > 3.25 && $5 < 20) }' \
	&& ok || bad "line_matrix_dtheta (fast, double) computed again: $(grep -v '^#' "$dir/dtheta.tsv"), not as in $table or not in (3.25, 20)"

# rx: cos and sin from libm, negated: the bound is libm's error exactly,
# in ulps of a value below 1 (a sine or cosine is 1 only at cos 0, where
# libm is exact), half as many ulps of 1 (shown rounded up to 4 digits,
# so at most 1 in the 4th digit above it); in float, computed in double
# and rounded once, a quarter of an ulp of the scale: an entry of a
# rotation is at most 1, so below 1 it rounds within half an ulp of
# [1/2, 1), and at 1 it stays.  The fast style's in double are its own
# helper's (gen/fast-trig.c), within 0.8902 ulp of 1 where it computes them
# (by fma) and libm's beyond: the larger of the two, 0.8902 half-ulps of 1
# here, and libm's 2 below
"$gen" bounds --format tsv --only rx --style paper,fast --libm-ulps 3,0.75,2.5 gen/murray.txt > "$dir/rx.tsv"
"$gen" bounds --format tsv --only rx --style fast --type double --libm-ulps 3,2,2.5 gen/murray.txt | grep -v '^#' >> "$dir/rx.tsv"
want='double paper 0.375
float paper 1.5
long-double paper 1.25
double fast 0.4451
float fast 0.25
long-double fast 1.25
double fast 1'
got=$(grep -v '^#' "$dir/rx.tsv" | awk -F'\t' '{ print $2, $3, $5 }')
{ echo "$want"; echo "$got"; } | awk 'NR <= 7 { w[NR] = $3; k[NR] = $1 " " $2; next }
	{ i = NR - 7; if ($1 " " $2 != k[i] || !($3 >= w[i] && $3 <= w[i] * 1.0011)) bad = 1 }
	END { exit bad || NR != 14 }' && ok || bad "rx's bounds with --libm-ulps 3,0.75,2.5 (and 3,2,2.5): $got"
"$gen" bounds --format tsv --only rx --style paper --type double --libm-ulps 1,0,2 gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($5 < 1e-12) }' && ok || bad "rx with exact sin and cos is not bounded by 0 (to the analysis's own rounding)"

# T_xz and T_z: u/r, v/r, w/l and r/l in double-word in double and long
# double, r and l double-word square roots of sums of exact squares (T_z's
# r can be 0: its error relative to the exact one), each rounded once: a
# quarter of an ulp of 1 (an entry below 1 rounds within half an ulp of
# [1/2, 1)), whatever --hypot-ulps says (they call none).  Float's are
# computed in double with libm's hypot, the double's: 1e8 ulps of it are
# 0.19 ulp of float's 1, above the quarter (T_z's two hypots more)
"$gen" bounds --format tsv --only t_xz,t_z --hypot-ulps 1,1e8,0 gen/murray.txt > "$dir/steps.tsv"
got=$(grep -v '^#' "$dir/steps.tsv" | awk -F'\t' '{ print $1 "/" $2, $5 }' | tr '\n' ' ')
echo "$got" | awk '{ for (i = 1; i < NF; i += 2) { quarter = $(i + 1) >= 0.25 && $(i + 1) <= 0.2501; more = $(i + 1) > 0.4 && $(i + 1) < 0.5
		if ($i ~ /float$/ ? !more : !quarter) bad = 1 }
	exit bad || NF != 12 }' \
	&& ok || bad "T_xz's and T_z's bounds with --hypot-ulps 1,1e8,0: $got (want 0.25, 0.4 to 0.5 in float)"

# a bound that depends on the rounding: axis_matrix in double (paper,
# fast) is above 1 ulp and below 20 (the measured maximum is 2.26 in docs/accuracy.md)
awk -F'\t' '$1 == "axis_matrix" && $2 == "double" && $3 != "accurate" && ($5 <= 1 || $5 >= 20) { exit 1 }' $table \
	&& ok || bad "axis_matrix's double bounds out of [1, 20]"

# a stale row: file:line, exit 1
awk -F'\t' 'BEGIN { OFS = "\t" } !/^#/ && !done { $9 = "0000000000000000"; done = 1 } { print }' $table > "$dir/stale.tsv"
"$gen" bounds --check "$dir/stale.tsv" gen/murray.txt > "$dir/stale.log" 2>&1
rc=$?
{ [ $rc = 1 ] && grep -q "^$dir/stale.tsv:3: .*stale" "$dir/stale.log"; } && ok || bad "a stale row: exit $rc, $(head -2 "$dir/stale.log")"
# a missing row
grep -v '^rx	double	paper' $table > "$dir/missing.tsv"
"$gen" bounds --check "$dir/missing.tsv" gen/murray.txt > "$dir/missing.log" 2>&1
rc=$?
{ [ $rc = 1 ] && grep -q "rx double paper: bounded, but not in the table" "$dir/missing.log"; } && ok \
	|| bad "a missing row: exit $rc, $(head -2 "$dir/missing.log")"

# a point's last rounding counted in ulps of the point itself: the
# accurate style in float (computed in double) is within half an ulp and
# a little, where in ulps of the positions alone it was 3
"$gen" bounds --format tsv --only axis_point --type float --style accurate gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($5 >= 0.5 && $5 <= 0.52) }' && ok \
	|| bad "axis_point's float accurate bound out of [0.5, 0.52]"

# a unit form: against the rotation about its direction normalized, for
# |L - 1| <= delta; the code corrects for L to second order, so with
# delta = 2^-10 what it cannot correct, K (L - 1)^3 with |K| <= 2, is
# about 2^-29, 2^23 ulps of double, and the bound is that or a little
# more; the paper style's unit forms, which do not correct, are bounded
# against their own formula: their rounding, about the same at 2^-10
"$gen" bounds --format tsv --only axis_matrix_unit --type double --style fast --unit-tolerance 0x1p-10 gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($5 >= 2 ^ 23 && $5 <= 2 ^ 23 * 1.25) }' && ok \
	|| bad "axis_matrix_unit's bound with |L - 1| <= 2^-10 is not about 2^23 ulps"
"$gen" bounds --format tsv --only axis_matrix_unit --type float --style fast gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($4 == "unit" && $5 >= 0.25 && $5 <= 0.26) }' && ok \
	|| bad "axis_matrix_unit's float fast bound out of [0.25, 0.26]"

# the accurate style in double and long double (double-word, its own sin
# and cos proved): every rotation about a line or an axis within [0.25,
# 0.52] in the table (the goal: half an ulp and 0.02), in radians and in
# degrees, the 3x3 matrices within 0.26 (a quarter of an ulp, their last
# rounding, and a little)
awk -F'\t' '!/^#/ && $3 == "accurate" && $2 != "float" && $1 ~ /^(line|axis|two_point)/ && $1 !~ /_deg$|_points|_jacobian$|_dtheta$/ { n++; if ($5 < 0.25 || $5 > 0.52) bad = 1 }
	END { exit bad || n != 18 }' $table && ok || bad "an accurate double or long double bound out of [0.25, 0.52], or not 18 rows (9 functions, 2 types)"
# the derivatives too, in the units of their columns (the Jacobian about
# a line, whose box costs ten times a point's, after 12000 boxes)
awk -F'\t' '!/^#/ && $3 == "accurate" && $2 != "float" && $1 ~ /_jacobian$|_dtheta$/ { n++; if ($5 < 0.25 || $5 > 0.52) bad = 1 }
	END { exit bad || n != 6 }' $table && ok || bad "an accurate double or long double derivative's bound out of [0.25, 0.52], or not 6 rows"
awk -F'\t' '!/^#/ && $3 == "accurate" && $2 != "float" && $1 ~ /^(line|axis)_.*_deg$/ { n++; if ($5 < 0.25 || $5 > 0.52) bad = 1 }
	END { exit bad || n != 16 }' $table && ok || bad "an accurate double or long double bound in degrees out of [0.25, 0.52], or not 16 rows (8 functions, 2 types)"

# the accurate style's batches in double and long double: R - I once,
# each point in double-word and rounded once, as the point functions: half
# an ulp and a few hundredths (8 rows), far within the fast style's, which
# applies R - I rounded in plain arithmetic
awk -F'\t' '!/^#/ && $1 ~ /_points/ && $2 != "float" { b[$1 " " $2 " " $3] = $5 }
	END { for (k in b) if (k ~ / accurate$/) { n++; f = k; sub(/ accurate$/, " fast", f)
		if (!(f in b) || b[k] < 0.5 || b[k] > 0.52 || 10 * b[k] >= b[f]) bad = 1 }
	      exit bad || n != 8 }' $table && ok \
	|| bad "an accurate batch in double or long double out of [0.5, 0.52], not a tenth of the fast style's, or not 8 rows"

# degrees: rx_deg's entries are the double-word sind and cosd rounded
# once: half an ulp of a value below 1, a quarter of 1, and what the
# double-word leaves (2^-64 of 1: below 0.001 ulp); but in the fast style
# in double, its own helper's (gen/fast-trig.c), within the bound its
# comment states in units of 2^-53 (half as many ulps of 1; to the
# comment's three digits); the fast
# style's rotations are bounded too (sin and 1 - cos from its helper's of
# half the angle)
helper=$("$gen" c --only rx_deg --style fast --type double gen/murray.txt \
	| sed -n '/^   [0-9.]* ulp of 1, 2^-53 each): beyond 2^25/s/^   \([0-9.]*\) ulp.*/\1/p')
awk -F'\t' -v helper="$helper" '!/^#/ && $1 == "rx_deg" { n++
		if ($2 == "double" && $3 == "fast") { d = $5 - helper / 2; if (!(helper > 0.5 && d * d <= (helper / 200) ^ 2)) bad = 1 }
		else if ($5 < 0.25 || $5 > 0.251) bad = 1 }
	END { exit bad || n != 6 }' $table && ok \
	|| bad "rx_deg's bounds not a quarter of an ulp (the fast style's in double not half its helper's ${helper:-none}), or not 6 rows"
awk -F'\t' '!/^#/ && $3 == "fast" && $2 == "double" && $1 ~ /^(line|axis)_.*_deg$/ { n++; if ($5 < 1 || $5 > 1000) bad = 1 }
	END { exit bad || n != 8 }' $table && ok || bad "a fast double bound in degrees out of [1, 1000], or not 8 rows"
"$gen" bounds --format tsv --only axis_matrix --type double --style accurate gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($5 >= 0.25 && $5 <= 0.26) }' && ok \
	|| bad "axis_matrix's double accurate bound out of [0.25, 0.26]"
"$gen" bounds --format tsv --only axis_matrix_unit --type double --style paper --boxes 100 --unit-tolerance 0x1p-10 \
	gen/murray.txt | grep -v '^#' | awk -F'\t' '{ exit !($4 == "unit" && $5 >= 2 && $5 <= 4) }' && ok \
	|| bad "the paper style's axis_matrix_unit, with |L - 1| <= 2^-10, not bounded in [2, 4] ulps against its formula"

# the line through two points: its direction P2 - P1 is rounded once
# more than a direction given, so its bound is above line_matrix's (the
# same budget of boxes, small to be quick)
"$gen" bounds --format tsv --only two_point_matrix,line_matrix --type double --style paper --boxes 300 gen/murray.txt \
	| awk -F'\t' '!/^#/ { b[$1] = $5 } END { exit !(b["two_point_matrix"] > b["line_matrix"] * 1.05 && b["line_matrix"] > 0) }' \
	&& ok || bad "two_point_matrix's bound not above line_matrix's"

# usage errors: one line, exit 2
for args in "--unit-tolerance 0" "--unit-tolerance 0.5" "--unit-tolerance x" "--format pdf" "--libm-ulps 1,2" "--libm-ulps 1,-1,2" "--hypot-ulps 1,2" "--boxes 0" "--only no_such" "--type half" "--style nice" "--bogus"; do
	"$gen" bounds $args gen/murray.txt > /dev/null 2> "$dir/usage.log"
	rc=$?
	{ [ $rc = 2 ] && [ "$(wc -l < "$dir/usage.log")" -le 3 ]; } && ok || bad "bounds $args: exit $rc: $(head -1 "$dir/usage.log")"
done
# the tests' sampled thresholds (tests/bounds.h, "norm" and, at the
# corpus's inputs, "norm-searched") are never above the proved bound of the
# same function: the suites fail before the proof (but for the paper
# style's unit forms: their "norm" is against the rotation, their bound
# against their own formula, which t-fpcore holds them to)
awk -F'\t' 'FNR == NR { if (!/^#/ && !($3 == "paper" && $4 == "unit")) { t = $2; sub(/-/, " ", t); p[$1 "|" t "|" $3] = $5 }; next }
	match($0, /^\{"[^"]*", "[^"]*", "[^"]*", "norm(-searched)?", [0-9.e+-]+\}/) {
		split($0, f, "\""); v = $0; sub(/.*"norm(-searched)?", /, "", v); sub(/\}.*/, "", v)
		k = f[6] "|" f[2] "|" f[4]
		if ((k in p) && v + 0 > p[k] + 0) { print "tests/bounds.h: " k ": " v " > proved " p[k]; bad = 1 }
	} END { exit bad }' $table tests/bounds.h > "$dir/thresholds.log" \
	&& ok || bad "a sampled threshold above its proved bound: $(head -2 "$dir/thresholds.log")"

# Gappa: the scripts of rx, a stated bound it proves and one it cannot
mkdir -p "$dir/gappa"
printf '# function\ttype\tstyle\tcertified\nrx\tdouble\tpaper\t0.501\n' > "$dir/rx-ok.tsv"
printf '# function\ttype\tstyle\tcertified\nrx\tdouble\tpaper\t0.4\n' > "$dir/rx-tight.tsv"
"$gen" gappa --only rx --type double --style paper --certified "$dir/rx-ok.tsv" -o "$dir/gappa" gen/murray.txt \
	&& [ "$(ls "$dir/gappa" | wc -l)" = 4 ] && ok || bad "rx's Gappa scripts: $(ls "$dir/gappa" | tr '\n' ' ')"
grep -q "^  r[0-9]* - x[0-9]* in \[-" "$dir/gappa/rx-double-paper-m11.g" && grep -q "r[0-9]* - x[0-9]* in \[-1b-53, 1b-53\]" "$dir/gappa/rx-double-paper-m11.g" \
	&& ok || bad "rx's script states no bound, or not libm's error: $(grep -n ' in ' "$dir/gappa/rx-double-paper-m11.g" | head -3)"
if command -v gappa > /dev/null 2>&1; then
	build-aux/gappa-run.sh "$dir/gappa" > "$dir/gappa.log" 2>&1 && ok || bad "rx's certified bound not proved: $(tail -2 "$dir/gappa.log")"
	rm -f "$dir/gappa"/*
	"$gen" gappa --only rx --type double --style paper --certified "$dir/rx-tight.tsv" -o "$dir/gappa" gen/murray.txt
	build-aux/gappa-run.sh "$dir/gappa" > "$dir/gappa.log" 2>&1
	rc=$?
	{ [ $rc = 1 ] && grep -q "rx-double-paper-m11.g:1: not proved" "$dir/gappa.log"; } && ok \
		|| bad "a bound below Gappa's proved: exit $rc, $(tail -2 "$dir/gappa.log")"
	# a Gappa that fails every stated goal: gappa-run.sh opens each, and
	# holds Gappa's own enclosure to the bound stated
	mkdir -p "$dir/fake-bin"
	real=$(command -v gappa)
	printf '#!/bin/sh\nfor a; do last=$a; done\ncase $last in *.open.g) exec %s "$@";; esac\necho "Error: some properties were not satisfied:"; exit 1\n' "$real" > "$dir/fake-bin/gappa"
	chmod +x "$dir/fake-bin/gappa"
	for t in ok tight; do
		rm -f "$dir/gappa"/*
		"$gen" gappa --only rx --type double --style paper --certified "$dir/rx-$t.tsv" -o "$dir/gappa" gen/murray.txt
		PATH="$dir/fake-bin:$PATH" build-aux/gappa-run.sh "$dir/gappa" > "$dir/gappa-$t.log" 2>&1
		echo $? > "$dir/gappa-$t.rc"
	done
	{ [ "$(cat "$dir/gappa-ok.rc")" = 0 ] && grep -q "4 of them with the goal left open" "$dir/gappa-ok.log"; } && ok \
		|| bad "a stated goal Gappa fails, its open enclosure within: exit $(cat "$dir/gappa-ok.rc"), $(tail -2 "$dir/gappa-ok.log")"
	{ [ "$(cat "$dir/gappa-tight.rc")" = 1 ] && grep -q "rx-double-paper-m11.g:1: not proved: stated: .*open (the last of four settings): Results:" "$dir/gappa-tight.log"; } && ok \
		|| bad "a stated goal Gappa fails, its open enclosure beyond: exit $(cat "$dir/gappa-tight.rc"), $(tail -2 "$dir/gappa-tight.log")"
else
	bad "gappa is not installed (apt-get install gappa)"
fi
# the faces: dM/dtheta's code is symmetric in the direction, its outputs
# odd, and has three faces as the matrix's has; --derivative-types keeps
# the derivatives' of the types it names, and every other function's
rm -rf "$dir/faces" && mkdir -p "$dir/faces"
"$gen" gappa --only line_matrix_dtheta,line_matrix --type double,float --style fast --derivative-types double \
	-o "$dir/faces" gen/murray.txt
{ [ "$(ls "$dir/faces" | grep -c '^line_matrix_dtheta-double-fast-m[0-3][0-3]-[uvw]\.g$')" = 36 ] \
  && [ "$(ls "$dir/faces" | grep -c '^line_matrix_dtheta-')" = 36 ] \
  && [ "$(ls "$dir/faces" | grep -c '^line_matrix-float-fast-m[0-3][0-3]-[uvw]\.g$')" = 36 ]; } && ok \
	|| bad "dM/dtheta's and the matrix's faces, or --derivative-types: $(ls "$dir/faces" | sed 's/-m.*//' | sort | uniq -c | tr '\n' ' ')"
# T_xz reads u and v, and w only through its scale: two faces, u and v;
# in double-word, its quotients' own errors stated, and its r, the square
# root of u^2 + v^2, within its error relative to the exact one (tighter
# than its error from the argument's magnitudes), as T_z's r, which can be
# 0; no hint takes them apart; in float, computed in double, libm's hypot
# within its error, relative
rm -f "$dir/faces"/*
"$gen" gappa --only t_xz,t_z --type double,float -o "$dir/faces" gen/murray.txt
sq='in \[-[0-9]*b-1[0-9][0-9], [0-9]*b-1[0-9][0-9]\]   # the square root of a sum of exact squares$'
{ [ "$(ls "$dir/faces" | grep -c '^t_xz-double-accurate-m[01][01]-[uv]\.g$')" = 8 ] && [ "$(ls "$dir/faces" | grep -c '^t_xz-double')" = 8 ] \
  && ! grep -q 'p_w\|hypot' "$dir/faces/t_xz-double-accurate-m01-u.g" \
  && grep -q "^  /\\\\ r12 -/ x12 $sq" "$dir/faces/t_xz-double-accurate-m01-u.g" \
  && grep -q '^  /\\ d14 - (r8 / r12) in' "$dir/faces/t_xz-double-accurate-m01-u.g" \
  && ! grep -q 'hypot\|^r12 - x12 ->' "$dir/faces/t_xz-double-accurate-m01-u.g" \
  && ! grep -q 'hypot\|^r14 - x14 ->' "$dir/faces/t_z-double-accurate-m20-w.g" \
  && grep -q "^  /\\\\ r14 -/ x14 $sq" "$dir/faces/t_z-double-accurate-m20-w.g" \
  && grep -q '^  /\\ r[0-9]* -/ y[0-9]* in \[-1b-52, 1b-52\]   # hypot$' "$dir/faces/t_z-float-accurate-m20-w.g"; } && ok \
	|| bad "T_xz's faces or square root, or T_z's: $(ls "$dir/faces" | tr '\n' ' ')"

# degrees: rx_deg's script takes its cosine as the double-word cosd
# rounded once (half an ulp of 1, 2^-54, and 2^-64 at most more), the
# fast axis_matrix_deg's its 1 - cos as sinvers_deg's (a few ulps of 1)
rm -rf "$dir/deg" && mkdir -p "$dir/deg"
"$gen" gappa --only rx_deg,axis_matrix_deg --type double --style accurate,fast -o "$dir/deg" gen/murray.txt
printf '%s\n' '/# (cosd|vers_deg)$/ { b = $0; sub(/.* - x[0-9]* in \[-/, "", b); sub(/,.*/, "", b); v = value(b); found = 1 }' \
	'END { exit !(found && v >= lo && v <= hi) }' > "$dir/deg.awk"
{ awk -v lo="$(awk 'BEGIN { print 2 ^ -54 }')" -v hi="$(awk 'BEGIN { print 2 ^ -54 + 2 ^ -64 }')" \
	-f build-aux/gappa-number.awk -f "$dir/deg.awk" "$dir/deg/rx_deg-double-accurate-m11.g" \
	&& awk -v lo="$(awk 'BEGIN { print 2 ^ -53 }')" -v hi="$(awk 'BEGIN { print 2 ^ -50 }')" \
	-f build-aux/gappa-number.awk -f "$dir/deg.awk" "$dir/deg/axis_matrix_deg-double-fast-m00-u.g"; } && ok \
	|| bad "the degrees' scripts: their helpers' error not stated, or not theirs: $(grep -h '# cosd\|# vers_deg' "$dir/deg"/rx_deg-double-accurate-m11.g "$dir/deg"/axis_matrix_deg-double-fast-m00-u.g)"

# the line through two points: its scripts state the direction, the two
# points' exact difference, on the face (the code rounds it once), the
# second point in nothing else, the direction's pieces half as many; the
# rotation block's goals with no last rounding apart (it is the
# direction's), the translation column's with one
rm -rf "$dir/tp" && mkdir -p "$dir/tp"
"$gen" gappa --only two_point_matrix --type double --style fast -o "$dir/tp" gen/murray.txt
s=$dir/tp/two_point_matrix-double-fast-m01-u.g
{ grep -q '^r[0-9]* = rnd(p_d - p_a);$' "$s" && grep -Eq '^  (/\\ )?x[0-9]* in \[1, 2\]$' "$s" \
	&& ! grep -q 'p_[def] in' "$s" && grep -q '^\$ x[0-9]* in 2, x[0-9]* in 4, x[0-9]* in 4;$' "$s" \
	&& ! grep -q '^# goal: before' "$s" && grep -q '^# goal: before' "$dir/tp/two_point_matrix-double-fast-m03-u.g" \
	&& [ "$(ls "$dir/tp" | wc -l)" = 36 ]; } && ok \
	|| bad "the two-point matrix's scripts: the direction not the points' difference on the face, or the goals or pieces not as stated: $(grep -n 'p_d\|in \[1, 2\]\|^\$' "$s")"

# a point's script: the goal before the last rounding (the root's own
# operation exact, or in float no cast), marked for gappa-table.awk, and
# the bound it states what is left of the certified one after that
# rounding: 0.8 ulps less max(1/2, min(b, 1)) is 0.3
rm -rf "$dir/pt" && mkdir -p "$dir/pt"
printf '# function\ttype\tstyle\tcertified\naxis_point\tdouble\tpaper\t0.8\naxis_point\tfloat\taccurate\t0.8\n' > "$dir/pt.tsv"
"$gen" gappa --only axis_point --type double --style paper --certified "$dir/pt.tsv" -o "$dir/pt" gen/murray.txt
"$gen" gappa --only axis_point --type float --style accurate --certified "$dir/pt.tsv" -o "$dir/pt" gen/murray.txt
s=$dir/pt/axis_point-double-paper-p0-u.g
printf '%s\n' '/^  y[0-9]* - x[0-9]* in \[-/ { b = $0; sub(/.*, /, "", b); sub(/\]/, "", b); v = value(b); found = 1 }' \
	'END { exit !(found && v >= want * 0.999 && v <= want * 1.001) }' > "$dir/goal.awk"
{ grep -q '^# goal: before the last rounding' "$s" && grep -q '^y[0-9]* = r[0-9]* [-+*/] r[0-9]*;$' "$s" \
	&& awk -v want="$(awk 'BEGIN { print 0.3 * 2 ^ -52 }')" -f build-aux/gappa-number.awk -f "$dir/goal.awk" "$s"; } && ok \
	|| bad "axis_point's double paper script: its goal not before the last rounding, or not 0.3 ulp: $(grep -n ' in \[' "$s" | tail -1)"
f=$dir/pt/axis_point-float-accurate-p0-u.g
{ grep -q '^# goal: before the last rounding' "$f" && ! grep -q '@out' "$f" && grep -q '^  r[0-9]* - x[0-9]* in \[-' "$f"; } && ok \
	|| bad "axis_point's float accurate script: a goal after the cast to float"
# gappa-table.awk: an enclosure of 0.25 ulp, 20% over, is 0.3 (0.301 as
# it rounds up); with the last rounding apart, 0.8 (0.801)
printf 'Results:\n  y9 - x9 in [-1b-54, 1b-54]\n' > "$s.out"
cp "$s.out" "$dir/pt/rx-double-paper-m00.g.out"
printf '# no marker\n' > "$dir/pt/rx-double-paper-m00.g"
got=$(awk -f build-aux/gappa-number.awk -f build-aux/gappa-table.awk -v banner=t "$s.out" "$dir/pt/rx-double-paper-m00.g.out" \
	| awk -F'\t' '!/^#/ { printf "%s %s %s;", $1, $3, $4 }')
[ "$got" = "axis_point paper 0.801;rx paper 0.301;" ] && ok || bad "gappa-table.awk with and without the last rounding apart: $got"

# a unit form: one script an output (no faces), the direction in the cube
# about the unit sphere's shell with |L - 1| <= 2^-20 and 1/|d| stated,
# the exact Kt and St the normalized rotation's (K/L, S/|d|), and what the
# code's polynomials leave out as hints (for the fast style's Kt, K e^3 /
# (1 + e)), each component in 4 pieces but u, which the code is even in,
# in [0, 1 + 2^-21] and 2 pieces; Gappa proves m00 within 15 ulps
# (it finds 12.8), and fails the same script with that hint's residue
# cut to e^2, which is no identity
rm -rf "$dir/unit" "$dir/unit-bad" && mkdir -p "$dir/unit" "$dir/unit-bad"
printf '# function\ttype\tstyle\tcertified\naxis_matrix_unit\tdouble\tfast\t15\n' > "$dir/unit.tsv"
"$gen" gappa --only axis_matrix_unit --type double --style fast --certified "$dir/unit.tsv" -o "$dir/unit" gen/murray.txt
s=$dir/unit/axis_matrix_unit-double-fast-m00.g
{ [ "$(ls "$dir/unit" | wc -l)" = 9 ] && grep -Eq '^  /\\ x[0-9]+ in \[-1b-20, 1b-20\]' "$s" \
	&& grep -Eq '^  p_u in \[0, 2097153b-21\]$' "$s" && grep -Eq '^  /\\ p_v in \[-2097153b-21, 2097153b-21\]$' "$s" \
	&& grep -Eq 'inv_len \* inv_len \* \(1 \+ x[0-9]+\) in \[1, 1\]' "$s" \
	&& grep -Eq '^x[0-9]+ = x[0-9]+ / \(1 \+ x[0-9]+\);$' "$s" && grep -Eq '^z[0-9]+ = x[0-9]+ \+ x[0-9]+;$' "$s" \
	&& grep -Eq '^z[0-9]+ - x[0-9]+ -> x[0-9]+ \* \(x[0-9]+ \* \(x[0-9]+ \* \(x[0-9]+ \* \(1\)\)\)\) / ' "$s" \
	&& grep -q '^\$ p_u in 2, p_v in 4, p_w in 4;$' "$s"; } && ok \
	|| bad "the unit axis matrix's scripts: not one an output, or the shell, the normalized rotation or its hints not as stated: $(grep -n 'inv_len\|^z' "$s" | head -4)"
if command -v gappa > /dev/null 2>&1; then
	sed 's/\* (x\([0-9]*\) \* (x[0-9]* \* (1))))/* (x\1 * (1)))/' "$s" > "$dir/unit-bad/axis_matrix_unit-double-fast-m00.g"
	rm -f "$dir/unit"/*-m[0-2][1-2].g "$dir/unit"/*-m1[0-2].g "$dir/unit"/*-m2[0-2].g
	build-aux/gappa-run.sh "$dir/unit" > "$dir/unit.log" 2>&1 && ok || bad "the unit axis matrix's m00 not proved: $(tail -2 "$dir/unit.log")"
	build-aux/gappa-run.sh "$dir/unit-bad" > "$dir/unit-bad.log" 2>&1
	rc=$?
	{ ! cmp -s "$s" "$dir/unit-bad/axis_matrix_unit-double-fast-m00.g" && [ $rc = 1 ] \
		&& grep -q "m00.g:1: not proved: Warning: .* are not trivially equal" "$dir/unit-bad.log"; } && ok \
		|| bad "a unit script whose hint is not an identity: exit $rc, $(tail -2 "$dir/unit-bad.log")"
fi

# the accurate style in double-word: each exact helper (a two-product of
# plain values: the square of a component) its exact operation, each other
# helper's result a variable within its own error of the exact operation
# on its operands (a few u^2 of them: the sum of two squares of components
# in [-2, 2] within 2^-98), with a hint that takes that error apart; the
# double-word sine within the kernel's proved error (2^-70.7); no pieces;
# the translation column's goal before its last rounding.  Gappa proves
# m01 and m03 within 0.6 ulps, and fails m03 when one helper is taken as
# plain double arithmetic (its own error 2^-50): the proof rests on the
# helpers' accuracy
rm -rf "$dir/dd" "$dir/dd-bad" && mkdir -p "$dir/dd" "$dir/dd-bad"
printf '# function\ttype\tstyle\tcertified\nline_matrix\tdouble\taccurate\t0.6\nline_matrix\tlong-double\taccurate\t0.6\n' > "$dir/dd.tsv"
"$gen" gappa --only line_matrix --type double,long-double --style accurate --certified "$dir/dd.tsv" -o "$dir/dd" gen/murray.txt
s=$dir/dd/line_matrix-double-accurate-m03-u.g
printf '%s\n' '/^  \/\\ r[0-9]+ - \(r[0-9]+ \+ r[0-9]+\) in/ && !sq { b = $0; sub(/.* in \[-/, "", b); sub(/,.*/, "", b); sq = value(b) }' \
	'/# sin$/ { b = $0; sub(/.* - x[0-9]* in \[-/, "", b); sub(/,.*/, "", b); sn = value(b) }' \
	'END { exit !(sq > 2 ^ -110 && sq < 2 ^ -98 && sn > 2 ^ -71 && sn < 2 ^ -70) }' > "$dir/dd.awk"
{ [ "$(ls "$dir/dd" | grep -c '^line_matrix-double-accurate')" = 36 ] && grep -q '^# goal: before the last rounding' "$s" \
	&& grep -Eq '^  d([0-9]+) - x[0-9]+ in \[-' "$s" && ! grep -q '^\$' "$s" \
	&& grep -Eq '^r[0-9]+ = r[0-9]+ \* r[0-9]+;$' "$s" && ! grep -Eq '^  /\\ r[0-9]+ - \(r([0-9]+) \* r\1\) in' "$s" \
	&& grep -Eq '^r([0-9]+) - x([0-9]+) -> \(r[0-9]+ - \(r[0-9]+ \* r[0-9]+\)\) \+ \(\(r[0-9]+ \* r[0-9]+\) - x[0-9]+\);$' "$s" \
	&& grep -q 'float<x86_80, ne>' "$dir/dd/line_matrix-long-double-accurate-m03-u.g" \
	&& awk -f build-aux/gappa-number.awk -f "$dir/dd.awk" "$s"; } && ok \
	|| bad "the double-word line matrix's scripts: its helpers, their errors, hints or goal not as stated: $(grep -n '# sin\|^  d\|^\$' "$s" | head -3)"
if command -v gappa > /dev/null 2>&1; then
	awk '/^  \/\\ r[0-9]+ - \(/ && !done { sub(/ in \[.*/, " in [-1b-50, 1b-50]"); done = 1 } { print }' "$s" > "$dir/dd-bad/line_matrix-double-accurate-m03-u.g"
	find "$dir/dd" -name '*.g' ! -name 'line_matrix-double-accurate-m0[13]-u.g' -exec rm -f {} +
	build-aux/gappa-run.sh "$dir/dd" > "$dir/dd.log" 2>&1 && ok || bad "the double-word line matrix's m01 and m03 not proved: $(tail -2 "$dir/dd.log")"
	build-aux/gappa-run.sh "$dir/dd-bad" > "$dir/dd-bad.log" 2>&1
	rc=$?
	{ ! cmp -s "$s" "$dir/dd-bad/line_matrix-double-accurate-m03-u.g" && [ $rc = 1 ] \
		&& grep -q "m03-u.g:1: not proved" "$dir/dd-bad.log"; } && ok \
		|| bad "a double-word script with a helper as plain arithmetic: exit $rc, $(tail -2 "$dir/dd-bad.log")"
fi

"$gen" gappa --only rx --type float --certified "$dir/rx-ok.tsv" -o "$dir/gappa" gen/murray.txt > "$dir/nocert.log" 2>&1
rc=$?
{ [ $rc = 1 ] && grep -q "^$dir/rx-ok.tsv:0: rx float paper: no certified bound" "$dir/nocert.log"; } && ok \
	|| bad "a function without a certified bound: exit $rc, $(head -2 "$dir/nocert.log")"
for args in "--split 0" "--only no_such -o $dir/gappa" "--bogus -o $dir/gappa" "--type double"; do
	"$gen" gappa $args gen/murray.txt > /dev/null 2> "$dir/usage.log"
	rc=$?
	{ [ $rc = 2 ] && [ "$(wc -l < "$dir/usage.log")" -le 3 ]; } && ok || bad "gappa $args: exit $rc: $(head -1 "$dir/usage.log")"
done
for args in "--libm-ulps 1,1,2" "--only no_such" "--bogus"; do
	"$gen" fpcore $args gen/murray.txt > /dev/null 2> "$dir/usage.log"
	rc=$?
	{ [ $rc = 2 ] && [ "$(wc -l < "$dir/usage.log")" -le 3 ]; } && ok || bad "fpcore $args: exit $rc: $(head -1 "$dir/usage.log")"
done
echo "t-bounds: $pass passed, $fail failed"
[ "$fail" = 0 ]
