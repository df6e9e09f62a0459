# A cohesive pile under pair_style adhroll (examples/lammps/in.pile): 2000 polydisperse spheres settling onto an
# adhesive floor, on 1, 2 and 4 ranks (oversubscribed). The 1-rank run streams its per-contact output
# (compute pair/local: tags and attached flag, every step) through a FIFO into the checker, which counts every
# contact's detachments itself; compute pair's cumulative loss must equal sum(detachments dw(R_eff) E* R_eff^3)
# over them. The final dumps of the three runs are identical value for value, and their cumulative losses agree
# to the rounding of their summation order.
source "$(dirname "$0")/common.sh"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
STEPS=2000
mkfifo contacts.fifo
"$CHECK" pair-detachments --local - --out detachments.txt < contacts.fifo &
reader=$!
run_lammps 1 log1.lammps -in "$EXAMPLES/in.pile" -var steps $STEPS -var out pile1.dump -var contacts 1 \
  -var local contacts.fifo
wait $reader
"$CHECK" pair-loss --detachments detachments.txt --atoms pile1.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" \
  --loss "$(printed log1.lammps ADHROLL_PAIR_LOSS)" --attached "$(printed log1.lammps ADHROLL_PAIR_ATTACHED)" \
  --min-detachments 500 --min-frames $((STEPS + 1))
L1=$(printed log1.lammps ADHROLL_PAIR_LOSS)
n=$(awk '$1 != "attached" {n += $3} END {print n}' detachments.txt)
for np in 2 4; do
  echo "== $np ranks"
  run_lammps $np log$np.lammps -in "$EXAMPLES/in.pile" -var steps $STEPS -var out pile$np.dump
  "$CHECK" same --a pile1.dump --b pile$np.dump
  for key in ADHROLL_PAIR_ATTACHED ADHROLL_FLOOR_LOSS; do
    [ "$(printed log1.lammps $key)" = "$(printed log$np.lammps $key)" ] || { echo "FAIL: $key differs"; exit 1; }
  done
  # The same positive terms summed in another order: at most 2 (detachments) eps loss apart.
  awk -v a="$L1" -v b="$(printed log$np.lammps ADHROLL_PAIR_LOSS)" -v n="$n" 'BEGIN {
    d = a - b; if (d < 0) d = -d; tol = 2 * (n + 1) * 2.220446049250313e-16 * a
    printf "%s: cumulative loss %.17g against %.17g on 1 rank: difference %g <= %g\n", (d <= tol ? "ok  " : "FAIL"), b, a, d, tol
    exit !(d <= tol) }'
done
