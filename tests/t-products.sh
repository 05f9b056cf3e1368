#!/bin/sh
# SPDX-License-Identifier: MIT
# t-products -- a product of the data file's own becomes a function: the
# yxz product added to a scratch copy of gen/murray.txt is emitted as
# my_yxz(m, alpha, beta, gamma), proved by verify, compiled and compared
# with R_y R_x R_z in MPFR (tests/product-harness.c); products that cannot
# be functions are refused with file:line.
# Usage: tests/t-products.sh GENERATOR
gen=$1
dir=build/t-products
mkdir -p "$dir"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-products: FAIL: $*"; fail=$((fail + 1)); }

data=$dir/murray.txt
cp gen/murray.txt "$data"
echo 'product yxz = R_y(beta) R_x(alpha) R_z(gamma)' >> "$data"
"$gen" c --only yxz --header-only --prefix my_ -o "$dir/yxz.h" "$data" && ok || bad "emit yxz"
grep -q '^static inline void my_yxz(double m\[4\]\[4\], double alpha, double beta, double gamma)$' "$dir/yxz.h" \
	&& ok || bad "the signature of my_yxz: $(grep my_yxz "$dir/yxz.h" | head -2)"
"$gen" verify "$data" gen/published.txt --only yxz > "$dir/verify.log" 2>&1 \
	&& grep -q '^proved: emitted my_yxz\|^proved: emitted axisrot_yxz' "$dir/verify.log" \
	&& grep -q '^proved: printed C of axisrot_yxz' "$dir/verify.log" && ok || bad "verify --only yxz: $(tail -1 "$dir/verify.log")"
cc -std=c99 -Wall -Wextra -pedantic -Werror -I"$dir" -DGENERATED='"yxz.h"' tests/product-harness.c \
	-o "$dir/harness" $(pkg-config --cflags --libs mpfr gmp) -lm && "$dir/harness" && ok || bad "yxz against MPFR"
# every option of c applies: float, column-major, a .c file
"$gen" c --only yxz --type float,long-double --layout column-major --prefix my_ -o "$dir/yxz.c" "$data" \
	&& cc -std=c99 -Wall -Wextra -pedantic -Werror -c "$dir/yxz.c" -o "$dir/yxz.o" && ok || bad "yxz in float and long double, column-major"
# --jacobian: the derivatives of a product of the data file's, of a point
# function and of a 3x3 matrix, proved, and against central differences
"$gen" c --only yxz,line_point,axis_matrix --jacobian yxz,line_point,axis_matrix --header-only --prefix my_ \
	-o "$dir/jacobian.h" "$data" && ok || bad "emit --jacobian"
grep -q '^static inline void my_yxz_jacobian(double m\[4\]\[4\], double D\[3\]\[4\]\[4\], double alpha,' "$dir/jacobian.h" \
	&& grep -q '^static inline int my_line_point_jacobian(double p\[3\], double J\[3\]\[10\], double x,' "$dir/jacobian.h" \
	&& ok || bad "the signatures of the Jacobians: $(grep '_jacobian(' "$dir/jacobian.h" | head -2)"
"$gen" verify "$data" gen/published.txt --jacobian yxz > "$dir/verify-jacobian.log" 2>&1 \
	&& grep -q '^proved: emitted axisrot_yxz_jacobian = its product (64 outputs' "$dir/verify-jacobian.log" \
	&& ok || bad "verify --jacobian yxz: $(tail -1 "$dir/verify-jacobian.log")"
cc -std=c99 -Wall -Wextra -pedantic -Wconversion -Werror -I"$dir" -DGENERATED='"jacobian.h"' tests/jacobian-harness.c \
	-o "$dir/jacobian-harness" -lm && "$dir/jacobian-harness" > /dev/null && ok || bad "the Jacobians against central differences"
# in the other conventions each D[k] is stored as m is: the same harness,
# cell by cell, against central differences of m so stored
for conv in "--layout column-major" "--vectors row" "--layout column-major --vectors row"; do
	"$gen" c --only yxz,line_point,axis_matrix --jacobian yxz,line_point,axis_matrix --header-only --prefix my_ \
		$conv -o "$dir/jacobian-conv.h" "$data" \
	&& cc -std=c99 -Wall -Wextra -pedantic -Wconversion -Werror -I"$dir" -DGENERATED='"jacobian-conv.h"' tests/jacobian-harness.c \
		-o "$dir/jacobian-conv" -lm && "$dir/jacobian-conv" > /dev/null && ok || bad "the Jacobians ($conv) against central differences"
done
for name in line_matrix_unit line_points rx_deg two_point_matrix nothing; do
	if "$gen" c --jacobian $name "$data" > /dev/null 2> "$dir/jacobian.err"; then
		bad "--jacobian $name: accepted"
	else
		grep -q "^axisrot-gen: c: --jacobian" "$dir/jacobian.err" && ok || bad "--jacobian $name: $(head -1 "$dir/jacobian.err")"
	fi
done

cp gen/murray.txt "$dir/big.txt"
echo 'product big = T_P1^-1 R_x(alpha) R_y(beta) R_z(gamma) T_z T_xz T_P1' >> "$dir/big.txt"
if "$gen" c --jacobian big "$dir/big.txt" > /dev/null 2> "$dir/jacobian.err"; then
	bad "--jacobian of a product in 9 parameters: accepted"
else
	grep -q "^axisrot-gen: c: --jacobian big: too many outputs" "$dir/jacobian.err" && ok || bad "--jacobian big: $(head -1 "$dir/jacobian.err")"
fi

# a step matrix in a product: its direction is checked
cp gen/murray.txt "$dir/steps.txt"
echo 'product xzplane = T_z T_xz' >> "$dir/steps.txt"
"$gen" c --only xzplane --prefix my_ -o "$dir/xzplane.c" "$dir/steps.txt" \
	&& grep -q 'int my_xzplane(double m\[4\]\[4\], double u, double v, double w)' "$dir/xzplane.c" \
	&& grep -q 'MY_EPARALLEL;' "$dir/xzplane.c" && ok || bad "a product of step matrices"

# refused, with file:line
refuse() {   # the line to add, the message expected
	cp gen/murray.txt "$dir/bad.txt"
	echo "$1" >> "$dir/bad.txt"
	n=$(wc -l < "$dir/bad.txt")
	"$gen" c --only line_matrix "$dir/bad.txt" > /dev/null 2> "$dir/bad.err"
	rc=$?
	if [ "$rc" != 0 ] && grep -q "^$dir/bad.txt:[0-9]*: .*$2" "$dir/bad.err"; then ok; else bad "'$1': exit $rc, $(head -1 "$dir/bad.err")"; fi
}
refuse 'product line = T_P1^-1 T_P1' 'product line defined twice'
refuse 'product rx = R_x(alpha)' 'the library has a function of that name'
refuse 'product bare = R_x R_y' 'R_x has the parameter t; name its angle'
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
