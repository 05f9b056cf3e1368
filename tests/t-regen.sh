#!/bin/sh
# SPDX-License-Identifier: MIT
# t-regen -- `axisrot-gen c` in callers' conventions: every combination of
# type x style x form x layout x vectors x header-only is emitted, compiled
# (gcc -std=c99, a header's checked by gcc and built by g++; -Wall -Wextra
# -pedantic -Werror) and checked against the library by regen-harness.c, but for column-major
# storage, whose code must be its row-major transposed twin's (compared,
# comments aside: the same bits); --fma (the accurate style's plain
# arithmetic fused) and --no-fma (the fast style's not) likewise, within
# 8 ulps normwise; built by clang for this machine's fma, which it would
# fuse a*b + c for but for the code's pragma, the same bits;
# --qualifier '__host__ __device__' compiles with nvcc where it is
# installed; and `verify` proves what each combination emits.  The
# combinations run as many at a time as there are processors (each one is
# this script again, with --job).
# Usage: tests/t-regen.sh GENERATOR LIBRARY.a
gen=$1 lib=$2
dir=build/t-regen
warn="-Wall -Wextra -pedantic -Werror -ffp-contract=off"

# Each check appends "pass" or its failure to $dir/NAME.result; the
# results are counted at the end.
ok() { echo pass >> "$dir/$1.result"; }
bad() { name=$1; shift; echo "t-regen: FAIL: $*" | tee -a "$dir/$name.result"; }

# A check for later: one line of the job list, its arguments separated by |.
spawn() {
	(IFS='|'; echo "$*") >> "$dir/jobs"
}

emit_proved() {   # name, emit options, output file: emitted, and proved by verify
	"$gen" c $2 -o "$3" gen/murray.txt || { bad "$1" "emit $1"; return 1; }
	"$gen" verify gen/murray.txt gen/published.txt $2 > "$dir/$1.verify" || { bad "$1" "verify $2"; return 1; }
}

run() {   # name, emit options, harness defines, extension
	name=$1 opts=$2 defs=$3 ext=$4
	out=$dir/$name.$ext
	emit_proved "$name" "$opts" "$out" || return
	if [ "$ext" = c ]; then
		cc -std=c99 $warn -Isrc -Itests -I"$dir" -DGENERATED="\"$name.$ext\"" $defs tests/regen-harness.c "$lib" -lm \
			-o "$dir/$name" && "$dir/$name" > "$dir/$name.log" \
			&& ok "$name" || bad "$name" "$name (gcc): $(tail -3 "$dir/$name.log" 2>/dev/null)"
	else
		# a header's code is its .c twin's, which gcc builds and runs:
		# gcc checks the header as C, g++ builds and runs it (and warns
		# of what only a whole build sees, an unused static function);
		# the double-word helpers, always inline, make each build of
		# the harness seconds long
		cc -std=c99 $warn -fsyntax-only -Isrc -Itests -I"$dir" -DGENERATED="\"$name.$ext\"" $defs tests/regen-harness.c \
			&& ok "$name" || bad "$name" "$name (gcc -fsyntax-only)"
		g++ -x c++ -std=c++11 $warn -Isrc -Itests -I"$dir" -DGENERATED="\"$name.$ext\"" $defs tests/regen-harness.c -x none \
			"$lib" -lm -o "$dir/$name-cxx" && "$dir/$name-cxx" > "$dir/$name-cxx.log" \
			&& ok "$name" || bad "$name" "$name (g++)"
	fi
}

# The transposed twin of a combination: column-major storage of row
# vectors' matrix is row-major storage of column vectors' (M^T's entries
# where M's were), so the generator must emit the same code for the two,
# comments and the header's include guard (a hash of the options) aside;
# the row-major one is compiled and run, this one emitted, proved and
# compared.
twin() {   # name, emit options, the twin's emit options, extension
	name=$1 opts=$2 twin_opts=$3 ext=$4
	out=$dir/$name.$ext
	emit_proved "$name" "$opts" "$out" || return
	"$gen" c $twin_opts -o "$out.twin" gen/murray.txt || { bad "$name" "emit the twin of $name"; return; }
	for f in "$out" "$out.twin"; do
		# comments dropped, directives kept as text (-w: taken as text,
		# the two arms of an #if define a helper twice)
		cc -x c -fpreprocessed -dD -E -P -w "$f" > "$f.pp" || { bad "$name" "$name: cc -E of $f"; return; }
		sed 's/_ROTATIONS_[0-9a-f]*_H/_ROTATIONS_H/' "$f.pp" > "$f.code"
	done
	cmp -s "$out.code" "$out.twin.code" && ok "$name" \
		|| bad "$name" "$name: not the code of its transposed twin ($twin_opts)"
}

