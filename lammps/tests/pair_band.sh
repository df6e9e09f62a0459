# Migration and reneighbouring under pair_style adhroll (inputs/in.pair_band): a pair straddling two ranks'
# subdomains goes through a cycle into the hysteresis band and is carried onto one rank (either way), with the
# lists rebuilt every step, with newton_pair on and off. It stays attached with the band's adhesive force on every
# dumped step, also while its atoms are owned by different ranks; the 2-rank dump equals the 1-rank dump; the
# attached count and the loss, while split and at the end, equal the 1-rank run's (the pair counted once).
# The same for the rough contact (rough 5e-8 1e14, pulled back to c = -2e-4 R): its reduced state (four doubles)
# is what keeps it attached, with the force of the rough sphere pulled back from c_max = 0.005 R.
source "$(dirname "$0")/common.sh"
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
for rho in 0 5e-8; do
for newton in on off; do
  for dir in 1 -1; do
    echo "== $([ $rho = 0 ] && echo smooth || echo "rough $rho 1e14"), newton $newton, carried along $([ $dir = 1 ] && echo +x || echo -x)"
    run_lammps 1 log1.lammps -in "$INPUTS/in.pair_band" -var rho $rho -var newton $newton -var dir $dir -var out one.dump
    run_lammps 2 log2.lammps -in "$INPUTS/in.pair_band" -var rho $rho -var newton $newton -var dir $dir -var out two.dump
    rough=(); [ $rho = 0 ] || rough=(--rho $rho --density 1e14 --c-max 0.005)
    "$CHECK" pair-band --dump two.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --from-step 4000 --need-split "${rough[@]}"
    "$CHECK" same --a one.dump --b two.dump --ignore proc --min-frames 200
    # Counted once although both ranks list the pair (newton off) or one sends its record to the other (on).
    for key in ADHROLL_SPLIT_ATTACHED ADHROLL_ATTACHED ADHROLL_SPLIT_LOSS ADHROLL_LOSS; do
      a=$(printed log1.lammps $key); b=$(printed log2.lammps $key)
      awk -v a="$a" -v b="$b" -v k=$key 'BEGIN { d = a - b; if (d < 0) d = -d; ok = d <= 4.5e-16 * (a < 0 ? -a : a)
        printf "%s: %s %s on 2 ranks, %s on 1\n", ok ? "ok  " : "FAIL", k, b, a; exit !ok }'
    done
  done
done
done
