# SPDX-License-Identifier: MIT
# performance.gp -- the 4x4 matrix about a line: ns per call (axisrot-bench)
# against the normwise maximum over every domain (axisrot-audit), one point
# per style and per peer, double and float side by side.  Maxima above 100
# ulps (a peer that fails a domain) are drawn at 100 with their value.
# gnuplot -e "data='F'; out='G.svg'" build-aux/performance.gp
set terminal svg size 1200,540 dynamic noenhanced font "sans,12" background rgb "white"
set output out
set datafile separator "\t"
set multiplot layout 1,2 title "The 4x4 matrix about a line: speed against accuracy (lower left is better)"
set logscale y
set yrange [0.2:200]
set xrange [0:*]
set xlabel "ns per call (median, this machine)"
set ylabel "normwise max over every audit domain (ulps)"
set grid
set key off
set offsets 0, graph 0.35, 0, 0
top = 100
name(u) = u > top ? sprintf("%s (%.0e ulps)", strcol(1), u) : strcol(1)
y(u) = u > top ? top : u
# labels fanned up and down by row, so that close points stay readable
fan(u) = y(u) * 1.35 ** ((int(column(0)) % 4) - 1.5)
do for [t in "double float"] {
	set title t
	plot data using (strcol(2) eq t ? $3 : NaN):(y($4)) with points pointtype 7 pointsize 1.2, \
	     data using (strcol(2) eq t ? $3 : NaN):(fan($4)):(name($4)) with labels left offset 1,0
}
unset multiplot
