# Rolling: disks spin down under fix adhroll/roll (examples/lammps/in.roll). The energy each loses per
# revolution equals 2 pi M (M per unit length from the closed form rows N Phi dw E* rho^3/(2 pi)), the normal
# force equals rows x the cylinder's P(c), the spin stops when predicted and stays stopped, and a disk at rest
# stays at rest; a disk on the upper wall (facing -y) feels the same force the other way. Then the same on 2 ranks
# gives the same dump.
source "$(dirname "$0")/common.sh"
ROLL=(--work 10.0 --cohesion 1.0e8 --modulus 1.0e9 --rho 1.0e-5 --ring 5000 --dt 1.0e-6)
# The paper's dimensionless asperity (W/(P0 rho) = 0.01, P0/E* = 0.1, rho/R = 0.01) instead of the example's.
VARS=(-var W 10.0 -var P0 1.0e8 -var E 1.0e9 -var rho 1.0e-5 -var sigma 1.0e-5)
run_lammps 1 log1.lammps -in "$EXAMPLES/in.roll" -var steps 15000 -var out roll1.dump "${VARS[@]}"
"$CHECK" roll --dump roll1.dump "${ROLL[@]}" --id 1 --fix $(grep "^ADHROLL_R1 " log1.lammps | cut -d' ' -f2-)
"$CHECK" roll --dump roll1.dump "${ROLL[@]}" --id 2 --sigma 1.0e-5 --rows 7.0e5 --fix $(grep "^ADHROLL_R2 " log1.lammps | cut -d' ' -f2-)
"$CHECK" roll --dump roll1.dump "${ROLL[@]}" --id 3 --fix $(grep "^ADHROLL_R3 " log1.lammps | cut -d' ' -f2-)
"$CHECK" roll --dump roll1.dump "${ROLL[@]}" --id 4 --yhi 0.01 --fix $(grep "^ADHROLL_R4 " log1.lammps | cut -d' ' -f2-)
run_lammps 2 log2.lammps -in "$EXAMPLES/in.roll" -var steps 15000 -var out roll2.dump "${VARS[@]}"
"$CHECK" same --a roll1.dump --b roll2.dump --min-frames 15001
