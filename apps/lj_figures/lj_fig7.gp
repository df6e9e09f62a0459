# The paper's Fig. 7 under both laws (docs/model.md §15), from `adhroll-lj-figures`:
#   gnuplot -e "csv='DIR/lj_fig7.csv'; png='DIR/lj_fig7.png'" lj_fig7.gp
# CSV columns: rho_over_R, gamma_over_p0R, gamma_bar, mu, M_md, M_lj (M/(E* R^3) per row; p0/E* = 0.1, N = 1e4,
# single-level heights with every asperity past c^r).
set terminal pngcairo size 1200,700 enhanced font 'Sans,12' linewidth 1.2
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set key top left box opaque
set title "Fig. 7 under both laws: rolling-resistance moment against the work of adhesion at fixed p_0 (p_0/E^* = 0.1, N = 10^4)" font ',13'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel '{/Symbol g}/(p_0 R)'
set ylabel 'M/(E^* R^3)'
set yrange [1e-12:*]
plot csv every ::1 using ($1 == 0.01 ? $2 : 1/0):5 with lines lw 2 lc rgb '#1f77b4' title 'Maugis-Dugdale, {/Symbol r}/R = 0.01', \
     csv every ::1 using ($1 == 0.012 ? $2 : 1/0):5 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'Maugis-Dugdale, {/Symbol r}/R = 0.012', \
     csv every ::1 using ($1 == 0.01 ? $2 : 1/0):($6 > 0 ? $6 : 1/0) with lines lw 2 lc rgb '#d62728' title 'Lennard-Jones, {/Symbol r}/R = 0.01', \
     csv every ::1 using ($1 == 0.012 ? $2 : 1/0):($6 > 0 ? $6 : 1/0) with lines lw 2 dt 2 lc rgb '#d62728' title 'Lennard-Jones, {/Symbol r}/R = 0.012'
