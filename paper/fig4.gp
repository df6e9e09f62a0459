# Fig. 4 of Goryacheva & Makhovskaya (2007): the mean pressure per asperity along the contact, with and
# without adhesion. `adhroll-figures --out DIR` writes DIR/fig4.csv (paper/figures.hpp, Fig4Data) and runs
# this script with its numbers (paper/output.cpp):
#   gnuplot -e "csv='DIR/fig4.csv'; png='DIR/fig4.png'; terminal='pngcairo'; load = 1.25e-4; ..." fig4.gp
# Numbers (R units): load = P/(E* R^2), rho = rho/R, N; the plotted states' c/R and counts N^r, N^l, with
# adhesion (A_c, A_Nr, A_Nl) and without (B_c, B_Nr, B_Nl).
# CSV columns: case, gamma/(p0 rho), index, side, x/R, c/R, q/(E* R^2), q/(l^2 E*), a/R.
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

e = floor(log10(abs(load)))
set title sprintf("Fig. 4: mean pressure per asperity at P/(E^*R^2) = %.3g×10^{%d}\n{/*0.9 {/Symbol r}/R = %g, N = %d, p_0/E^* = 0.1, l/R = 2{/Symbol p}/N; first root of P(c) = P}", \
  load / 10.0**e, e, rho, N)
set xlabel 'x_i/R  (rolling direction  {/Symbol \256};  x > 0 approaching, x < 0 leaving)'
set ylabel 'q_i/(l^2 E^*)'
set key top left font ',11'
set xzeroaxis lt -1 lw 1
set offsets graph 0.03, graph 0.03, graph 0.2, graph 0.05
plot csv skip 1 using 5:(strcol(1) eq 'adhesion' ? $8 : NaN) with linespoints pt 7 ps 0.6 lw 2 lc rgb '#b22222' \
    title sprintf('1: adhesion, {/Symbol g}/(p_0{/Symbol r}) = 0.01  (c/R = %.4g, N^r = %d, N^l = %d)', A_c, A_Nr, A_Nl), \
  '' skip 1 using 5:(strcol(1) eq 'no_adhesion' ? $8 : NaN) with linespoints pt 6 ps 0.6 lw 2 lc rgb '#1f4e9c' \
    title sprintf('2: no adhesion, {/Symbol g}/(p_0{/Symbol r}) = 10^{-9}  (c/R = %.4g, N^r = %d, N^l = %d)', B_c, B_Nr, B_Nl)
