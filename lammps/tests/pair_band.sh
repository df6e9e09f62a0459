# Migration and reneighbouring under pair_style adhroll (inputs/in.pair_band): a pair attached inside the
# hysteresis band is carried across the boundary between two ranks' subdomains with the lists rebuilt every step,
# with newton_pair on and off. It stays attached with the band's adhesive force on every dumped step, also while
# its two atoms are owned by different ranks, and the 2-rank dump equals the 1-rank dump.
source "$(dirname "$0")/common.sh"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
for newton in on off; do
  echo "== newton $newton"
  run_lammps 1 log1.lammps -in "$INPUTS/in.pair_band" -var newton $newton -var out one.dump
  run_lammps 2 log2.lammps -in "$INPUTS/in.pair_band" -var newton $newton -var out two.dump
  "$CHECK" pair-band --dump two.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --from-step 4000 --need-split
  "$CHECK" same --a one.dump --b two.dump --ignore proc --min-frames 200
  [ "$(printed log2.lammps ADHROLL_ATTACHED)" = 1 ] || { echo "FAIL: not attached at the end on 2 ranks"; exit 1; }
done
