# SPDX-License-Identifier: MIT
# accuracy.gp -- normwise error against theta (axisrot-audit sweep), one
# curve per style and peer.  gnuplot -e "data='F'; out='G.svg'; type='double'" build-aux/accuracy.gp
set terminal svg size 900,600 dynamic noenhanced font "sans,12" background rgb "white"
set output out
set title sprintf("4x4 matrix about a line, %s: worst normwise error over 16 lines", type)
set logscale xy
set format x "1e%L"
set xlabel "theta (radians)"
set ylabel "normwise error (ulps, floored at 0.01)"
set yrange [0.01:*]
set grid
set key below
stats data skip 1 nooutput
n = STATS_columns
plot for [c=2:n] data using 1:(column(c) > 0.01 ? column(c) : 0.01) with linespoints pointsize 0.5 title columnhead(c)
