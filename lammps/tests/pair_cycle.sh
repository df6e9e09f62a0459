# Two spheres through one cycle under pair_style adhroll (examples/lammps/in.pair_cycle): the dumped normal
# force follows the exact curve at R_eff (to 1e-10 with model exact, to the table's 1e-7 normalized accuracy
# by default), the loop area equals dw, and compute pair's cumulative loss equals dw E* R_eff^3.
source "$(dirname "$0")/common.sh"
MODEL=$1
if [ "$MODEL" = exact ]; then TOL_EXACT=1e-10; else TOL_EXACT=1e-7; fi
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')  # youngs 3.4e9 poisson 0.34, two spheres
run_lammps 1 log.lammps -in "$EXAMPLES/in.pair_cycle" -var model "$MODEL" -var out cycle.dump
"$CHECK" pair-cycle --dump cycle.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --model "$MODEL" \
  --tol-exact "$TOL_EXACT" --tol-same 1e-12 --loss "$(printed log.lammps ADHROLL_LOSS)"
