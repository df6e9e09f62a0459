# Fig. 8 (beyond the paper; docs/model.md §8): the load of Fig. 4's cylinder averaged over the phase of its
# asperity lattice, with the band between the least and the largest load over 64 phases. Panel (a): P(c)
# over the sweep; panel (b): around the paper's load, P less the average, where the band (the lattice's own
# ripple) and the bobbing of a cylinder rolling under that load are visible.
# `adhroll-figures --out DIR` writes DIR/fig8.csv (paper/figures.hpp, Fig8Data) and runs this script with
# its numbers (paper/output.cpp): rho = rho/R, N, phases, c_r, c_top (the sweep's end), P_top (the largest
# load), band (the widest band), load (the paper's), c_bob_lo and c_bob_hi (the range of its roots over the
# phase), c_avg_root (the root of the averaged load), zoom_lo and zoom_hi (panel (b)'s range).
# CSV columns: set (sweep or zoom), c/R, P_average (the continuum integral), P_low, P_high (over the
# phases), P_phase0 (the paper's lattice), P_sampled_mean (the phases' mean), all P/(E* R^2).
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
set key box opaque font ',11'

decade(v) = floor(log10(abs(v)))
eP = decade(P_top)
fP = 10.0**(-eP)
ec = decade(c_top)
fc = 10.0**(-ec)
eb = decade(band)
fb = 10.0**(-eb)
sweep(col) = strcol(1) eq 'sweep' ? column(col) : NaN
zoom(col) = strcol(1) eq 'zoom' ? column(col) : NaN
set multiplot title sprintf('Fig. 8: the load averaged over the lattice phase  ({/Symbol r}/R = %g, N = %d, {/Symbol g}/(p_0{/Symbol r}) = 0.01, p_0/E^* = 0.1)', rho, N) font ',14'

set lmargin at screen 0.065; set rmargin at screen 0.48
set bmargin at screen 0.1; set tmargin at screen 0.86
set title '(a) P(c): the average over the phase and the paper''s lattice'
set xlabel sprintf('10^{%d} × c/R', -ec)
set ylabel sprintf('10^{%d} × P/(E^* R^2)', -eP)
set xrange [c_r * fc:c_top * fc]
set xzeroaxis lt -1
set key top left
set label 1 sprintf("at P/(E^*R^2) = %g the cylinder bobs over\nc/R = %.6g .. %.6g as it rolls", load, c_bob_lo, c_bob_hi) at graph 0.05, graph 0.6 font ',10'
plot csv skip 1 using (sweep(2)*fc):(sweep(4)*fP):(sweep(5)*fP) with filledcurves lc rgb '#f4c2c2' title sprintf('range over %d phases', phases), \
  '' skip 1 using (sweep(2)*fc):(sweep(3)*fP) with lines lw 2.5 lc rgb '#b22222' title 'average over the phase (continuum integral)', \
  '' skip 1 using (sweep(2)*fc):(sweep(6)*fP) with lines lw 0.8 lc rgb '#1f4e9c' title 'the paper''s lattice ({/Symbol f} = 0)'
unset label 1

set lmargin at screen 0.565; set rmargin at screen 0.98
set title sprintf('(b) around P/(E^*R^2) = %g: P less the average (the lattice''s ripple)', load)
set ylabel sprintf('10^{%d} × (P - P_{average})/(E^* R^2)', -eb)
set xrange [zoom_lo * fc:zoom_hi * fc]
set key top right
set object 1 rectangle from c_bob_lo * fc, graph 0 to c_bob_hi * fc, graph 1 behind fc rgb '#dddddd' fs solid 1.0 noborder
set arrow 1 from c_avg_root * fc, graph 0 to c_avg_root * fc, graph 1 nohead lw 1.5 dt 3 lc rgb '#000000'
plot csv skip 1 using (zoom(2)*fc):((zoom(4)-zoom(3))*fb):((zoom(5)-zoom(3))*fb) with filledcurves lc rgb '#f4c2c2' title 'range over the phase', \
  '' skip 1 using (zoom(2)*fc):((zoom(6)-zoom(3))*fb) with lines lw 0.8 lc rgb '#1f4e9c' title '{/Symbol f} = 0', \
  '' skip 1 using (zoom(2)*fc):((zoom(7)-zoom(3))*fb) with lines lw 1.5 dt 2 lc rgb '#2e8b57' title 'mean of the sampled phases', \
  NaN with boxes fc rgb '#dddddd' title 'grey: the roots over the phase (bobbing)', \
  NaN with lines dt 3 lc rgb '#000000' title 'dotted: the root of the averaged P'
unset multiplot
