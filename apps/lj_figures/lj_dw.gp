# The loss per cycle against Tabor's mu under both laws (docs/model.md §15), from `adhroll-lj-figures`:
#   gnuplot -e "csv='DIR/lj_dw.csv'; png='DIR/lj_dw.png'" lj_dw.gp
# CSV columns: mu, lambda (= 1.157 mu), dw_lj, dw_md (both in pi w rho eps; the exact models).
set terminal pngcairo size 1200,760 enhanced font 'Sans,12' linewidth 1.2
set output png
set datafile separator ','
set grid lc rgb '#dddddd'
set key top left box opaque
set multiplot layout 2,1 title 'Loss per approach-separation cycle: Lennard-Jones against Maugis-Dugdale at {/Symbol l} = 1.157 {/Symbol m}' font ',13'
set logscale x
set xrange [0.25:10]
set xlabel "Tabor's {/Symbol m}"
set ylabel '{/Symbol D}w/({/Symbol p} w {/Symbol r e})'
set logscale y
set yrange [1e-4:*]
plot csv every ::1 using ($1):($4 > 0 ? $4 : 1/0) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'Maugis-Dugdale', \
     csv every ::1 using ($1):($3 > 0 ? $3 : 1/0) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'Lennard-Jones (none below {/Symbol m} = 0.70)'
unset logscale y
set yrange [0:1]
set ylabel '{/Symbol D}w_{LJ}/{/Symbol D}w_{MD}'
plot csv every ::1 using ($1):($3/$4) with linespoints lw 2 pt 7 lc rgb '#2ca02c' title 'ratio'
unset multiplot
