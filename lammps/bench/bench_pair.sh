#!/usr/bin/env bash
# Cost of pair_style adhroll against LAMMPS's pair_style granular (DMT and JKR normal models) on the same
# packing, in one run (lammps/bench/README.md). Each configuration runs REPEAT times, interleaved; the table gives
# the medians of the pair style's own time per neighbour pair and step (LAMMPS's "Pair" time over steps x
# neighbour pairs: in the contact start every neighbour pair is a contact, in the apart start none interacts) and
# of the whole step per atom. Times are CPU times (wall-clock times LAMMPS's "% CPU use", the machine may be shared).
#   lammps/bench/bench_pair.sh [build/release/adhroll-lammps] [REPEAT=3] [SIDE=12] [STEPS=2000]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
LMP=$(realpath "${1:-$here/../../build/release/adhroll-lammps}")
REPEAT=${2:-3}; SIDE=${3:-12}; STEPS=${4:-2000}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
export OMP_NUM_THREADS=1
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(grep -c '^processor' /proc/cpuinfo) cores; 1 MPI rank"
echo "$((SIDE * SIDE * SIDE)) spheres, $STEPS steps; median of $REPEAT runs"
pairs=(adhroll rough dmt dmth jkr jkrroll)
declare -A label=([adhroll]="pair_style adhroll (table)" [rough]="pair_style adhroll rough (rolling)" [dmt]="granular dmt, linear_nohistory"
  [dmth]="granular dmt, linear_history 0" [jkr]="granular jkr, linear_history 0"
  [jkrroll]="granular jkr, rolling sds (rolling)")
one_run() {  # pair start: "pair-ns-per-neighbour-step whole-ns-per-atom-step neighbours"
  "$LMP" -in "$here/in.bench_pair" -log none -screen run.log -var pair "$1" -var start "$2" -var side "$SIDE" \
    -var steps "$STEPS" > /dev/null
  awk -v s="$STEPS" -v n=$((SIDE * SIDE * SIDE)) '
    /^Loop time of/ {t = $4} /% CPU use/ {c = $1 / 100} /^Pair +\|/ {p = $5} /^Total # of neighbors/ {k = $6}
    END {printf "%.3f %.3f %d", p * c / (s * k) * 1e9, t * c / (s * n) * 1e9, k}' run.log
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
for start in contact apart; do
  declare -A pr=() wr=() pm=() wm=() nb=()
  for ((k = 0; k < REPEAT; ++k)); do
    for p in "${pairs[@]}"; do
      read -r a b n <<< "$(one_run "$p" "$start")"
      pr[$p]+="$a "; wr[$p]+="$b "; nb[$p]=$n
    done
  done
  # shellcheck disable=SC2086
  for p in "${pairs[@]}"; do pm[$p]=$(median ${pr[$p]}); wm[$p]=$(median ${wr[$p]}); done
  echo
  echo "start: $start ($([ $start = contact ] && echo 'every neighbour pair a contact' || echo 'no neighbour pair in range'))"
  printf '%-34s %14s %22s %22s\n' "pair style" "neighbours" "pair ns/neighbour-step" "whole step ns/atom-step"
  for p in "${pairs[@]}"; do printf '%-34s %14s %22.2f %22.2f\n' "${label[$p]}" "${nb[$p]}" "${pm[$p]}" "${wm[$p]}"; done
  for ref in dmt dmth jkr; do
    awk -v a="${pm[adhroll]}" -v b="${pm[$ref]}" -v c="${wm[adhroll]}" -v d="${wm[$ref]}" -v r="${label[$ref]}" -v s=$start \
      'BEGIN {printf "adhroll / %s (%s): %.2f per neighbour pair, %.2f whole step\n", r, s, a / b, c / d}'
  done
  for ref in adhroll jkrroll; do
    awk -v a="${pm[rough]}" -v b="${pm[$ref]}" -v c="${wm[rough]}" -v d="${wm[$ref]}" -v r="${label[$ref]}" -v s=$start \
      'BEGIN {printf "adhroll rough / %s (%s): %.2f per neighbour pair, %.2f whole step\n", r, s, a / b, c / d}'
  done
  unset pr wr pm wm nb
done
