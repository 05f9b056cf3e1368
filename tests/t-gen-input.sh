#!/bin/sh
# SPDX-License-Identifier: MIT
# t-gen-input -- axisrot-gen on malformed data, built with AddressSanitizer
# and UBSan: every case of a corpus made here from gen/murray.txt goes
# through c (with -o), verify, derive and expr, each with a time limit, and
# must exit non-zero with a message naming the file and a line, and leave no
# file; the inputs that are unusual but right (CRLF, long comments, many
# inverse lines) must give the same C as gen/murray.txt.
# Usage: tests/t-gen-input.sh
dir=build/t-gen-input
rm -rf "$dir"
mkdir -p "$dir/gen" "$dir/data" "$dir/out"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "t-gen-input: FAIL: $*"; fail=$((fail + 1)); }

# the sanitized generator
cc -std=c11 -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all \
	gen/*.c -o "$dir/axisrot-gen" $(pkg-config --libs mpfr gmp) -lm || { echo "t-gen-input: cannot build"; exit 1; }
gen=$dir/axisrot-gen
export ASAN_OPTIONS=detect_leaks=1:exitcode=99 UBSAN_OPTIONS=halt_on_error=1:exitcode=98

m=gen/murray.txt
case_() { cat > "$dir/data/$1.txt"; }
sed '/^matrix T_xz /,/^end/{/^end/d}' $m | case_ missing-end
sed '0,/^  u\/r   v\/r  0  0$/s//  u\/r   v\/r  0/' $m | case_ three-columns
sed 's/^  0  0  1  -c$/  0  0  1  -q/' $m | case_ unknown-symbol
sed 's/^  0  0  1  -c$/  0  0  1  1\/0/' $m | case_ division-by-zero
awk -v n=10000 'BEGIN { for (i = 0; i < n; i++) o = o "("; for (i = 0; i < n; i++) c = c ")" }
	/^  0  0  1  -c$/ { print "  0  0  1  " o "-c" c; next } { print }' $m | case_ nested
: | case_ empty
sed 's/^  1  0  0  -a$/  1  0  0  -a*10000000000000000000\/9999999999999999999/' $m | case_ big-integer
sed '0,/^  u\/r   v\/r  0  0$/s//  u\/r*(1\/r^4)^64   v\/r  0  0/' $m | case_ exponent
awk 'BEGIN { s = ""; for (i = 0; i < 200000; i++) s = s "a+" } /^  1  0  0  -a$/ { print "  1  0  0  " s "a"; next } { print }' $m | case_ long-expression
sed 's/^product line = .*/product line = T_P1^-1 T_nope T_P1/' $m | case_ undefined-matrix
{ cat $m; printf 'matrix R_x "again"\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\nend\n'; } | case_ duplicate-matrix
{ cat $m; echo 'product line = T_P1^-1 T_P1'; } | case_ duplicate-product
sed 's/^inverse T_xz T_xz^-1$/inverse T_xz T_z/' $m | case_ wrong-inverse
sed '/^matrix T_P1 /,/^end/d; /^inverse T_P1 /d; /^product line/s/T_P1^-1 //; /^product line/s/ T_P1$//' $m | case_ no-t-p1
sed 's/^  0  0  1  -c$/  0  0  1  -c*sigma/' $m | case_ generator-symbol
sed 's/^product line = .*/product line = T_P1^-1 T_xz^-1 T_z^-1 R_z T_z T_xz T_P1/' $m | case_ bare-angle
sed 's/^matrix T_P1 "section 2"$/matrix T_P1 "section 2/' $m | case_ open-quote

