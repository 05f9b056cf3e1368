#!/bin/sh
# SPDX-License-Identifier: MIT
# t-gen-cli -- axisrot-gen's commands: a golden entry from `expr`, the
# anchors the generated C cites exist in docs/derivation.md, and bad
# options get a usage message and exit 2.
# Usage: tests/t-gen-cli.sh GENERATOR
gen=$1
data=gen/murray.txt
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-gen-cli: FAIL: $*"; fail=$((fail + 1)); }

# the article's unit-line m14, as the paper style computes it
want='m14 = (a * (v^2 + w^2) - (b * v + c * w) * u) * K + (b * w - c * v) * S'
got=$("$gen" expr --matrix line_matrix_unit --entry 1,4 --format text --style paper $data | tail -n 1)
[ "$got" = "$want" ] && ok || bad "expr unit-line-matrix 1,4: got '$got'"
# the C form: the code's statements for that entry alone (the library may
# share subexpressions with other entries as temporaries)
"$gen" expr --matrix line_matrix_unit --entry 1,4 --format c $data | tail -n 1 \
	| grep -qxF 'm[0][3] = (Kt * (a * sp * (t0 + t1) - u * (v * t2 + w * t3)) + St * (w * t2 - v * t3)) / sp;' \
	&& ok || bad "expr --format c"
"$gen" expr --matrix line_point --entry 2 --format latex $data | grep -q "^y' = " && ok || bad "expr latex point"

# every anchor the generated code cites is in the derivation
for a in $(grep -oh 'derivation.md#[a-z0-9-]*' src/gen-*.c | sort -u | sed 's/.*#//'); do
	grep -q "<a id=\"$a\"></a>" docs/derivation.md && ok || bad "anchor #$a cited in src/ is not in docs/derivation.md"
done

# each command's help begins with that command's own usage
# (the line of the summary that `axisrot-gen --help` prints for it)
for cmd in c verify derive expr header catalog bounds gappa fpcore; do
	first=$("$gen" $cmd --help | head -n 1 | sed 's/^usage: *//')
	want=$("$gen" --help | sed -n "s/^usage: *//; s/^ *//; /^axisrot-gen $cmd /p")
	[ -n "$want" ] && [ "$first" = "$want" ] && ok || bad "'axisrot-gen $cmd --help' begins '$first'"
done
"$gen" expr --help | sed -n 2p | grep -q '^ *\[--style accurate|paper|fast\] \[--type TYPE\] DATA$' \
	&& ok || bad "'axisrot-gen expr --help' lost its usage's second line"

# usage errors
for args in "" "frobnicate" "c --type quad $data" "c --nope $data" "expr --matrix nope --entry 1 $data" \
	    "expr --matrix line_matrix --entry 5,5 $data" "derive --format html $data gen/published.txt" \
	    "verify $data" "c --layout diagonal $data" "c --vectors sideways $data" "c --prefix 9lives $data" \
	    "c --only line_matrix,nope $data" "c --library --prefix gl_ $data" "c --style fancy $data" \
	    "c --form both $data" "c --qualifier" "verify $data gen/published.txt --layout x" \
	    "gappa --derivative-types quad -o /tmp $data" "c --libm-trig $data" "c --style paper --libm-trig $data" \
	    "c --no-fma $data" "c --style paper,accurate --no-fma $data"; do
	"$gen" $args > /dev/null 2> /tmp/t-gen-cli.$$
	rc=$?
	if [ "$rc" = 2 ] && grep -q "^Try 'axisrot-gen" /tmp/t-gen-cli.$$ && [ "$(wc -l < /tmp/t-gen-cli.$$)" -le 3 ]; then ok
	else bad "'axisrot-gen $args' exited $rc: $(head -2 /tmp/t-gen-cli.$$)"; fi
done
# --plain changes the accurate style only: beside it, the fast style's
# derivatives (plain and double-word parts) are what they are without it
# (they were printed whole in plain arithmetic, not the tree proved, and
# nothing was written)
fast_body() { sed -n '/^int axisrot_fast_line_point_jacobian(.*,$/,/^}/p' "$1" | sed -n '/^{$/,$p'; }
if "$gen" c --style accurate --style fast --plain --only line_point_jacobian,line_matrix_dtheta \
	-o /tmp/t-gen-cli.$$.plain.c $data 2> /tmp/t-gen-cli.$$ \
   && "$gen" c --style accurate --style fast --only line_point_jacobian,line_matrix_dtheta \
	-o /tmp/t-gen-cli.$$.dd.c $data 2>> /tmp/t-gen-cli.$$; then
	fast_body /tmp/t-gen-cli.$$.plain.c > /tmp/t-gen-cli.$$.a
	fast_body /tmp/t-gen-cli.$$.dd.c > /tmp/t-gen-cli.$$.b
	{ [ -s /tmp/t-gen-cli.$$.a ] && cmp -s /tmp/t-gen-cli.$$.a /tmp/t-gen-cli.$$.b; } && ok \
		|| bad "--plain changed the fast style's line_point_jacobian"
else
	bad "c --style accurate --style fast --plain: $(head -2 /tmp/t-gen-cli.$$)"
fi
rm -f /tmp/t-gen-cli.$$.plain.c /tmp/t-gen-cli.$$.dd.c /tmp/t-gen-cli.$$.a /tmp/t-gen-cli.$$.b
# a data file with an error: file:line: message, exit 1
printf 'matrix T_P1\n1 0 0 q\nend\n' > /tmp/t-gen-cli.$$.txt
"$gen" verify /tmp/t-gen-cli.$$.txt gen/published.txt > /dev/null 2> /tmp/t-gen-cli.$$
rc=$?
{ [ "$rc" = 1 ] && grep -q "^/tmp/t-gen-cli.$$.txt:2: unknown symbol" /tmp/t-gen-cli.$$; } && ok || bad "a bad data file: exit $rc, $(head -1 /tmp/t-gen-cli.$$)"
rm -f /tmp/t-gen-cli.$$ /tmp/t-gen-cli.$$.txt
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
