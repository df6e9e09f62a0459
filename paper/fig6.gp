# Fig. 6 of Goryacheva & Makhovskaya (2007): the rolling-resistance moment against the gap d = -c, with
# single-level and with Gaussian asperity heights. `adhroll-figures --out DIR` writes DIR/fig6.csv
# (paper/figures.hpp, Fig6Data) and runs this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig6.csv'; png='DIR/fig6.png'; terminal='pngcairo'; gamma = 0.1; ..." fig6.gp
# Numbers: gamma = gamma/(p0 rho), p0 = p0/E*, rho = rho/R, N, sigma = sigma/R; c_r = c^r/R; M_sat = N dw/(2 pi)
# (M/(E* R^3)); d_min, d_max: the plotted range of d/R.
# CSV columns: d/R, c/R, M/(E* R^3) single-level, M/(E* R^3) Gaussian.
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

e = floor(log10(abs(M_sat)))
fM = 10.0**(-e)
set title sprintf("Fig. 6: rolling-resistance moment per row against the gap d = -c\n{/*0.9 {/Symbol g}/(p_0{/Symbol r}) = %g, p_0/E^* = %g, {/Symbol r}/R = %g, N = %d}", gamma, p0, rho, N)
set xlabel 'd/R = -c/R   (gap between the cylinder and the half-space)'
set ylabel sprintf('10^{%d} × M/(E^* R^3)', -e)
set xrange [d_min:d_max]
set yrange [-0.04 * M_sat * fM:1.22 * M_sat * fM]
set key top right font ',11'
set arrow from -c_r, graph 0 to -c_r, graph 1 nohead dt 3 lc rgb '#555555'
set label 'd = -c^r' at -c_r, graph 0.25 offset 0.5,0 font ',10'
set label sprintf('saturation N{/Symbol D}w/(2{/Symbol p}) = %.4g E^*R^3', M_sat) at graph 0.03, first M_sat * fM offset 0,0.8 font ',10'
plot csv skip 1 using 1:($3*fM) with lines lw 3 lc rgb '#b22222' title '1: single-level heights, N_1 = N for c ≥ c^r', \
  '' skip 1 using 1:($4*fM) with lines lw 3 dt (8,4) lc rgb '#1f4e9c' \
    title sprintf('2: Gaussian heights, {/Symbol s}/R = %g, N_1 = N {/Symbol F}((c - c^r)/{/Symbol s})', sigma)