extreme() {   # name, type, type id, build flags[, compiler and its warnings]
	name=$1 compiler=${5:-cc} warnings=${6:-$warn}
	"$gen" c --type $2 --style accurate --style paper --style fast --header-only --prefix gen_ -o "$dir/$name.h" gen/murray.txt \
		&& $compiler -std=c99 $warnings $4 -Isrc -Itests -I"$dir" -DGENERATED="\"$name.h\"" -DPREFIX=gen_ -DSTATUS_PREFIX=GEN_ \
			-DTYPE_ID=$3 -DCOLMAJOR=0 -DROWVEC=0 -DSTYLE=3 -DFORM=0 -DFMA=0 -DEXTREME=1 -DSAMPLES=20000 \
			tests/regen-harness.c "$lib" -lm -o "$dir/$name" \
		&& "$dir/$name" > "$dir/$name.log" && ok "$name" \
		|| bad "$name" "$name: $(tail -3 "$dir/$name.log" 2>/dev/null)"
}

if [ "$3" = --job ]; then
	IFS='|'
	set -- $4
	unset IFS
	"$@"
	exit 0
fi
rm -rf "$dir"
mkdir -p "$dir"

for type in double float long-double; do
	case $type in double) id=0;; float) id=1;; long-double) id=2;; esac
	for style in accurate paper fast; do
		for form in general unit; do
			for layout in row-major column-major; do
				for vectors in column row; do
					# the conventions are the styles' own code: fast in
					# the article's alone
					[ $style = fast ] && { [ $layout = row-major ] && [ $vectors = column ] || continue; }
					for header in 0 1; do
						name=$type-$style-$form-$layout-$vectors-$header
						what="--type $type --style $style --form $form" rest=" --prefix gen_"
						[ $header = 1 ] && rest="$rest --header-only"
						opts="$what --layout $layout --vectors $vectors$rest"
						if [ $layout = column-major ] && [ $style != fast ]; then
							twin_vectors=$([ $vectors = column ] && echo row || echo column)
							spawn twin "$name" "$opts" "$what --layout row-major --vectors $twin_vectors$rest" \
								$([ $header = 1 ] && echo h || echo c)
							continue
						fi
						defs="-DPREFIX=gen_ -DSTATUS_PREFIX=GEN_ -DTYPE_ID=$id -DCOLMAJOR=$([ $layout = column-major ] && echo 1 || echo 0) -DROWVEC=$([ $vectors = row ] && echo 1 || echo 0) -DSTYLE=$(case $style in accurate) echo 0;; paper) echo 1;; fast) echo 2;; esac) -DFORM=$([ $form = general ] && echo 1 || echo 2) -DFMA=0"
						spawn run "$name" "$opts" "$defs" $([ $header = 1 ] && echo h || echo c)
					done
				done
			done
		done
	done
	# every function, accurate, with fma()
	spawn run "$type-fma" "--type $type --fma --header-only --prefix gen_" \
		"-DPREFIX=gen_ -DSTATUS_PREFIX=GEN_ -DTYPE_ID=$id -DCOLMAJOR=0 -DROWVEC=0 -DSTYLE=0 -DFORM=0 -DFMA=1" h
	# every function, fast, without the fma() the library's has
	spawn run "$type-no-fma" "--type $type --style fast --no-fma --header-only --prefix gen_" \
		"-DPREFIX=gen_ -DSTATUS_PREFIX=GEN_ -DTYPE_ID=$id -DCOLMAJOR=0 -DROWVEC=0 -DSTYLE=2 -DFORM=0 -DFMA=1" h
