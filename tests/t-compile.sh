#!/bin/sh
# SPDX-License-Identifier: MIT
# t-compile -- what axisrot-gen c emits compiles with no warning under
# callers' strict flags: every option set below, in each type, with gcc and
# clang in C99, C11 and C17 (-Wall -Wextra -pedantic -Wconversion
# -Wsign-conversion -Wshadow -Wdouble-promotion -Wmissing-prototypes
# -Werror; the standard changes only what the front end sees, so each
# compiler generates the code in one, gcc in C11 and clang in C17, and
# checks it with -fsyntax-only in the others), headers with g++ in C++11
# and C++17, and CUDA headers with nvcc (-Werror all-warnings) for three
# qualifiers in float and double, a kernel calling them.
# Usage: tests/t-compile.sh GENERATOR [quick]
# quick (make check): a subset; without it (CI: make check-compile), all.
gen=$1 quick=$2
dir=build/t-compile
rm -rf "$dir"
mkdir -p "$dir"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-compile: FAIL: $*"; fail=$((fail + 1)); }
strict="-Wall -Wextra -pedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Wmissing-prototypes -Werror"

sets="plain||
paper|--style paper|
both|--style accurate --style paper|
fast|--style fast|
fast-libm|--style fast --libm-trig|
header|--header-only|
header-both-col-row|--header-only --style accurate --style paper --style fast --layout column-major --vectors row|
fma|--fma|
plain-fma|--plain --fma|
unit-header|--form unit --header-only|
some|--prefix my_ --only line_matrix,line_points_soa,rx|"
compilers="gcc -std=c99 -fsyntax-only
gcc -std=c11 -c
gcc -std=c17 -fsyntax-only
clang -std=c99 -fsyntax-only
clang -std=c11 -fsyntax-only
clang -std=c17 -c"
cxx="g++ -std=c++11
g++ -std=c++17"
if [ "$quick" = quick ]; then
	sets=$(echo "$sets" | grep -E '^(both|header-both-col-row|fma|some)\|')
	compilers="gcc -std=c11 -c
clang -std=c17 -c"
	cxx="g++ -std=c++17"
fi
nsets=0
for type in double float long-double; do
	echo "$sets" | while IFS='|' read -r name opts _; do
		[ -n "$name" ] || continue
		case "$opts" in *--header-only*) ext=h ;; *) ext=c ;; esac
		f=$dir/$type-$name.$ext
		"$gen" c --type $type $opts -o "$f" gen/murray.txt 2> "$f.err" || { echo "t-compile: FAIL: emit $type $name: $(head -1 "$f.err")"; echo x >> "$dir/failed"; continue; }
		if [ $ext = h ]; then
			printf '#include "%s"\n' "$(basename "$f")" > "$f.c"
			src=$f.c
		else
			src=$f
		fi
		echo "$compilers" | while read -r cc std mode; do
			$cc $std $strict $mode "$src" -I"$dir" -o "$f.o" 2> "$f.log" \
				&& echo ok >> "$dir/passed" \
				|| { echo "t-compile: FAIL: $cc $std $type $name: $(grep -m2 -E 'warning|error' "$f.log")"; echo x >> "$dir/failed"; }
		done
		if [ $ext = h ]; then
			cp "$f.c" "$f.cc"
			echo "$cxx" | while read -r cc std; do
				$cc $std -Wall -Wextra -pedantic -Werror -c "$f.cc" -I"$dir" -o "$f.o" 2> "$f.log" \
					&& echo ok >> "$dir/passed" \
					|| { echo "t-compile: FAIL: $cc $std $type $name: $(grep -m2 -E 'warning|error' "$f.log")"; echo x >> "$dir/failed"; }
			done
		fi
	done
done

# CUDA: device code (compiled, not run: no GPU is needed)
nvcc=$(command -v nvcc || ls /usr/local/cuda/bin/nvcc 2>/dev/null)
quals="__host__ __device__
__device__
__forceinline__"
[ "$quick" = quick ] && quals="__host__ __device__"
if [ -n "$nvcc" ]; then
	echo "$quals" | while read -r q; do
		for type in float double; do
			case $type in float) s=f T=float ;; *) s= T=double ;; esac
			name=cuda-$(echo "$q" | tr -c 'a-z\n' '_')-$type
			"$gen" c --header-only --type $type --prefix cu_ --qualifier "$q" -o "$dir/$name.h" gen/murray.txt || { echo x >> "$dir/failed"; continue; }
			# device functions are called from a kernel, host ones from the host
			case "$q" in
			*__device__*) head="__global__ void kernel($T (*p)[3], $T (*m)[4][4], int n)" index="(int)(blockIdx.x * blockDim.x + threadIdx.x)" ;;
			*) head="void host($T (*p)[3], $T (*m)[4][4], int n)" index=0 ;;
			esac
			cat > "$dir/$name.cu" <<CU
#include "$name.h"
$head
{
	int i = $index;
	if (i < n) {
		cu_line_point_unit$s(p[i], p[i][0], p[i][1], p[i][2], 1, 2, 3, 0, 0, 1, ($T)0.5);
		(void)cu_line_matrix$s(m[i], 1, 2, 3, 1, 1, 1, ($T)0.5);
		cu_rx$s(m[i], ($T)0.5);
	}
}
CU
			"$nvcc" -Werror all-warnings -c -I"$dir" "$dir/$name.cu" -o "$dir/$name.o" 2> "$dir/$name.log" \
				&& echo ok >> "$dir/passed" \
				|| { echo "t-compile: FAIL: nvcc $q $type: $(grep -m2 -E 'warning|error' "$dir/$name.log")"; echo x >> "$dir/failed"; }
		done
	done
else
	echo "t-compile: nvcc not found: the CUDA compiles are skipped"
fi
pass=$(cat "$dir/passed" 2>/dev/null | wc -l)
fail=$(cat "$dir/failed" 2>/dev/null | wc -l)
echo "t-compile: $(ls "$dir"/*.c "$dir"/*.h "$dir"/*.cu 2>/dev/null | grep -v '\.h\.c$' | wc -l) files emitted, $pass compiles clean"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
