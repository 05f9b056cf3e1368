#!/bin/sh
# SPDX-License-Identifier: MIT
# mutate.sh -- mutation testing of the generated code: break one thing in
# one line of src/gen-*.c (a sign, a constant, a variable), run `make test`,
# restore; report which mutations the tests caught.
# Usage: build-aux/mutate.sh [COUNT [SEED]]   (in a scratch clone: it edits src/)
count=${1:-20}
seed=${2:-1}
caught=0
total=0
survivors=
[ -f build/libaxisrot.a ] || make -s >/dev/null || exit 1
i=0
while [ "$i" -lt "$count" ]; do
	i=$((i + 1))
	file=$(printf 'src/gen-double.c\nsrc/gen-float.c\nsrc/gen-long-double.c\n' | awk -v s="$seed" -v i="$i" 'BEGIN{srand(s*1000+i)} {f[NR]=$0} END{print f[int(rand()*NR)+1]}')
	# candidate lines: computations inside functions
	# (plain arithmetic, or the double-word helpers' calls: _add_, _sub_, _mul_)
	line=$(grep -n -E '^	(const [a-z_ ]+ [A-Za-z0-9]+ = |res\[|m\[|p\[|r[xyz]\[|inv\[)[^;]*([-+*/]|_(add|sub|mul)_)' "$file" \
		| grep -v -E 'ldexp|axisrot__expo' \
		| awk -v s="$seed" -v i="$i" 'BEGIN{srand(s*7919+i)} {l[NR]=$0} END{print l[int(rand()*NR)+1]}')
	n=${line%%:*}
	text=${line#*:}
	kind=$(awk -v s="$seed" -v i="$i" 'BEGIN{srand(s*104729+i); print int(rand()*4)}')
	case $kind in
	0) new=$(printf '%s' "$text" | sed 's/ + / - /;t;s/ - / + /;t;s/_add_/_sub_/;t;s/_sub_/_add_/') ;;   # a sign
	1) new=$(printf '%s' "$text" | sed -E 's/\b(2\.0|1\.0|0\.5)\b/X&/;s/X2\.0/3.0/;s/X1\.0/2.0/;s/X0\.5/0.25/') ;;  # a constant
	2) new=$(printf '%s' "$text" | sed -E 's/\bU\b/Q_/;s/\bV\b/U/;s/Q_/V/;t;s/\ba\b/Q_/;s/\bb\b/a/;s/Q_/b/;t;s/\bx\b/Q_/;s/\by\b/x/;s/Q_/y/') ;;  # a swapped variable
	3) new=$(printf '%s' "$text" | sed -E 's/\bW\b/V/;t;s/\bw\b/v/;t;s/\bc\b/b/;t;s/\bK\b/S/') ;;   # a wrong variable
	esac
	[ "$new" = "$text" ] && { i=$((i - 1)); seed=$((seed + 1)); continue; }
	total=$((total + 1))
	cp "$file" "$file.orig"
	awk -v n="$n" -v t="$new" 'NR == n {print t; next} {print}' "$file.orig" > "$file"
	if make -s test >/dev/null 2>&1; then
		survivors="$survivors
  $file:$n: $(printf '%s' "$text" | sed 's/^	//')  ->  $(printf '%s' "$new" | sed 's/^	//')"
		echo "SURVIVED $file:$n"
	else
		caught=$((caught + 1))
		echo "caught   $file:$n"
	fi
	mv "$file.orig" "$file"
done
make -s build/libaxisrot.a >/dev/null 2>&1
echo "mutate.sh: $caught of $total mutations caught by make test${survivors:+; survivors:$survivors}"
[ "$caught" = "$total" ]
