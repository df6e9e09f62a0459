# One cycle: a sphere driven by fix move through one approach-withdrawal cycle (examples/lammps/in.cycle).
# The dumped force follows adhroll's exact curve (to 1e-10 with model exact, to the table's 1e-7 normalized
# accuracy by default) and the loop area equals dw within the time-step bound the checker states.
source "$(dirname "$0")/common.sh"
MODEL=$1
if [ "$MODEL" = exact ]; then TOL_EXACT=1e-10; else TOL_EXACT=1e-7; fi
# W (J/m^2) and the cycle's lowest c/r; with P0 = 1e8 Pa, E* = 1e9 Pa, r = 1e-5 m: W/(P0 r) = 0.01 (lambda 1.13,
# the loop reaches the contact branch) and 0.1 (lambda 0.52, the loop lies on the no-contact branch).
for case in "10.0 -0.03" "100.0 -0.15"; do
  set -- $case
  run_lammps 1 log.lammps -in "$EXAMPLES/in.cycle" -var model "$MODEL" -var W "$1" -var cmin "$2" -var n 10000 \
    -var out cycle.dump
  "$CHECK" cycle --dump cycle.dump --work "$1" --cohesion 1.0e8 --modulus 1.0e9 --model "$MODEL" \
    --tol-exact "$TOL_EXACT" --tol-same 1e-12 --loss "$(printed log.lammps ADHROLL_LOSS)"
done
