# The Lennard-Jones law (law lj) in the wall fix and the pair style, on the embedded Lennard-Jones table.
# 1. A sphere through one cycle against the wall (examples/lammps/in.cycle -var law lj) at Tabor's mu = 0.97
#    (W/(P0 r) = 0.01, P0/E* = 0.1): the dumped force is adhroll::step's on the same model replayed (to 1e-12,
#    rounding) and the exact Lennard-Jones model's (to 1e-7 normalized, the table's accuracy), the tail's
#    attraction acts before the jump-in, and the loss is the law's dw E* r^3.
# 2. The same below the critical mu (W/(P0 r) = 0.1: mu = 0.45): the curve is single-valued, so the sphere
#    never jumps and the loss is exactly 0, where the Maugis-Dugdale law loses dw > 0.
# 3. Two spheres under pair_style adhroll law lj (examples/lammps/in.pair_cycle, mu = 4.9): the same checks.
source "$(dirname "$0")/common.sh"

echo "== wall, mu = 0.97"
run_lammps 1 log.lammps -in "$EXAMPLES/in.cycle" -var law lj -var W 10.0 -var P0 1.0e8 -var E 1.0e9 -var r 1.0e-5 \
  -var cmin -0.03 -var n 10000 -var out cycle.dump
"$CHECK" cycle --law lj --dump cycle.dump --work 10.0 --cohesion 1.0e8 --modulus 1.0e9 --model table \
  --tol-exact 1e-7 --tol-same 1e-12 --loss "$(printed log.lammps ADHROLL_LOSS)"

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
  --tol-exact 1e-7 --tol-same 1e-12 --loss "$(printed log_pair.lammps ADHROLL_LOSS)"
