# Damping and the tangential spring of pair_style adhroll (inputs/in.pair_friction): an approach at constant speed
# with normal damping, then sliding at constant speed; the dumped forces follow the documented rule, replayed
# from the dumped positions and velocities. The same path without the keywords has no damping and no tangential
# force at all: the force is the Maugis-Dugdale normal force alone.
source "$(dirname "$0")/common.sh"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
MAT=(--work 0.08 --cohesion 2.7e8 --modulus "$ESTAR")
run_lammps 1 log.lammps -in "$INPUTS/in.pair_friction" -var out friction.dump
"$CHECK" pair-friction --dump friction.dump "${MAT[@]}" --damping 1.0e6 --kt 200 --gt 1.0e6 --mu 0.3 --dt 1.0e-9
run_lammps 1 log0.lammps -in "$INPUTS/in.pair_friction" -var out plain.dump -var plain 1
"$CHECK" pair-friction --dump plain.dump "${MAT[@]}" --damping 0 --kt 0 --gt 0 --mu 0 --dt 1.0e-9
