# Fig. 3 of Goryacheva & Makhovskaya (2007): the force on one Maugis-Dugdale asperity against its
# penetration, approach and withdrawal branches, two panels (a) and (b). `adhroll-figures --out DIR` writes
# DIR/fig3.csv (paper/figures.hpp, Fig3Panel) and runs this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig3.csv'; png='DIR/fig3.png'; terminal='pngcairo'; array gamma[2] = [...]; ..." fig3.gp
# Per panel k = 1, 2 (arrays, rho units): gamma = gamma/(p0 rho), p0 = p0/E*, lambda; the plotted range
# c_min..c_max; c_r, c_l (jump-in, jump-out); dw (loss per cycle); q_mid (q^l at the middle of [c^l, c^r],
# where the loss label points); landing_q (q just after the jump-in); onset_c, onset_q (where contact begins).
# CSV columns: panel (a|b), series (curve|approach|withdrawal|loss), c, q, a, branch, stable.
if (!exists("terminal")) terminal = strstrt(GPVAL_TERMINALS, "pngcairo") > 0 ? "pngcairo" : "png"
if (terminal eq "pngcairo") {
  set terminal pngcairo size 1400,720 enhanced font 'Sans,12' linewidth 1.2
} else {
  set terminal png size 1400,720 enhanced
}
set encoding utf8
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set key box opaque

set multiplot title 'Fig. 3: force on one Maugis-Dugdale asperity against its penetration (approach and withdrawal branches)' font ',14'
sel(p,s) = strcol(1) eq p && strcol(2) eq s
set xlabel 'c/{/Symbol r}   (penetration; > 0 pressed in)'
set ylabel 'q/(E^* {/Symbol r}^2)   (> 0 compressive)'
unset key
set offsets 0, 0, graph 0.1, graph 0.04
set format y '%.3f'
set size 0.5, 0.82
do for [k = 1:2] {
  p = word("a b", k)
  # The loss label sits right of c^r and points into the shaded area at its middle.
  lx = c_r[k] + 0.08 * (c_max[k] - c_min[k])
  ly = 0.75 * landing_q[k]
  set origin (k == 1 ? 0 : 0.5), 0.11
  unset arrow; unset label
  set title sprintf('(%s) {/Symbol g}/(p_0{/Symbol r}) = %g, p_0/E^* = %g, {/Symbol l} = %.3f', p, gamma[k], p0[k], lambda[k])
  set xrange [c_min[k]:c_max[k]]
  set arrow from c_r[k], graph 0 to c_r[k], graph 1 nohead dt 3 lc rgb '#1f4e9c'
  set arrow from c_l[k], graph 0 to c_l[k], graph 1 nohead dt 3 lc rgb '#b22222'
  set label 'c^r' at c_r[k], graph 0.96 offset 0.4,0 tc rgb '#1f4e9c'
  set label 'c^l' at c_l[k], graph 0.96 offset -2.0,0 tc rgb '#b22222'
  set label sprintf('{/Symbol D}w = %.3g E^*{/Symbol r}^3', dw[k]) at lx, ly left front font ',11'
  set arrow from lx, ly to 0.5 * (c_l[k] + c_r[k]), 0.7 * q_mid[k] head size screen 0.01,20 lw 1.5 front
  set label 'onset of contact' at onset_c[k], onset_q[k] point pt 7 ps 1.3 lc rgb '#2a9d8f' offset 1,-0.8 front font ',10'
  plot csv skip 1 using 3:(sel(p,'loss') ? $4 : NaN) with filledcurves y1=0 fs transparent solid 0.35 noborder lc rgb '#f4a261', \
    '' skip 1 using 3:(sel(p,'curve') ? $4 : NaN) with lines lw 1.2 lc rgb '#000000', \
    '' skip 1 using 3:(sel(p,'withdrawal') ? $4 : NaN) with lines lw 5 lc rgb '#b22222', \
    '' skip 1 using 3:(sel(p,'approach') ? $4 : NaN) with lines lw 2.5 dt (8,4) lc rgb '#1f4e9c', \
    '' skip 1 using 3:(sel(p,'curve') && strcol(6) eq 'no_contact' ? $4 : NaN) with lines lw 2 lc rgb '#2a9d8f'
}
# The legend: a full-width strip below both panels (its curves lie outside its empty range).
set origin 0, 0
set size 1, 0.12
unset title; unset xlabel; unset ylabel; unset tics; unset border
unset arrow; unset label; set offsets 0, 0, 0, 0
set xrange [0:1]; set yrange [0:1]
set key center center horizontal maxrows 2 font ',11' spacing 1.2 width 2 box opaque
plot '+' using 1:(2):(3) with filledcurves fs solid 0.5 noborder lc rgb '#f4a261' title '{/Symbol D}w: loss per approach-withdrawal cycle', \
  2 with lines lw 1.2 lc rgb '#000000' title 'equilibrium curve (thin black alone: unstable)', \
  2 with lines lw 2 lc rgb '#2a9d8f' title 'no-contact part of the curve (a = 0)', \
  2 with lines lw 5 lc rgb '#b22222' title 'withdrawal q^l (jump-out at c^l)', \
  2 with lines lw 2.5 dt (8,4) lc rgb '#1f4e9c' title 'approach q^r (jump-in at c^r)'
unset multiplot
