# Draws adhroll-report's speed_vs_error.dat as speed_vs_error.png; adhroll-report runs it as
#   gnuplot -e "datafile='DIR/speed_vs_error.dat'; outfile='DIR/speed_vs_error.png'; floor_ns=3.6; machine='CPU; ISA'" bench/speed_vs_error.gp
# floor_ns: the bare cubic Hermite lookup timed in the same run, drawn as a reference line in every panel.
# machine: the CPU and the hot paths' clone, printed under the title.
# Blocks (index): 0/1 asperity, all points, scalar/batch; 2 p0bar = 0.1 slice, scalar; 3/4 asperity, typical
# points, scalar/batch; 5 cylinder P(c); 6 cylinder inverse. Columns: max normalized error, ns per call,
# label, a factor on y for the label (alternating, so that neighbours do not overlap). A zero error (the exact model's) is drawn at 1e-12.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 2100,750 font "Sans,10" noenhanced
} else {
  set terminal png size 2100,750
}
set output outfile
set multiplot layout 1,3 title "adhroll: ns per call against max normalized error (log-log). Tables labelled lambda step/octave degree, * = shipped default; the exact model is drawn at 1e-12 (its error is 0); dashed: the floor.\n".machine
set logscale xy
set format x "%.0e"
set format y "%g"
set grid
set xlabel "max normalized error against the exact model"
set ylabel "ns per call"
set key top right box opaque
set xrange [1e-13:1e2]
set offsets 0, 0, graph 0.15, graph 0.15

floor_title = sprintf("floor: bare cubic Hermite lookup, %.2f ns", floor_ns)
set title "asperity q^l, a^l: all points (hard cases over-represented)"
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" title floor_title, \
     datafile index 0 using 1:2 with points pt 7 ps 1.6 lc rgb "#1f77b4" title "scalar", \
     datafile index 0 using 1:($2*$4):3 with labels center font ",9" notitle, \
     datafile index 1 using 1:2 with points pt 6 ps 1.8 lw 2 lc rgb "#d62728" title "batch"

set title "asperity q^l, a^l: typical points; naive bilinear on the p0bar = 0.1 slice"
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" title floor_title, \
     datafile index 3 using 1:2 with points pt 7 ps 1.6 lc rgb "#1f77b4" title "scalar", \
     datafile index 3 using 1:($2*$4):3 with labels center font ",9" notitle, \
     datafile index 4 using 1:2 with points pt 6 ps 1.8 lw 2 lc rgb "#d62728" title "batch", \
     datafile index 2 using 1:2 with points pt 5 ps 1.4 lc rgb "#2ca02c" title "p0bar = 0.1 slice, scalar", \
     datafile index 2 using 1:($2*$4):3 with labels center font ",9" tc rgb "#2ca02c" notitle

set title "Fig. 4 cylinder (gammabar 0.01, p0bar 0.1, rho/R 0.01, N 5000)"
set yrange [1:1e7]
set ylabel "ns per call (P(c): one load sum; inverse: one solve for all roots)"
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" title floor_title, \
     datafile index 5 using 1:2 with points pt 7 ps 1.6 lc rgb "#1f77b4" title "P(c)", \
     datafile index 5 using 1:($2*$4):3 with labels center font ",9" notitle, \
     datafile index 6 using 1:2 with points pt 9 ps 1.6 lc rgb "#9467bd" title "inverse P(c) = P", \
     datafile index 6 using 1:($2*$4):3 with labels center font ",9" tc rgb "#9467bd" notitle
unset multiplot
