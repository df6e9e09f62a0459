# The rough contact of pair_style adhroll (examples/lammps/in.pair_rough): two rough spheres pressed, pulled back,
# rolled (sphere 1 spinning) and pulled off while rolling. The checker steps the library's reduced contact state
# (adhroll::RoughSphere::step) directly along the dumped path and requires, at every step: the normal force and
# the torques (-M w/|w| on sphere 1, the opposite on sphere 2); at the end of the rolling the steady rolling
# sphere's moment at that c; compute pair's loss after every phase; and the work done against the rolling torque
# equal to the energy dissipated while rolling. Then the spin-down below.
source "$(dirname "$0")/common.sh"
MODEL=$1
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')  # youngs 3.4e9 poisson 0.34, two spheres
run_lammps 1 log.lammps -in "$EXAMPLES/in.pair_rough" -var model "$MODEL" -var out rough.dump
# Phases (in.pair_rough's defaults): pressed to step 1000, pulled back to 1500, rolled to 3500 (steady from 2500),
# pulled back while rolling to 3750, paused to 3950, pulled off to 4700.
# Tolerances: the style and the replay evaluate the same states in other units (lengths against R units), so the
# force, the torques, the steady moment and the steady energy balance agree to rounding (1e-12; measured 2e-15,
# 8e-16, 5e-16, 2e-14). Over the whole rolling phase the memory is built up from the pulled-back disc, where the
# reduced state's moment and its jump-outs are two approximations of the same history (docs/model.md §13: 2 % of
# the steady moment right after rolling starts from a partial pull): 1 % (measured 0.76 %).
"$CHECK" pair-rough --dump rough.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --model "$MODEL" \
  --rho 5e-8 --density 1e14 --dt 1e-9 --roll-from 1500 --steady-from 2500 --roll-to 3500 \
  --loss-pulled "$(printed log.lammps ADHROLL_LOSS_PULLED)" --loss-steady "$(printed log.lammps ADHROLL_LOSS_STEADY)" \
  --loss-rolled "$(printed log.lammps ADHROLL_LOSS_ROLLED)" --loss "$(printed log.lammps ADHROLL_LOSS)" \
  --tol-force 1e-12 --tol-moment 1e-12 --tol-steady 1e-12 --tol-transient 0.01
[ "$(printed log.lammps ADHROLL_ATTACHED)" = 0 ] || { echo "FAIL: still attached at the end"; exit 1; }
echo "detached at the end"

# Spinning down (inputs/in.pair_rough_stop, once): the rolling torques slow the relative spin until it stops, never
# reverse it, and keep the angular momentum; held at rest under other torques below M (below); on 2 ranks, the pair split between them, with newton_pair on (the
# ghost's torque goes back to its owner) and off (each rank applies its own atom's), the dump equals the 1-rank one.
[ "$MODEL" = table ] || exit 0
run_lammps 1 stop1.lammps -in "$INPUTS/in.pair_rough_stop" -var out stop1.dump
"$CHECK" pair-spin-stop --dump stop1.dump
# With a weak tangential spring (MU = 1e-3) the sliding contact's torques keep acting after the stop, below M: the
# rule holds the relative spin at rest while both spins change under them.
run_lammps 1 stopmu.lammps -in "$INPUTS/in.pair_rough_stop" -var mu 1e-3 -var out stopmu.dump
"$CHECK" pair-spin-stop --dump stopmu.dump --other-torques
for newton in on off; do
  run_lammps 2 stop2.lammps -in "$INPUTS/in.pair_rough_stop" -var newton $newton -var out stop2.dump
  "$CHECK" same --a stop1.dump --b stop2.dump --ignore proc --min-frames 3000
  awk '/ITEM: TIMESTEP/ {getline; step = $1} /^1 / {p1 = $NF} /^2 / {if ($NF != p1) nsplit++} END {
    printf "%s: newton %s: the two atoms on different ranks in %d frames\n", (nsplit > 0 ? "ok  " : "FAIL"), "'$newton'", nsplit
    exit !(nsplit > 0) }' stop2.dump
done
