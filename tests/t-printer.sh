#!/bin/sh
# SPDX-License-Identifier: MIT
# t-printer -- the proof of the C printer catches a broken printer: a
# scratch copy of gen/ whose printer swaps the operands of - and / (plain
# arithmetic), or of the double-word helpers, is built, and verify must
# then fail on "printed C of ... = its tree" while still proving every
# tree; the unbroken copy proves everything.
# Usage: tests/t-printer.sh
dir=build/t-printer
rm -rf "$dir"
mkdir -p "$dir"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-printer: FAIL: $*"; fail=$((fail + 1)); }

build() {   # name, perl substitution on gen/tree.c
	mkdir -p "$dir/$1"
	cp gen/*.c gen/*.h "$dir/$1/"
	perl -0pi -e "$2" "$dir/$1/tree.c" || return 1
	cc -std=c11 -O0 -w "$dir/$1"/*.c -o "$dir/$1/axisrot-gen" $(pkg-config --libs mpfr gmp) -lm
}

# the plain printer: a - b printed as b - a, a / b as b / a
build plain 's/print_operand\(out, p, n->a, prec\(n\), 0\);\n(\t\tfprintf\(out, " %c ", ops\[n->op\]\);\n)\t\tprint_operand\(out, p, n->b, prec\(n\), 1\);/print_operand(out, p, n->b, prec(n), 0);\n$1\t\tprint_operand(out, p, n->a, prec(n), 1);/' \
	&& ! cmp -s gen/tree.c "$dir/plain/tree.c" && ok || bad "the plain printer's patch did not apply"
# the double-word printer: D_sub_qd(a, b) printed with its operands swapped
build dd 's/print_dd_operand\(out, p, a\);\n(\t\tfputs\(", ", out\);\n)\t\tprint_dd_operand\(out, p, b\);/print_dd_operand(out, p, b);\n$1\t\tprint_dd_operand(out, p, a);/' \
	&& ! cmp -s gen/tree.c "$dir/dd/tree.c" && ok || bad "the double-word printer's patch did not apply"

for v in plain dd; do
	"$dir/$v/axisrot-gen" verify gen/murray.txt gen/published.txt > "$dir/$v.log" 2> "$dir/$v.err"
	rc=$?
	broken=$(grep -c '^NOT PROVED: printed C of' "$dir/$v.log")
	trees=$(grep -c '^NOT PROVED: emitted' "$dir/$v.log")
	if [ "$rc" = 1 ] && [ "$broken" -gt 0 ] && [ "$trees" = 0 ]; then
		ok; echo "t-printer: the $v printer broken: verify fails, $broken printed functions not proved; $(tail -1 "$dir/$v.log")"
	else
		bad "the $v printer broken: verify exited $rc with $broken printer failures and $trees tree failures"
	fi
	# and c writes nothing
	"$dir/$v/axisrot-gen" c --library --type double -o "$dir/$v-out.c" gen/murray.txt 2> /dev/null \
		&& bad "c with the $v printer broken exited 0" || { [ -e "$dir/$v-out.c" ] && bad "c with the $v printer broken wrote its file" || ok; }
done
build whole 's/^//' && "$dir/whole/axisrot-gen" verify gen/murray.txt gen/published.txt > "$dir/whole.log" \
	&& ok || bad "the unbroken copy does not verify"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