done
# the library's double-word functions, built with target clones and
# hardware fma, against the same code compiled portably (Dekker's exact
# products, no clones), on many more inputs: a compiler that miscompiles
# one of them shows here
spawn run double-differential "--type double --header-only --prefix gen_" \
	"-DPREFIX=gen_ -DSTATUS_PREFIX=GEN_ -DTYPE_ID=0 -DCOLMAJOR=0 -DROWVEC=0 -DSTYLE=0 -DFORM=0 -DFMA=0 -DSAMPLES=100000" h
# the same, on inputs of every exponent (subnormal directions and
# positions, the largest theta), the portable code at -O2 -march=x86-64 and
# at -O0: the same bits as the library's clones
for build in "-O2 -march=x86-64" "-O0"; do
	for t in "double 0" "float 1" "long-double 2"; do
		set -- $t
		spawn extreme "$1-extreme-$(echo "$build" | tr -dc 'a-zA-Z0-9')" $1 $2 "$build"
	done
done
# clang fuses a*b + c by default where the target has fma, and the code
# tells it not to: built for this machine's fma, without -ffp-contract=off,
# the same bits
if command -v clang > /dev/null && grep -qw fma /proc/cpuinfo 2> /dev/null; then
	for t in "double 0" "float 1"; do
		set -- $t
		spawn extreme "$1-extreme-clang-fma" $1 $2 "-O2 -march=native" clang "-Wall -Wextra -pedantic -Werror"
	done
else
	echo "t-regen: no clang, or no fma on this machine: the check that clang does not fuse is skipped"
fi
xargs -d '\n' -n 1 -P "$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)" "$0" "$gen" "$lib" --job < "$dir/jobs"
for f in "$dir"/*-extreme-*.log; do tail -1 "$f"; done
# fma() but the double-word helpers' exact product (in double the accurate
# style is double-word, in float plain arithmetic in double; the fast
# derivatives' double-word part reads the helpers too)
fused() { grep -E '(^|[^A-Za-z0-9_])fma\(' "$dir/$1" | grep -qv '_dd_make(p, fma(a, b, -p))'; }
fused float-fma.h && ok fma-emitted || bad fma-emitted "--fma emitted no fma()"
! fused double-no-fma.h && ok no-fma || bad no-fma "--no-fma emitted fma()"

# the checks under contraction: GCC fuses a*b + c in its GNU modes of C
# and in C++ (no pragma stops it), built for this machine's fma; the
# code's statuses must not depend on it (tests/contract-status.c)
if grep -qw fma /proc/cpuinfo 2> /dev/null; then
	"$gen" c --header-only --type double --style fast --style accurate --prefix ct_ -o "$dir/ct_rot.h" gen/murray.txt \
		|| bad contract "emit ct_rot.h"
	for cc in "gcc -std=gnu11 -x c" "g++ -x c++"; do
		$cc -O2 -mfma -I"$dir" -DGENERATED='"ct_rot.h"' tests/contract-status.c -o "$dir/contract" -lm \
			&& "$dir/contract" > "$dir/contract.log" \
			&& ok contract || { bad contract "statuses under contraction ($cc -mfma)"; cat "$dir/contract.log"; }
	done
else
	echo "t-regen: no fma on this machine: the checks under contraction are skipped"
fi

# CUDA: __host__ __device__, compiled by nvcc (nothing runs on a GPU)
nvcc=$(command -v nvcc || ls /usr/local/cuda/bin/nvcc 2>/dev/null)
if [ -n "$nvcc" ]; then
	"$gen" c --header-only --type float,double --prefix sim_ --only line_matrix_unit,line_point_unit \
		--qualifier "__host__ __device__" -o "$dir/sim_rot.h" gen/murray.txt \
		&& "$nvcc" -I"$dir" -Isrc -o "$dir/cuda" tests/regen-cuda.cu "$lib" 2> "$dir/nvcc.log" \
		&& "$dir/cuda" > "$dir/cuda.log" \
		&& ok cuda || { bad cuda "nvcc"; tail -5 "$dir/nvcc.log" "$dir/cuda.log" 2>/dev/null; }
else
	echo "t-regen: nvcc not found: the CUDA compile is skipped"
fi
pass=$(cat "$dir"/*.result | grep -c '^pass$')
fail=$(cat "$dir"/*.result | grep -vc '^pass$')
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
