# The Lennard-Jones law (law lj) in the wall fix, the pair style and the roll fix, on the embedded Lennard-Jones table.
# 1. A sphere through one cycle against the wall (examples/lammps/in.cycle -var law lj) at Tabor's mu = 0.97
#    (W/(P0 r) = 0.01, P0/E* = 0.1): the dumped force, the tail's attraction before the jump-in included, is
#    adhroll::step's on the same model replayed (to 1e-12, rounding) and the exact Lennard-Jones model's (to 1e-7
#    normalized, the table's accuracy; at every 50th frame, as each exact state is a Newton solve), and the
#    loss is the law's dw E* r^3.
# 2. The same below the critical mu (W/(P0 r) = 0.1: mu = 0.45): the curve is single-valued, so the sphere
#    never jumps and the loss is exactly 0, where the Maugis-Dugdale law loses dw > 0.
# 3. Two spheres under pair_style adhroll law lj (examples/lammps/in.pair_cycle, mu = 4.9): the same checks.
# 4. Disks rolling under fix adhroll/roll law lj (examples/lammps/in.roll, the paper's asperity): the force, the
#    spin-down and the stop.
source "$(dirname "$0")/common.sh"

echo "== wall, mu = 0.97"
run_lammps 1 log.lammps -in "$EXAMPLES/in.cycle" -var law lj -var W 10.0 -var P0 1.0e8 -var E 1.0e9 -var r 1.0e-5 \
  -var cmin -0.03 -var n 10000 -var out cycle.dump
"$CHECK" cycle --law lj --dump cycle.dump --work 10.0 --cohesion 1.0e8 --modulus 1.0e9 --model table \
  --tol-exact 1e-7 --exact-every 50 --tol-same 1e-12 --loss "$(printed log.lammps ADHROLL_LOSS)"

echo "== wall, mu = 0.45 (single-valued)"
run_lammps 1 log_sv.lammps -in "$EXAMPLES/in.cycle" -var law lj -var W 100.0 -var P0 1.0e8 -var E 1.0e9 \
  -var r 1.0e-5 -var cmin -0.15 -var n 2000 -var out cycle_sv.dump
loss=$(printed log_sv.lammps ADHROLL_LOSS)
if [ "$(awk -v l="$loss" 'BEGIN {print (l == 0) ? "yes" : "no"}')" != yes ]; then
  echo "FAIL: law lj below the critical mu lost $loss (expected exactly 0: no loop)"; exit 1
fi
echo "ok: law lj below the critical mu: loss $loss (no loop)"
run_lammps 1 log_md.lammps -in "$EXAMPLES/in.cycle" -var W 100.0 -var P0 1.0e8 -var E 1.0e9 \
  -var r 1.0e-5 -var cmin -0.15 -var n 2000 -var out cycle_md.dump
loss_md=$(printed log_md.lammps ADHROLL_LOSS)
if [ "$(awk -v l="$loss_md" 'BEGIN {print (l > 0) ? "yes" : "no"}')" != yes ]; then
  echo "FAIL: law md at the same material lost $loss_md (expected > 0)"; exit 1
fi
echo "ok: law md at the same material: loss $loss_md"

echo "== pair, mu = 4.9"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
run_lammps 1 log_pair.lammps -in "$EXAMPLES/in.pair_cycle" -var law lj -var out pair.dump
"$CHECK" pair-cycle --law lj --dump pair.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --model table \
  --tol-exact 1e-7 --exact-every 50 --tol-same 1e-12 --loss "$(printed log_pair.lammps ADHROLL_LOSS)"

echo "== roll, the paper's asperity (mu = 0.97)"
# lammps/tests/roll.sh's case (W/(P0 rho) = 0.01, P0/E* = 0.1, rho/R = 0.01) under law lj, with the initial spin
# lowered to 5000 rad/s (the Lennard-Jones loss, and so the moment, is 0.074 of Maugis-Dugdale's, so at 3e4 rad/s
# disk 1 would need 85000 steps to stop; disk 2, with Gaussian heights, stops at 29600): the normal force is rows x the Lennard-Jones cylinder's P(c), the
# spin-down loses 2 pi M per revolution with M from the law's dw, the stop is where predicted, and a disk at rest
# stays at rest.
ROLL=(--law lj --work 10.0 --cohesion 1.0e8 --modulus 1.0e9 --rho 1.0e-5 --ring 5000 --dt 1.0e-6)
run_lammps 1 log_roll.lammps -in "$EXAMPLES/in.roll" -var law lj -var steps 30500 -var w0 5000 -var out roll.dump \
  -var W 10.0 -var P0 1.0e8 -var E 1.0e9 -var rho 1.0e-5 -var sigma 1.0e-5
for id in 1 3; do
  "$CHECK" roll --dump roll.dump "${ROLL[@]}" --id $id --fix $(grep "^ADHROLL_R$id " log_roll.lammps | cut -d' ' -f2-)
done
"$CHECK" roll --dump roll.dump "${ROLL[@]}" --id 2 --sigma 1.0e-5 --rows 7.0e5 --fix $(grep "^ADHROLL_R2 " log_roll.lammps | cut -d' ' -f2-)
"$CHECK" roll --dump roll.dump "${ROLL[@]}" --id 4 --yhi 0.01 --fix $(grep "^ADHROLL_R4 " log_roll.lammps | cut -d' ' -f2-)
