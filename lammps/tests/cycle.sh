# One cycle: a sphere driven by fix move through one approach-withdrawal cycle (examples/lammps/in.cycle).
# The dumped force follows adhroll's exact curve (to 1e-10 with model exact, to the table's 1e-7 normalized
# accuracy by default) and the loop area equals dw within the time-step bound the checker states.
source "$(dirname "$0")/common.sh"
MODEL=$1
if [ "$MODEL" = exact ]; then TOL_EXACT=1e-10; else TOL_EXACT=1e-7; fi
# Each case: units, W, P0, E*, r, dt, the cycle's lowest c/r, the wall's side, and LAMMPS's nktv2p for those
# units (pressure per energy/volume: 1 in si and lj; metal's bar per eV/A^3 as LAMMPS sets it).
# 1. SI, W/(P0 r) = 0.01, P0/E* = 0.1 (lambda 1.13: the loop reaches the contact branch), the lower wall.
# 2. SI, W/(P0 r) = 0.1 (lambda 0.52: the loop lies on the no-contact branch), the upper wall (facing -z).
# 3. metal units (W in eV/A^2, pressures in bar), the first case's asperity; 4. lj units, the same.
W_METAL=$(awk 'BEGIN {printf "%.17g", 0.01 * (1.0e4 / 1.6021765e6) * 100.0}')
cases=("si 10.0 1.0e8 1.0e9 1.0e-5 1.0e-9 -0.03 lo 1"
       "si 100.0 1.0e8 1.0e9 1.0e-5 1.0e-9 -0.15 hi 1"
       "metal $W_METAL 1.0e4 1.0e5 100.0 0.001 -0.03 lo 1.6021765e6"
       "lj 0.001 0.1 1.0 1.0 0.001 -0.03 lo 1")
for case in "${cases[@]}"; do
  read -r units W P0 E r dt cmin side nktv2p <<< "$case"
  plane=0.0; [ "$side" = hi ] && plane=$(awk -v r="$r" 'BEGIN {printf "%.17g", 10 * r}')
  echo "== units $units, W $W, P0 $P0, E* $E, r $r, $side wall"
  run_lammps 1 log.lammps -in "$EXAMPLES/in.cycle" -var units "$units" -var model "$MODEL" -var W "$W" -var P0 "$P0" \
    -var E "$E" -var r "$r" -var dt "$dt" -var cmin "$cmin" -var side "$side" -var n 10000 -var out cycle.dump
  "$CHECK" cycle --dump cycle.dump --work "$W" --cohesion "$P0" --modulus "$E" --nktv2p "$nktv2p" --model "$MODEL" \
    --side "$side" --plane "$plane" --tol-exact "$TOL_EXACT" --tol-same 1e-12 --loss "$(printed log.lammps ADHROLL_LOSS)"
done
