# Restart under pair_style adhroll: 1 rank runs inputs/in.pair_band into the carrying (a pair attached in the band
# after one full cycle, its atoms on both sides of the ranks' boundary) and writes a restart file; 2 ranks read it (pair style, coefficients, every
# contact's history and the cumulative loss come from the file) and finish. The continued dump equals an
# uninterrupted 1-rank run's from the restart step on, the pair stays attached in the band (split across the
# ranks), and the cumulative loss is the same.
# The same for the rough contact (rough 5e-8 1e14): its reduced state comes from the file.
source "$(dirname "$0")/common.sh"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
for rho in 0 5e-8; do
  echo "== $([ $rho = 0 ] && echo smooth || echo "rough $rho 1e14")"
  run_lammps 1 full.lammps -in "$INPUTS/in.pair_band" -var rho $rho -var out full.dump
  run_lammps 1 write.lammps -in "$INPUTS/in.pair_band" -var rho $rho -var half 1 -var restart band.restart -var out write.dump
  run_lammps 2 read.lammps -in "$INPUTS/in.pair_band_read" -var restart band.restart -var out read.dump
  "$CHECK" same --a full.dump --b read.dump --ignore proc --from-step 5000 --min-frames 350
  rough=(); [ $rho = 0 ] || rough=(--rho $rho --density 1e14 --c-max 0.005)
  "$CHECK" pair-band --dump read.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --from-step 5000 --need-split "${rough[@]}"
  for key in ADHROLL_LOSS ADHROLL_ATTACHED; do
    a=$(printed full.lammps $key); b=$(printed read.lammps $key)
    if [ "$a" != "$b" ] || [ "$a" = 0 ]; then echo "FAIL: $key $a (uninterrupted) vs $b (restarted)"; exit 1; fi
    echo "ok  : $key $a, uninterrupted and restarted"
  done
done
