# Restart: a run that writes a restart file and goes on (1 rank), against a run that reads the file and goes on
# (2 ranks). Atoms attached inside the hysteresis band at the restart step (where only the kept state tells
# them from detached ones) and every other atom's state carry over: the continued dumps are identical and the
# cumulative loss agrees to summation-order rounding.
source "$(dirname "$0")/common.sh"
MAT=(--work 0.05 --cohesion 1.0e8 --modulus 1.0e9)
VARS=(-var examples "$EXAMPLES" -var inputs "$INPUTS" -var restart deposit.restart -var W 0.05 -var P0 1.0e8 -var E 1.0e9)
run_lammps 1 write.lammps -in "$INPUTS/in.restart_write" "${VARS[@]}" -var steps 20000 -var out write.dump
run_lammps 2 read.lammps -in "$INPUTS/in.restart_read" "${VARS[@]}" -var out read.dump
"$CHECK" band --dump write.dump "${MAT[@]}" --step 20000 --min 1
"$CHECK" same --a write.dump --b read.dump --from-step 20000 --min-frames 101
totals() { echo "$(printed "$1" ADHROLL_FORCE) $(printed "$1" ADHROLL_ATTACHED) $(printed "$1" ADHROLL_LOSS)"; }
"$CHECK" totals --dump write.dump --a $(totals write.lammps) --b $(totals read.lammps)
