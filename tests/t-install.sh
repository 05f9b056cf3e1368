#!/bin/sh
# SPDX-License-Identifier: MIT
# t-install -- make install into a scratch prefix: exactly the files it
# should write; the library exporting axisrot_* alone; the installed
# generator finding its data; a pkg-config consumer and a CMake consumer
# built and run against the installed library; the man pages rendered and
# clean under mandoc -Tlint; make uninstall leaving nothing.
# Usage: tests/t-install.sh
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-install: FAIL: $*"; fail=$((fail + 1)); }
dir=$(mktemp -d /tmp/axisrot-install.XXXXXX) || exit 1
trap 'rm -rf "$dir"' EXIT
prefix=$dir/prefix
version=$(sed -n 's/^#define AXISROT_VERSION_STRING "\(.*\)"/\1/p' gen/version.h)
make -s install PREFIX="$prefix" > "$dir/install.log" 2>&1 || { tail -5 "$dir/install.log"; bad "make install"; }

# the files, and nothing else
(cd "$prefix" && find . -type f -o -type l | sed 's|^\./||' | sort) > "$dir/got"
sort > "$dir/want" <<'LIST'
bin/axisrot-audit
bin/axisrot-gen
include/axisrot.h
lib/cmake/axisrot/axisrotConfig.cmake
lib/cmake/axisrot/axisrotConfigVersion.cmake
lib/libaxisrot.a
lib/libaxisrot.so
lib/libaxisrot.so.0
lib/pkgconfig/axisrot.pc
share/axisrot/murray.txt
share/axisrot/published.txt
share/man/man1/axisrot-audit.1
share/man/man1/axisrot-gen.1
share/man/man3/axisrot.3
LIST
cmp -s "$dir/got" "$dir/want" && ok || { bad "installed files differ:"; diff "$dir/want" "$dir/got"; }
[ "$(readlink "$prefix/lib/libaxisrot.so")" = libaxisrot.so.0 ] && ok || bad "libaxisrot.so is not a link to libaxisrot.so.0"
other=$(nm -D --defined-only "$prefix/lib/libaxisrot.so.0" | awk '{print $3}' | grep -v '^axisrot_')
[ -z "$other" ] && ok || bad "the shared library exports more than axisrot_*: $other"

# the installed generator: its data by default, an explicit file still wins
"$prefix/bin/axisrot-gen" c --only rx --prefix t_ > "$dir/rx.c" 2> "$dir/err" && grep -q 't_rx(' "$dir/rx.c" \
	&& ok || bad "installed axisrot-gen c without DATA: $(head -2 "$dir/err")"
"$prefix/bin/axisrot-gen" verify --only line_matrix_unit > "$dir/verify" 2>&1 && tail -1 "$dir/verify" | grep -q ' 0 not' \
	&& ok || bad "installed axisrot-gen verify without files: $(tail -2 "$dir/verify")"
"$prefix/bin/axisrot-gen" c --only rx "$dir/none.txt" > /dev/null 2>&1 && bad "an explicit, missing DATA was not used" || ok
"$prefix/bin/axisrot-gen" --version | grep -q "$version" \
	&& ok || bad "axisrot-gen --version"

# consumers
cat > "$dir/use.c" <<'C'
#include <axisrot.h>
#include <stdio.h>
int main(void)
{
	double p[3];
	if (axisrot_axis_point(p, 1, 1, 0, 1, 0, 0, 1.5707963267948966) != AXISROT_OK)
		return 1;
	printf("%s %.6f %.6f %.6f\n", AXISROT_VERSION, p[0], p[1], p[2]);
	return 0;
}
C
want="$version 1.000000 0.000000 1.000000"
PKG_CONFIG_PATH=$prefix/lib/pkgconfig
export PKG_CONFIG_PATH
cc -std=c99 -Wall -Werror "$dir/use.c" $(pkg-config --cflags --libs axisrot) -Wl,-rpath,"$prefix/lib" -o "$dir/use-pc" \
	&& [ "$("$dir/use-pc")" = "$want" ] && ok || bad "the pkg-config consumer"
[ "$(pkg-config --modversion axisrot)" = "${want%% *}" ] && ok || bad "axisrot.pc's version"
if command -v cmake > /dev/null; then
	mkdir -p "$dir/cm"
	cat > "$dir/cm/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.13)
project(use C)
find_package(axisrot 0.1 CONFIG REQUIRED)
add_executable(use ../use.c)
target_link_libraries(use PRIVATE axisrot::axisrot)
CM
	(cd "$dir/cm" && cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_RPATH="$prefix/lib" > cmake.log 2>&1 \
		&& cmake --build build >> cmake.log 2>&1) && [ "$("$dir/cm/build/use")" = "$want" ] \
		&& ok || { bad "the CMake consumer"; tail -5 "$dir/cm/cmake.log"; }
else
	echo "t-install: cmake not found: the CMake consumer is skipped"
fi

# the man pages
for m in man1/axisrot-gen.1 man1/axisrot-audit.1 man3/axisrot.3; do
	MANWIDTH=80 man -l "$prefix/share/man/$m" > "$dir/page" 2>&1 && [ -s "$dir/page" ] && ok || bad "man -l $m"
	if command -v mandoc > /dev/null; then
		out=$(mandoc -Tlint "$prefix/share/man/$m" 2>&1) && [ -z "$out" ] && ok || bad "mandoc -Tlint $m: $out"
	fi
done

# uninstall: nothing left
make -s uninstall PREFIX="$prefix" > /dev/null 2>&1 || bad "make uninstall"
left=$(find "$prefix" -type f -o -type l)
[ -z "$left" ] && ok || bad "make uninstall left: $left"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
