#!/bin/sh
# SPDX-License-Identifier: MIT
# t-bounds -- axisrot-gen bounds: docs/bounds.tsv is the code's (every
# row's fingerprint, every bounded function in it); a few rows computed
# again give the same numbers; the bounds the analysis must find exactly
# (an elementary rotation's entries are libm's sin and cos: their error
# and no more: with exact ones, 0 but for the analysis's own rounding,
# below 1e-12 ulp); a stale row and bad options are reported.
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

# rx: cos and sin from libm, negated: the bound is libm's error exactly
# (shown rounded up to 4 digits, so at most 1 in the 4th digit above it);
# in float, computed in double and rounded once, half an ulp
"$gen" bounds --format tsv --only rx --style paper,fast --libm-ulps 3,0.75,2.5 gen/murray.txt > "$dir/rx.tsv"
want='double paper 0.75
float paper 3
long-double paper 2.5
double fast 0.75
float fast 0.5
long-double fast 2.5'
got=$(grep -v '^#' "$dir/rx.tsv" | awk -F'\t' '{ print $2, $3, $5 }')
{ echo "$want"; echo "$got"; } | awk 'NR <= 6 { w[NR] = $3; k[NR] = $1 " " $2; next }
	{ i = NR - 6; if ($1 " " $2 != k[i] || !($3 >= w[i] && $3 <= w[i] * 1.0011)) bad = 1 }
	END { exit bad || NR != 12 }' && ok || bad "rx's bounds with --libm-ulps 3,0.75,2.5: $got"
"$gen" bounds --format tsv --only rx --style paper --type double --libm-ulps 1,0,2 gen/murray.txt \
	| grep -v '^#' | awk -F'\t' '{ exit !($5 < 1e-12) }' && ok || bad "rx with exact sin and cos is not bounded by 0 (to the analysis's own rounding)"

# a bound that depends on the rounding: axis_matrix in double is above 1
# ulp and below 20 (the measured maximum is 2.26 in docs/accuracy.md)
awk -F'\t' '$1 == "axis_matrix" && $2 == "double" && ($5 <= 1 || $5 >= 20) { exit 1 }' $table \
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

# usage errors: one line, exit 2
for args in "--format pdf" "--libm-ulps 1,2" "--libm-ulps 1,-1,2" "--boxes 0" "--only no_such" "--type half" "--style nice" "--bogus"; do
	"$gen" bounds $args gen/murray.txt > /dev/null 2> "$dir/usage.log"
	rc=$?
	{ [ $rc = 2 ] && [ "$(wc -l < "$dir/usage.log")" -le 3 ]; } && ok || bad "bounds $args: exit $rc: $(head -1 "$dir/usage.log")"
done
# the tests' sampled thresholds (tests/bounds.h, "norm") are never above
# the proved bound of the same function: the suites fail before the proof
awk -F'\t' 'FNR == NR { if (!/^#/) { t = $2; sub(/-/, " ", t); p[$1 "|" t "|" $3] = $5 }; next }
	match($0, /^\{"[^"]*", "[^"]*", "[^"]*", "norm", [0-9.e+-]+\}/) {
		split($0, f, "\""); v = $0; sub(/.*"norm", /, "", v); sub(/\}.*/, "", v)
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
