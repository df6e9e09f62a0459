# Shared by the LAMMPS test scripts: arguments, a work directory, and helpers.
#   script.sh ADHROLL_LAMMPS CHECK MPIRUN SOURCE_DIR WORK_DIR [args...]
set -euo pipefail
LMP=$1; CHECK=$2; MPIRUN=$3; SRC=$4; WORK=$5; shift 5
EXAMPLES=$SRC/examples/lammps
INPUTS=$SRC/lammps/tests/inputs
rm -rf "$WORK"; mkdir -p "$WORK"; cd "$WORK"
export OMP_NUM_THREADS=1

# run_lammps NPROCS LOG args...: runs adhroll-lammps on NPROCS ranks; fails (showing the log's tail) if it fails.
run_lammps() {
  local np=$1 log=$2; shift 2
  local cmd=("$LMP" -log "$log" -screen none "$@")
  if [ "$np" -gt 1 ]; then cmd=("$MPIRUN" --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}"); fi
  if ! "${cmd[@]}"; then
    echo "adhroll-lammps failed (${cmd[*]}):"; tail -20 "$log"; exit 1
  fi
}

# printed LOG KEY: the value LAMMPS printed as "KEY value" in LOG.
printed() {
  local v
  v=$(grep -E "^$2 " "$1" | tail -1 | awk '{print $2}')
  if [ -z "$v" ]; then echo "no '$2' printed in $1"; exit 1; fi
  echo "$v"
}
