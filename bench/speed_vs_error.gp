# Draws adhroll-report's speed_vs_error.dat as speed_vs_error.png; adhroll-report runs it as
#   gnuplot -e "datafile='DIR/speed_vs_error.dat'; outfile='DIR/speed_vs_error.png'; floor_ns=3.6;
#               machine='CPU; ISA'; ntables=4; table1='table, step 0.3, degree 8'; ..." bench/speed_vs_error.gp
# floor_ns: the bare cubic Hermite lookup timed in the same run, drawn as a reference line in every panel.
# machine: the CPU and the hot paths' clone, printed under the title. table1..table<ntables>: the tables' legend
# entries, coarse to fine (colours 2, 3, ...).
# Blocks (index): 0/1 asperity, all points, scalar/batch; 2 p0bar = 0.1 slice, scalar; 3/4 asperity, typical
# points, scalar/batch; 5 cylinder P(c); 6 cylinder inverse. Columns: max normalized error, ns per call, label,
# colour (a line type below), whether the label is drawn. The tables' points cluster, so they carry no text:
# the legend under the panels names each by its colour, and the marker says scalar, batch or slice. A zero
# error (the exact model's) is drawn at 1e-12.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 2100,860 font "Sans,13" noenhanced
} else {
  set terminal png size 2100,860
}
set output outfile
# Colours: 1 the exact model; 2.. the tables, coarse to fine; 8 no binding, 9 pchip, 10 bilinear.
set linetype 1 lc rgb "#000000"
set linetype 2 lc rgb "#9467bd"
set linetype 3 lc rgb "#17becf"
set linetype 4 lc rgb "#d62728"
set linetype 5 lc rgb "#1f77b4"
set linetype 6 lc rgb "#bcbd22"
set linetype 7 lc rgb "#8c564b"
set linetype 8 lc rgb "#e377c2"
set linetype 9 lc rgb "#7f7f7f"
set linetype 10 lc rgb "#2ca02c"
set multiplot title "adhroll: ns per call against max normalized error (log-log); the exact model is drawn at 1e-12 (its error is 0); dashed: the floor\n".machine
set logscale xy
set format x "1e%L"
set format y "%g"
set grid
set xlabel "max normalized error against the exact model"
set ylabel "ns per call"
set xrange [1e-13:1e2]
set offsets 0, 0, graph 0.1, graph 0.1
set key top right box opaque font ",12" spacing 1.2
# Labels right of their points, or left of them near the right edge.
label_r(x) = strcol(5) eq "1" && x < 1e-3 ? strcol(3) : ""
label_l(x) = strcol(5) eq "1" && x >= 1e-3 ? strcol(3) : ""
floor_title = sprintf("floor: bare cubic Hermite lookup, %.2f ns", floor_ns)

# Three panels above a strip for the colour legend, which serves all of them.
set size 0.333, 0.8
set origin 0.0, 0.12
set title "asperity q^l, a^l: all points (hard cases over-represented)"
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" title floor_title, \
     keyentry with points pt 7 ps 1.8 lc rgb "#555555" title "scalar call", \
     keyentry with points pt 6 ps 2 lw 2 lc rgb "#555555" title "batch call", \
     datafile index 0 using 1:2:4 with points pt 7 ps 1.8 lc variable notitle, \
     datafile index 1 using 1:2:4 with points pt 6 ps 2.2 lw 2 lc variable notitle, \
     datafile index 0 using 1:2:(label_r($1)) with labels left offset 1.3,0 font ",12" notitle, \
     datafile index 0 using 1:2:(label_l($1)) with labels right offset -1.3,0 font ",12" notitle

set origin 0.333, 0.12
set title "asperity q^l, a^l: typical points; the p0bar = 0.1 slice"
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" notitle, \
     keyentry with points pt 7 ps 1.8 lc rgb "#555555" title "scalar call", \
     keyentry with points pt 6 ps 2 lw 2 lc rgb "#555555" title "batch call", \
     keyentry with points pt 5 ps 1.6 lc rgb "#555555" title "p0bar = 0.1 slice, scalar", \
     datafile index 3 using 1:2:4 with points pt 7 ps 1.8 lc variable notitle, \
     datafile index 4 using 1:2:4 with points pt 6 ps 2.2 lw 2 lc variable notitle, \
     datafile index 2 using 1:2:4 with points pt 5 ps 1.6 lc variable notitle, \
     datafile index 3 using 1:2:(label_r($1)) with labels left offset 1.3,0 font ",12" notitle, \
     datafile index 3 using 1:2:(label_l($1)) with labels right offset -1.3,0 font ",12" notitle, \
     datafile index 2 using 1:2:(label_r($1)) with labels left offset 1.3,0 font ",12" notitle, \
     datafile index 2 using 1:2:(label_l($1)) with labels right offset -1.3,0 font ",12" notitle

set origin 0.666, 0.12
set title "Fig. 4 cylinder (gammabar 0.01, p0bar 0.1, rho/R 0.01, N 5000):\nP(c) (circles, one load sum) and its inverse (triangles, all roots)"
set yrange [1:1e7]
set ylabel "ns per call"
unset key  # the markers are named in the title, the colours in the strip below
plot floor_ns with lines dt 2 lw 2 lc rgb "#555555" notitle, \
     datafile index 5 using 1:2:4 with points pt 7 ps 1.8 lc variable notitle, \
     datafile index 6 using 1:2:4 with points pt 9 ps 1.8 lc variable notitle, \
     datafile index 5 using 1:2:($4 == 1 ? "exact: P(c)" : "") with labels left offset 1.3,0 font ",12" notitle, \
     datafile index 6 using 1:2:($4 == 1 ? "exact: inverse" : "") with labels left offset 1.3,0 font ",12" notitle

# The colour legend, in a strip of its own across the bottom.
set size 1, 0.12
set origin 0, 0
unset title; unset xlabel; unset ylabel; unset tics; unset border; unset grid; unset logscale
set xrange [0:1]; set yrange [0:1]
set key center center horizontal maxcols 4 Left reverse width 2 box opaque font ",13"
plot NaN notitle, \
     keyentry with points pt 7 ps 1.8 lc 1 title "exact model", \
     for [k = 1:ntables] keyentry with points pt 7 ps 1.8 lc (k + 1) title value(sprintf("table%d", k)), \
     keyentry with points pt 7 ps 1.8 lc 8 title "table, no binding", \
     keyentry with points pt 7 ps 1.8 lc 9 title "Boost pchip", \
     keyentry with points pt 7 ps 1.8 lc 10 title "naive bilinear"
unset multiplot
