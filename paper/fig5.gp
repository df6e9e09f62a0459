# Fig. 5 of Goryacheva & Makhovskaya (2007): the contact areas against the load, with and without adhesion, and
# (beyond the paper) the adhesive case with Gaussian asperity heights, whose expected areas are single smooth
# curves. Left: the nominal and the real area on one logarithmic axis, so that S_r >> S_n shows. Right: their
# ratio S_r/S_n with the model's validity limit marked: separate contact spots need a <= l/2 (docs/model.md §9,
# warning spots_overlap), and spots of radius l/2 on every interacting asperity give S_r/S_n = pi/4; above 1
# the real area exceeds the nominal one, which separate spots cannot do.
# `adhroll-figures --out DIR` writes DIR/fig5.csv (paper/figures.hpp, Fig5Data), DIR/fig5_gaussian.csv
# (Fig5Gaussian: c/R, P/(E* R^2), S_n/R^2, S_r/R^2, N^r, N^l, expectations; its path in csv_gauss, its
# sigma/R in sigma) and runs this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig5.csv'; png='DIR/fig5.png'; terminal='pngcairo'; rho = 0.01; ..." fig5.gp
# Numbers (R units): rho = rho/R, N; P_max (the sweep's end), P_min (the least load with contact, with
# adhesion); S_max[k] (k = 1: S_n, 2: S_r, the largest area) and S_zoom[k] (unused here).
# CSV columns: case, piece (0: no contact; then one id per fixed set of asperities), c/R, P/(E* R^2),
# S_n/R^2, S_r/R^2, N^r, N^l.
if (!exists("terminal")) terminal = strstrt(GPVAL_TERMINALS, "pngcairo") > 0 ? "pngcairo" : "png"
if (terminal eq "pngcairo") {
  set terminal pngcairo size 1500,640 enhanced font 'Sans,13' linewidth 1.2
} else {
  set terminal png size 1500,640 enhanced
}
set encoding utf8
set output png
set datafile separator ','
set grid lc rgb '#dddddd'

decade(v) = floor(log10(abs(v)))
eP = decade(P_max)
fP = 10.0**(-eP)
P_lo = P_min < -0.05 * P_max ? P_min : -0.05 * P_max
# piece(case): true on the rows of `case` with contact, false on the first row of each piece, so that `with
# lines` breaks at each jump of P(c) (an asperity enters).
last = -1
piece(case) = (new = column(2) != last, last = column(2), strcol(1) eq case && column(2) > 0 && !new)
pos(v) = v > 0 ? v : NaN
set multiplot title sprintf('Fig. 5: contact areas per row against the load  ({/Symbol r}/R = %g, N = %d, p_0/E^* = 0.1)', rho, N) font ',15'
set xlabel sprintf('10^{%d} × P/(E^* R^2)', -eP)
set xrange [1.15 * P_lo * fP:P_max * fP]
set xzeroaxis lt -1
set logscale y
set format y '10^{%L}'

set lmargin at screen 0.07; set rmargin at screen 0.48; set bmargin at screen 0.12; set tmargin at screen 0.86
set title 'nominal S_n = l^2 (1 + N^r + N^l) and real S_r = {/Symbol p} {/Symbol S} a_i^2'
set ylabel 'S/R^2'
set yrange [0.2 * S_max[1] / 20:2 * S_max[2]]
set key bottom right font ',11' box opaque
plot csv skip 1 using ($4*fP):(piece('adhesion') ? pos($6) : NaN) with lines lw 3 lc rgb '#b22222' title 'S_r, adhesion {/Symbol g}/(p_0{/Symbol r}) = 0.01', \
  '' skip 1 using ($4*fP):(piece('no_adhesion') ? pos($6) : NaN) with lines lw 3 lc rgb '#1f4e9c' title 'S_r, no adhesion (10^{-9})', \
  '' skip 1 using ($4*fP):(piece('adhesion') ? pos($5) : NaN) with lines lw 2 dt 3 lc rgb '#b22222' title 'S_n, adhesion', \
  '' skip 1 using ($4*fP):(piece('no_adhesion') ? pos($5) : NaN) with lines lw 2 dt 3 lc rgb '#1f4e9c' title 'S_n, no adhesion', \
  csv_gauss skip 1 using ($2*fP):(pos($4)) with lines lw 2 dt 2 lc rgb '#2e8b57' title sprintf('S_r, Gaussian heights {/Symbol s}/R = %g', sigma)

set lmargin at screen 0.57; set rmargin at screen 0.98
set title 'S_r/S_n against the validity limit'
set ylabel 'S_r/S_n'
set yrange [0.1:200]
limit = pi / 4
set object 1 rectangle from graph 0, first limit to graph 1, graph 1 behind fc rgb '#fbe3e3' fs solid 1.0 noborder
set arrow 1 from graph 0, first limit to graph 1, first limit nohead lw 2 lc rgb '#444444'
set arrow 2 from graph 0, first 1 to graph 1, first 1 nohead lw 1 dt 2 lc rgb '#444444'
set label 1 '{/Symbol p}/4: every spot as wide as half the pitch (a = l/2), the validity limit' at graph 0.03, first limit * 0.8 font ',11'
set label 2 'above: the spots overlap, the asperities interact (outside the model)' at graph 0.03, first 120 font ',11'
set label 3 'S_r = S_n' at graph 0.03, first 1.4 font ',11'
set key bottom right font ',11' box opaque
plot csv skip 1 using ($4*fP):(piece('adhesion') && $5 > 0 ? $6/$5 : NaN) with lines lw 3 lc rgb '#b22222' title 'adhesion', \
  '' skip 1 using ($4*fP):(piece('no_adhesion') && $5 > 0 ? $6/$5 : NaN) with lines lw 3 lc rgb '#1f4e9c' title 'no adhesion', \
  csv_gauss skip 1 using ($2*fP):($3 > 0 && $4 > 0 ? $4/$3 : NaN) with lines lw 2 dt 2 lc rgb '#2e8b57' title 'Gaussian heights (expectations)'
unset multiplot
