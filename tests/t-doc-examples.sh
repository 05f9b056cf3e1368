#!/bin/sh
# SPDX-License-Identifier: MIT
# t-doc-examples -- every command the hand-written docs show with its
# output ("    $ command" lines, indented, then the output lines they show)
# is run, and its output must be what the docs show: line for line, or, where
# the docs write "...", with the lines after it found in order.  Every
# "    axisrot-gen c ... -o FILE" followed by a ```c excerpt is run too, and
# the excerpt's lines must be FILE's, in order ("..." skips).  Commands run
# in a scratch directory where build/ and gen/ are the checkout's and
# axisrot-gen is build/axisrot-gen, so that the docs cannot go stale.
# Usage: tests/t-doc-examples.sh
root=$(pwd)
pass=0 fail=0
# in_order WANT GOT [missing]: the lines of WANT but "..." ones are GOT's,
# in order (exit status); with "missing", print those that are not
in_order() {
	awk -v report="${3:-}" 'NR == FNR { if ($0 !~ /^[ \t]*\.\.\.$/) want[++n] = $0; next }
		i < n && $0 == want[i + 1] { i++ }
		END { if (report) for (j = i + 1; j <= n; j++) print "  missing: " want[j]; exit i == n ? 0 : 1 }' "$1" "$2"
}
dir=$(mktemp -d /tmp/axisrot-docs.XXXXXX) || exit 1
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/bin" "$dir/work"
ln -s "$root/build/axisrot-gen" "$dir/bin/axisrot-gen"
ln -s "$root/build" "$dir/work/build"
ln -s "$root/gen" "$dir/work/gen"
for doc in README.md docs/generator.md docs/README.md; do
	[ -f "$doc" ] || continue
	# each block: its commands (a trailing \ joins the next line) into
	# N.cmd, the output shown into N.want
	rm -f "$dir"/*.cmd "$dir"/*.want "$dir"/*.where
	awk -v d="$dir" -v doc="$doc" '
		function flush() { if (n) { close(d "/" n ".cmd"); close(d "/" n ".want") } }
		/^    \$ / {
			if (!incmd) { flush(); n++; print doc ":" NR > (d "/" n ".where"); close(d "/" n ".where");
				printf "" > (d "/" n ".want") }
			line = substr($0, 7); incmd = 1
			while (line ~ /\\$/ && (getline nxt) > 0) { sub(/\\$/, "", line); sub(/^ +/, "", nxt); line = line nxt }
			print line > (d "/" n ".cmd"); next
		}
		incmd && /^    / { print substr($0, 5) > (d "/" n ".want"); next }
		{ incmd = 0 }
		END { flush() }' "$doc"
	# the commands that write a file, and the excerpt of it shown after
	awk -v d="$dir" -v doc="$doc" '
		# a block of indented command lines (not "$ ") that writes a file
		/^    [^ $]/ {
			line = substr($0, 5)
			while (line ~ /\\$/ && (getline nxt) > 0) { sub(/\\$/, "", line); sub(/^ +/, "", nxt); line = line nxt }
			if (!inblock) { cmd = ""; at = NR; file = "" }
			cmd = cmd line "\n"; inblock = 1
			if (line ~ /^axisrot-gen c .* -o /) {
				split(line, w, " "); for (i = 1; i in w; i++) if (w[i] == "-o") file = w[i + 1]
			}
			next
		}
		file != "" && /^```c$/ {
			n++; printf "%s", cmd > (d "/x" n ".cmd"); close(d "/x" n ".cmd")
			print doc ":" at > (d "/x" n ".where"); close(d "/x" n ".where")
			print file > (d "/x" n ".file"); close(d "/x" n ".file")
			printf "" > (d "/x" n ".want")
			while ((getline l) > 0 && l != "```") print l > (d "/x" n ".want")
			close(d "/x" n ".want"); file = ""; inblock = 0; next
		}
		/^$/ { inblock = 0; next }
		{ inblock = 0; file = "" }' "$doc"
	for cmd in "$dir"/x*.cmd; do
		[ -f "$cmd" ] || continue
		k=${cmd%.cmd}
		f=$(cat "$k.file")
		if (cd "$dir/work" && PATH="$dir/bin:$PATH" sh -e "$cmd") > "$k.log" 2>&1 \
		    && in_order "$k.want" "$dir/work/$f"; then
			pass=$((pass + 1))
		else
			echo "t-doc-examples: FAIL: $(cat "$k.where"): $f has not the lines the docs show:"
			in_order "$k.want" "$dir/work/$f" missing | head -5
			fail=$((fail + 1))
		fi
		rm -f "$dir/work/$f" "$dir/work/my.txt"
	done
	rm -f "$dir"/x*
	for cmd in "$dir"/*.cmd; do
		[ -f "$cmd" ] || continue
		k=${cmd%.cmd}
		(cd "$dir/work" && PATH="$dir/bin:$PATH" sh -e "$cmd") > "$k.got" 2>&1
		# "..." in what is shown: the rest must follow in order
		if grep -qx '\.\.\.' "$k.want"; then
			in_order "$k.want" "$k.got"
		else
			cmp -s "$k.want" "$k.got"
		fi && pass=$((pass + 1)) || {
			echo "t-doc-examples: FAIL: $(cat "$k.where"): the output is not what the docs show:"
			diff "$k.want" "$k.got" | head -10
			fail=$((fail + 1))
		}
	done
	rm -f "$dir/work/my.txt"
done
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
