# Deposition: >= 1,000 polydisperse adhesive spheres onto the wall (examples/lammps/in.deposition), on 1 and on
# 2 ranks. The final per-atom dumps are identical (the spheres do not interact, so every trajectory is
# independent of the decomposition); the global vectors agree to their summation-order rounding; and on each
# run the cumulative loss equals sum(detachments x dw E* r^3) over the atoms.
source "$(dirname "$0")/common.sh"
MAT=(--work 0.05 --cohesion 1.0e8 --modulus 1.0e9)
VARS=(-var W 0.05 -var P0 1.0e8 -var E 1.0e9)  # a weaker material than the example's: more bounces
totals() { echo "$(printed "$1" ADHROLL_FORCE) $(printed "$1" ADHROLL_ATTACHED) $(printed "$1" ADHROLL_LOSS)"; }
for np in 1 2; do
  run_lammps $np log$np.lammps -in "$EXAMPLES/in.deposition" -var steps 50000 -var out dep$np.dump "${VARS[@]}"
  read -r F A L <<< "$(totals log$np.lammps)"
  echo "== $np rank(s): force on the wall $F, attached $A, cumulative loss $L"
  "$CHECK" deposition --dump dep$np.dump "${MAT[@]}" --loss "$L" --force "$F" --attached "$A" --min-atoms 1000
done
"$CHECK" moved --a dep2.dump.start --b dep2.dump --min 10
"$CHECK" same --a dep1.dump --b dep2.dump --ignore proc
"$CHECK" totals --dump dep1.dump --a $(totals log1.lammps) --b $(totals log2.lammps)
