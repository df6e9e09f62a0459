# Fig. 5 of Goryacheva & Makhovskaya (2007): the nominal and real contact areas against the load, with and
# without adhesion, each panel with an inset on the negative loads; beside them (beyond the paper) the
# adhesive case with Gaussian asperity heights, whose expected areas are single smooth curves.
# `adhroll-figures --out DIR` writes DIR/fig5.csv (paper/figures.hpp, Fig5Data), DIR/fig5_gaussian.csv
# (Fig5Gaussian: c/R, P/(E* R^2), S_n/R^2, S_r/R^2, N^r, N^l, expectations; its path in csv_gauss, its
# sigma/R in sigma) and runs this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig5.csv'; png='DIR/fig5.png'; terminal='pngcairo'; rho = 0.01; ..." fig5.gp
# Numbers (R units): rho = rho/R, N; P_max (the sweep's end), P_min (the least load with contact, with
# adhesion); per panel k (1: S_n, 2: S_r) S_max[k] (the largest area) and S_zoom[k] (the largest area, with
# adhesion, at P <= -P_min/4: the inset's height).
# CSV columns: case, piece (0: no contact; then one id per fixed set of asperities), c/R, P/(E* R^2),
# S_n/R^2, S_r/R^2, N^r, N^l.
if (!exists("terminal")) terminal = strstrt(GPVAL_TERMINALS, "pngcairo") > 0 ? "pngcairo" : "png"
if (terminal eq "pngcairo") {
  set terminal pngcairo size 1400,620 enhanced font 'Sans,12' linewidth 1.2
} else {
  set terminal png size 1400,620 enhanced
}
set encoding utf8
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set key box opaque

# Axes in round powers of ten (gnuplot's own exponent formats read badly at these magnitudes).
decade(v) = floor(log10(abs(v)))
eP = decade(P_max)
fP = 10.0**(-eP)
P_lo = P_min < -0.05 * P_max ? P_min : -0.05 * P_max
zoom_lo = 1.1 * P_min
zoom_hi = -0.25 * P_min
set multiplot title sprintf('Fig. 5: contact areas per row against the load  ({/Symbol r}/R = %g, N = %d, p_0/E^* = 0.1); every branch of P(c), c ascending', rho, N) font ',14'
set xzeroaxis lt -1
set arrow 1 from 0, graph 0 to 0, graph 1 nohead lc rgb '#888888'
# piece(col, case): true on the rows of `case` with contact, false on the first row of each piece, so that
# `with lines` breaks between pieces (the thick lines); the thin lines join every row, jumps included.
last = -1
piece(col, case) = (new = column(col) != last, last = column(col), strcol(1) eq case && column(col) > 0 && !new)
do for [k = 1:2] {
  col = k == 1 ? 5 : 6
  e = decade(S_max[k])
  fS = 10.0**(-e)
  x0 = k == 1 ? 0.0 : 0.5
  set lmargin at screen x0 + 0.065; set rmargin at screen x0 + 0.48
  set bmargin at screen 0.1; set tmargin at screen 0.86
  set title (k == 1 ? 'nominal area S_n = l^2 (1 + N^r + N^l)' : 'real area S_r = {/Symbol p} {/Symbol S} a_i^2  (legend: left)')
  set xlabel sprintf('10^{%d} × P/(E^* R^2)', -eP)
  set ylabel sprintf('10^{%d} × %s/R^2', -e, k == 1 ? 'S_n' : 'S_r')
  set xrange [1.15 * P_lo * fP:P_max * fP]
  set yrange [0:(k == 1 ? 1.2 : 1.45) * S_max[k] * fS]
  if (k == 1) { set key top left font ',11' } else { unset key }  # one legend serves both panels
  plot csv skip 1 using ($4*fP):(piece(2, 'adhesion') ? column(col)*fS : NaN) with lines lw 3 lc rgb '#b22222' title '1: adhesion, {/Symbol g}/(p_0{/Symbol r}) = 0.01', \
    '' skip 1 using ($4*fP):(strcol(1) eq 'adhesion' && $2 > 0 ? column(col)*fS : NaN) with lines lw 0.7 lc rgb '#b22222' title 'thin: jumps of P(c) (an asperity enters)', \
    '' skip 1 using ($4*fP):(piece(2, 'no_adhesion') ? column(col)*fS : NaN) with lines lw 3 lc rgb '#1f4e9c' title '2: no adhesion, {/Symbol g}/(p_0{/Symbol r}) = 10^{-9}', \
    '' skip 1 using ($4*fP):(strcol(1) eq 'no_adhesion' && $2 > 0 ? column(col)*fS : NaN) with lines lw 0.7 lc rgb '#1f4e9c' notitle, \
    csv_gauss skip 1 using ($2*fP):(column(col - 2)*fS) with lines lw 2 dt 2 lc rgb '#2e8b57' title sprintf('3: adhesion, Gaussian heights {/Symbol s}/R = %g (expectations)', sigma)
  # Inset: the negative loads, where the curve turns back (two states at one P) and jumps at each entry.
  ix0 = k == 1 ? x0 + 0.29 : x0 + 0.11
  iy0 = k == 1 ? 0.18 : 0.5
  set lmargin at screen ix0; set rmargin at screen ix0 + 0.17
  set bmargin at screen iy0; set tmargin at screen iy0 + 0.29
  set title 'zoom: contact at P < 0' font ',10' offset 0,-0.5
  unset xlabel; unset ylabel
  set tics font ',9'
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb 'white' fs solid 1.0
  set xrange [zoom_lo * fP:zoom_hi * fP]
  set yrange [0:1.1 * S_zoom[k] * fS]
  unset key
  plot csv skip 1 using ($4*fP):(piece(2, 'adhesion') ? column(col)*fS : NaN) with lines lw 3 lc rgb '#b22222', \
    '' skip 1 using ($4*fP):(strcol(1) eq 'adhesion' && $2 > 0 ? column(col)*fS : NaN) with lines lw 0.7 lc rgb '#b22222', \
    csv_gauss skip 1 using ($2*fP):(column(col - 2)*fS) with lines lw 2 dt 2 lc rgb '#2e8b57'
  unset object 1; set tics font ',12'; set title font ',12' offset 0,0
}
unset multiplot