# refused RC WHAT PATTERN: the run just made (its exit status RC) failed
# in time, with no sanitizer's report, with a message matching PATTERN on
# standard error, and left no file in $dir/out (emptied for the next)
refused() {
	if [ "$1" = 0 ]; then
		bad "$2 exited 0"
	elif [ "$1" = 124 ] || [ "$1" -ge 97 ]; then
		bad "$2: exit $1 (time limit or sanitizer): $(head -3 "$dir/stderr")"
	elif ! grep -q "$3" "$dir/stderr"; then
		bad "$2: no '$3' in '$(grep -v '^ ' "$dir/stderr" | head -2)'"
	elif [ -n "$(ls -A "$dir/out")" ]; then
		bad "$2 left $(ls -A "$dir/out")"
	else
		ok
	fi
	rm -rf "$dir/out" && mkdir -p "$dir/out"
}

for f in "$dir"/data/*.txt; do
	name=$(basename "$f" .txt)
	for cmd in "c -o $dir/out/x.c" "verify" "derive --format markdown -o $dir/out/x.md" "expr --matrix line_matrix --entry 1,4"; do
		case $cmd in verify|derive*) extra=gen/published.txt ;; *) extra= ;; esac
		timeout 120 $gen $cmd "$f" $extra > "$dir/stdout" 2> "$dir/stderr"
		refused $? "$name: axisrot-gen ${cmd%% *}" "$f:[0-9][0-9]*:"
	done
	echo "t-gen-input: $name: $(grep -m1 "$f:[0-9]" "$dir/stderr" | cut -c1-160)"
done

# an elementary rotation whose matrix reads what its function does not take
# (R_y reading u; two lines swapped made one): refused at the matrix's
# line, at once (the entries once went on to build a value for u from
# nothing, for minutes); c --unproved goes on past the identities that fail
sed '/^matrix R_y /,/^end/s/^  0    0   0   1$/  u    0   0   1/' $m > "$dir/reads.txt"
for cmd in "c --unproved -o $dir/out/x.c" "verify"; do
	case $cmd in verify) extra=gen/published.txt ;; *) extra= ;; esac
	timeout 20 $gen $cmd "$dir/reads.txt" $extra > "$dir/stdout" 2> "$dir/stderr"
	refused $? "R_y reading u: axisrot-gen ${cmd%% *}" \
		"^$dir/reads.txt:36: function ry: its entry 4,1 uses the symbol u, which no parameter of the function gives (beta)"
done

# random mutants of the data file and of the published formulas (seeded,
# AXISROT_FUZZ of them, 40 unless told; CI runs more): one to three edits
# each -- a token replaced by one of the file's or a hostile one, a line
# deleted, repeated, swapped or cut short, a character dropped or
# inserted.  Each may be right (exit 0) or wrong, but then with a message
# naming the file and a line (or the tool); never a crash, a sanitizer's
# report or a hang, and never a file left by a failed c -o.
fuzz_seed=${AXISROT_FUZZ_SEED:-20261216} fuzz_n=${AXISROT_FUZZ:-40}
i=0
while [ "$i" -lt "$fuzz_n" ]; do
	for src in $m gen/published.txt; do
		awk -v seed=$((fuzz_seed + i)) -v edits=$((i % 3 + 1)) '
		BEGIN { srand(seed); ntok = split("u v w a b c x y z l L r Ct St C S Ca Sa 0 1 -1 1/2 1/0 0/0 ( ) * / + - ^ ^-1 ^100 " \
			"sqrt( end matrix product inverse = \" # R_z T_xz T_P1^-1 theta alpha u/r r/l 1/l " \
			"99999999999999999999999999 1e400 0x10", tok, " ") }
		{ line[++n] = $0 }
		END {
			for (e = 0; e < edits; e++) {
				k = 1 + int(rand() * n); op = int(rand() * 7)
				if (op == 0) { c = split(line[k], f, " "); if (c) { f[1 + int(rand() * c)] = tok[1 + int(rand() * ntok)]; s = f[1]; for (j = 2; j <= c; j++) s = s " " f[j]; line[k] = s } }
				else if (op == 1) { for (j = k; j < n; j++) line[j] = line[j + 1]; n-- }
				else if (op == 2) { n++; for (j = n; j > k; j--) line[j] = line[j - 1] }
				else if (op == 3) { j = 1 + int(rand() * n); t = line[j]; line[j] = line[k]; line[k] = t }
				else if (op == 4) line[k] = substr(line[k], 1, int(rand() * length(line[k])))
				else if (op == 5) { j = int(rand() * (length(line[k]) + 1)); line[k] = substr(line[k], 1, j) tok[1 + int(rand() * ntok)] substr(line[k], j + 1) }
				else if (length(line[k])) { j = 1 + int(rand() * length(line[k])); line[k] = substr(line[k], 1, j - 1) substr(line[k], j + 1) }
				if (n < 1) n = 1
			}
			for (j = 1; j <= n; j++) print line[j]
		}' "$src" > "$dir/data/fuzz-$(basename "$src")"
	done
	f=$dir/data/fuzz-murray.txt p=$dir/data/fuzz-published.txt
	for cmd in "c --only line_matrix,axis_point_jacobian,rx --style accurate -o $dir/out/x.c" "derive --format latex" "verify"; do
		case $cmd in verify|derive*) extra=$p ;; *) extra= ;; esac
		timeout 120 $gen $cmd "$f" $extra > "$dir/stdout" 2> "$dir/stderr"
		rc=$?
		what="mutant $i (AXISROT_FUZZ_SEED=$((fuzz_seed + i))): axisrot-gen ${cmd%% *}"
		if [ "$rc" = 124 ] || [ "$rc" -ge 97 ]; then
			bad "$what: exit $rc (time limit, sanitizer or signal): $(head -3 "$dir/stderr")"
		elif [ "$rc" != 0 ] && ! grep -q -e "^$f:[0-9][0-9]*:" -e "^$p:[0-9][0-9]*:" -e "^axisrot-gen: " "$dir/stderr"; then
			bad "$what: exit $rc with no file:line in '$(head -2 "$dir/stderr")'"
		elif [ "$rc" != 0 ] && [ -n "$(ls -A "$dir/out")" ]; then
			bad "$what failed and left $(ls -A "$dir/out")"
		else
			ok
		fi
		rm -rf "$dir/out" && mkdir -p "$dir/out"
	done
	i=$((i + 1))
done
echo "t-gen-input: $fuzz_n random mutants (AXISROT_FUZZ_SEED=$fuzz_seed and on)"

# right, if unusual: the same C as the data file itself
"$gen" c --type double -o "$dir/want.c" $m || bad "the sanitized generator on $m"
sed 's/$/\r/' $m > "$dir/crlf.txt"
awk 'NR == 1 { s = "#"; for (i = 0; i < 20; i++) s = s s; print substr(s, 1, 1048576) } { print }' $m > "$dir/long-comment.txt"
{ cat $m; for i in $(seq 40); do echo 'inverse T_P1 T_P1^-1'; done; } > "$dir/inverses.txt"
tail -n +2 "$dir/want.c" > "$dir/want.body"
for f in crlf long-comment inverses; do
	"$gen" c --type double -o "$dir/$f.c" "$dir/$f.txt" 2> "$dir/stderr" && tail -n +2 "$dir/$f.c" > "$dir/$f.body" \
		&& cmp -s "$dir/want.body" "$dir/$f.body" && ok || bad "$f: not the same C ($(head -1 "$dir/stderr"))"
done
"$gen" verify "$dir/inverses.txt" gen/published.txt > /dev/null && ok || bad "40 inverse lines do not verify"

# regeneration is all or nothing: a flipped sign writes nothing
cp -r src docs tests gen build-aux "$dir/gen/" 2>/dev/null
sed -i 's/^  Ct  -St  0  0$/  Ct  St  0  0/' "$dir/gen/gen/murray.txt"
(cd "$dir/gen" && find src docs tests -type f | sort | xargs md5sum > ../before.md5 \
	&& ! build-aux/regen.sh ../axisrot-gen write > ../regen.log 2>&1 \
	&& find src docs tests -type f | sort | xargs md5sum | cmp -s - ../before.md5) \
	&& ok || bad "regen with a flipped sign changed files or succeeded"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
