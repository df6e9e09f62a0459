# Fig. 7 of Goryacheva & Makhovskaya (2007): the rolling-resistance moment against the work of adhesion,
# for two asperity radii. `adhroll-figures --out DIR` writes DIR/fig7.csv (paper/figures.hpp, Fig7Data) and
# runs this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig7.csv'; png='DIR/fig7.png'; terminal='pngcairo'; p0 = 0.1; ..." fig7.gp
# Numbers: p0 = p0/E*, N, c = c/R (the penetration); M_max (the larger saturation level, M/(E* R^3)); x_min,
# x_max (the plotted range of gamma/(p0 R)); per curve k = 1, 2: rho[k] = rho/R and x_sat[k] (gamma/(p0 R)
# where lambda reaches 0.65519 and the moment saturates).
# CSV columns: rho/R, gamma/(p0 R), gamma/(p0 rho), lambda, dw/(E* rho^3), M/(E* R^3).
if (!exists("terminal")) terminal = strstrt(GPVAL_TERMINALS, "pngcairo") > 0 ? "pngcairo" : "png"
if (terminal eq "pngcairo") {
  set terminal pngcairo size 1000,620 enhanced font 'Sans,12' linewidth 1.2
} else {
  set terminal png size 1000,620 enhanced
}
set encoding utf8
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set key box opaque

e = floor(log10(abs(M_max)))
fM = 10.0**(-e)
set title sprintf("Fig. 7: rolling-resistance moment per row against the work of adhesion {/Symbol g}\n{/*0.9 p_0/E^* = %g, N = %d, single-level heights at c/R = %g (above c^r)}", p0, N, c)
set xlabel '{/Symbol g}/(p_0 R)   ( = {/Symbol g}/(p_0{/Symbol r}) × {/Symbol r}/R )'
set ylabel sprintf('10^{%d} × M/(E^* R^3)', -e)
set logscale x
set format x '10^{%T}'
set xrange [x_min:x_max]
set yrange [0:1.15 * M_max * fM]
set key top left font ',11'
colour(k) = k == 1 ? '#b22222' : '#1f4e9c'
do for [k = 1:2] {
  set arrow from x_sat[k], graph 0 to x_sat[k], graph 1 nohead dt 3 lc rgb colour(k)
}
set label "right of the dotted lines {/Symbol l} ≤ 0.655:\nthe whole loop lies on the no-contact branch,\nso {/Symbol D}w/(E^*{/Symbol r}^3) no longer depends on {/Symbol g}" \
  at x_sat[2], graph 0.3 left offset 1,0 font ',10'
plot csv skip 1 using 2:(abs($1 - rho[1]) < 1e-9 ? $6*fM : NaN) with lines lw 3 lc rgb colour(1) title sprintf('1: {/Symbol r}/R = %g', rho[1]), \
  '' skip 1 using 2:(abs($1 - rho[2]) < 1e-9 ? $6*fM : NaN) with lines lw 3 dt (8,4) lc rgb colour(2) title sprintf('2: {/Symbol r}/R = %g', rho[2])
