# adhroll.lammps.register(lmp) from LAMMPS's own Python module (python_register.py): the two-sphere cycle run
# through lmp.file(...) gives the same checks as lammps_pair_cycle_table.
source "$(dirname "$0")/common.sh"
PYTHON=$1
ESTAR=$(awk 'BEGIN {printf "%.17g", 3.4e9 / (2 * (1 - 0.34 * 0.34))}')
"$PYTHON" "$SRC/lammps/tests/python_register.py" "$SRC" cycle.dump | tee out.txt
"$CHECK" pair-cycle --dump cycle.dump --work 0.08 --cohesion 2.7e8 --modulus "$ESTAR" --model table \
  --tol-exact 1e-7 --tol-same 1e-12 --loss "$(printed out.txt ADHROLL_LOSS)"
