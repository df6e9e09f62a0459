"""adhroll.lammps.register(lmp) from LAMMPS's own Python module: examples/lammps/in.pair_cycle run through
lmp.file(...) on an instance made by lammps.lammps(), with no special executable. Writes the dump and prints
the cumulative loss (compute pair adhroll) as "ADHROLL_LOSS value" for the checker.
    python3 python_register.py SOURCE_DIR DUMP
"""
import sys

import lammps

import adhroll.lammps

src, dump = sys.argv[1], sys.argv[2]
lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "out", dump])
adhroll.lammps.register(lmp)
lmp.file(f"{src}/examples/lammps/in.pair_cycle")
loss = lmp.extract_compute("p", lammps.LMP_STYLE_GLOBAL, lammps.LMP_TYPE_VECTOR)[0]
attached = lmp.extract_compute("p", lammps.LMP_STYLE_GLOBAL, lammps.LMP_TYPE_VECTOR)[1]
lmp.close()
assert loss > 0.0, f"no loss recorded: {loss}"
assert attached == 0.0, f"the pair is still attached: {attached}"
print(f"ADHROLL_LOSS {loss!r}")
