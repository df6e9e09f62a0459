#!/usr/bin/env bash
# Cost per atom-step of fix adhroll/wall against LAMMPS's fix wall/gran (JKR and DMT), on the same deposition,
# in one run (lammps/bench/README.md). Each configuration runs REPEAT times, interleaved; the table gives the
# median loop time per atom-step, and the wall's own cost (minus the run with fix wall/reflect, which costs next
# to nothing). Times are CPU times (LAMMPS's loop time times its CPU use). With every sphere in contact the exact
# model runs a tenth of the steps (it is about 30 times slower per contact).
#   lammps/bench/bench.sh [build/release/adhroll-lammps] [REPEAT=3] [SIDE=32] [STEPS=20000]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
LMP=$(realpath "${1:-$here/../../build/release/adhroll-lammps}")
REPEAT=${2:-3}; SIDE=${3:-32}; STEPS=${4:-20000}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
export OMP_NUM_THREADS=1
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(grep -c '^processor' /proc/cpuinfo) cores; 1 MPI rank"
echo "$((SIDE * SIDE)) spheres, $STEPS steps; median of $REPEAT runs"
walls=(reflect adhroll exact jkr dmt)
declare -A label=([reflect]="fix wall/reflect" [adhroll]="fix adhroll/wall (table)" [exact]="fix adhroll/wall model exact"
  [jkr]="fix wall/gran granular jkr" [dmt]="fix wall/gran granular dmt")
ns_per_atom_step() {  # wall start: loop time per atom-step (ns)
  local wall=$1 steps=$STEPS model=table
  if [ "$wall" = exact ]; then wall=adhroll; model=exact; [ "$2" = resting ] && steps=$((STEPS / 10)); fi
  "$LMP" -in "$here/in.bench" -log none -screen run.log -var wall "$wall" -var model "$model" -var start "$2" \
    -var side "$SIDE" -var steps "$steps" > /dev/null
  # CPU time: LAMMPS's loop (wall-clock) time times its "% CPU use" (the machine may be shared).
  awk -v n=$((SIDE * SIDE * steps)) '/^Loop time of/ {t = $4} /% CPU use/ {c = $1 / 100} END {printf "%.3f", t * c / n * 1e9}' run.log
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
for start in deposition resting apart; do
  declare -A runs=() ns=()
  for ((k = 0; k < REPEAT; ++k)); do
    for wall in "${walls[@]}"; do runs[$wall]+="$(ns_per_atom_step "$wall" "$start") "; done
  done
  # shellcheck disable=SC2086
  for wall in "${walls[@]}"; do ns[$wall]=$(median ${runs[$wall]}); done
  echo
  echo "start: $start"
  printf '%-30s %18s %26s\n' "wall" "CPU ns per atom-step" "wall's own (- wall/reflect)"
  for wall in "${walls[@]}"; do
    printf '%-30s %18.2f %26s\n' "${label[$wall]}" "${ns[$wall]}" \
      "$([ "$wall" = reflect ] && echo - || awk -v a="${ns[$wall]}" -v b="${ns[reflect]}" 'BEGIN {printf "%.2f", a - b}')"
  done
  for ref in jkr dmt; do
    awk -v a="${ns[adhroll]}" -v b="${ns[$ref]}" -v z="${ns[reflect]}" -v r=$ref \
      'BEGIN {printf "adhroll/wall / wall/gran %s: %.2f (whole step), %.2f (the walls alone)\n", r, a / b, (a - z) / (b - z)}'
  done
  unset runs ns
done
