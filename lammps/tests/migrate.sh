# Migration: an attached sphere held in the hysteresis band is carried across a 2-rank decomposition, at the
# lower wall and then at the upper one (each wall's state is its own); it stays attached (on rank 0, then on
# rank 1), and its dump equals the 1-rank dump.
source "$(dirname "$0")/common.sh"
MAT=(--work 10.0 --cohesion 1.0e8 --modulus 1.0e9)
for side in lo hi; do
  echo "== the $side wall"
  run_lammps 1 log1.lammps -in "$INPUTS/in.migrate" -var side $side -var out one.dump
  run_lammps 2 log2.lammps -in "$INPUTS/in.migrate" -var side $side -var out two.dump
  "$CHECK" band --dump two.dump "${MAT[@]}" --step -1 --min 1 --need-procs --side $side --zhi 5e-5
  "$CHECK" same --a one.dump --b two.dump --ignore proc --min-frames 800
  [ "$(printed log2.lammps ADHROLL_ATTACHED)" = 1 ] || { echo "FAIL: not attached at the end on 2 ranks"; exit 1; }
  echo "attached at the end on 2 ranks"
done
