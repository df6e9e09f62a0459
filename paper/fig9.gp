# Fig. 9 (beyond the paper): the rolling-resistance coefficient mu_r = M/(P R) against the load P, on Fig. 4's
# cylinder, along every branch of P(c) with P > 0 (docs/model.md §7: M is the moment of the hysteresis loss of the
# asperities that cycle). The single-level moment saturates at N dw/(2 pi) once every asperity on the arc
# cycles, so there mu_r falls as 1/P (slope -1); Gaussian heights let fewer asperities cycle at small c.
# `adhroll-figures --out DIR` writes DIR/fig9.csv (paper/figures.hpp, Fig9Data) and runs this script:
#   gnuplot -e "csv='DIR/fig9.csv'; png='DIR/fig9.png'; terminal='pngcairo'; rho=0.01; N=5000; ..." fig9.gp
# Numbers: rho = rho/R, N, p0 = p0/E*, P_max (the sweep's end), sigma (sigma/R of the Gaussian case), load (the
# paper's P) and mu_at_load (single-level mu_r there). CSV columns: case, gamma/(p0 rho), sigma/R, c/R,
# P/(E* R^2), M/(E* R^3), mu_r (nan where P <= 0).
if (!exists("terminal")) terminal = strstrt(GPVAL_TERMINALS, "pngcairo") > 0 ? "pngcairo" : "png"
if (terminal eq "pngcairo") {
  set terminal pngcairo size 1100,720 enhanced font 'Sans,13' linewidth 1.2
} else {
  set terminal png size 1100,720 enhanced
}
set encoding utf8
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'load P/(E^* R^2) per row'
set ylabel '{/Symbol m}_r = M/(P R)'
set xrange [1e-7:P_max]
set title sprintf("Fig. 9: rolling resistance against the load  ({/Symbol r}/R = %g, N = %d, p_0/E^* = %g)", rho, N, p0)
set key top right box opaque font ',12'
set arrow 1 from load, graph 0 to load, graph 1 nohead dt 2 lc rgb '#888888'
set label 1 sprintf("the paper's load: {/Symbol m}_r = %.3g", mu_at_load) at load, graph 0.06 right offset -0.8,0 font ',11'
plot csv skip 1 using 5:(strcol(1) eq 'adhesion' && $5 > 0 ? $7 : NaN) with lines lw 3 lc rgb '#b22222' title '{/Symbol g}/(p_0{/Symbol r}) = 0.01, single-level heights', \
  '' skip 1 using 5:(strcol(1) eq 'gaussian' && $5 > 0 ? $7 : NaN) with lines lw 2 dt 2 lc rgb '#2e8b57' title sprintf('the same, Gaussian heights {/Symbol s}/R = %g', sigma), \
  '' skip 1 using 5:(strcol(1) eq 'weaker_adhesion' && $5 > 0 ? $7 : NaN) with lines lw 3 lc rgb '#1f4e9c' title '{/Symbol g}/(p_0{/Symbol r}) = 0.001, single-level heights'
