# Bad input: every bad argument (and a radius outside the table's domain, a non-sphere atom style, an atom on
# the wrong side of a wall) stops adhroll-lammps through error->all with a message naming the value, and a
# non-zero exit. One case runs on 2 ranks with the bad radius on rank 1 only: it must stop, not hang.
source "$(dirname "$0")/common.sh"

# preamble STYLE DIM RADIUS: one atom in an SI box.
preamble() {
  local style=$1 dim=$2 radius=$3
  echo "units si"
  echo "dimension $dim"
  echo "atom_style $style"
  if [ "$dim" = 3 ]; then
    echo "boundary p p f"
    echo "processors * 1 1"
    echo "region box block 0 1e-4 0 1e-4 0 2e-4"
    echo "create_box 1 box"
    echo "create_atoms 1 single 2e-5 5e-5 2e-5"
    echo "create_atoms 1 single 8e-5 5e-5 2e-5"
    [ "$style" = sphere ] && echo "set atom 1 diameter 2e-5" && echo "set atom 2 diameter $(awk "BEGIN{print 2*$radius}")"
  else
    echo "boundary p f p"
    echo "region box block 0 1e-4 0 1e-4 -1e-5 1e-5"
    echo "create_box 1 box"
    echo "create_atoms 1 single 5e-5 2e-5 0"
    echo "set atom 1 diameter 2e-5"
  fi
  echo "neighbor 1e-6 bin"
}

WALL="work 10.0 cohesion 1.0e8 modulus 1.0e9"
ROLL="yplane 0.0 NULL work 0.05 cohesion 1.0e8 modulus 1.0e9 rho 1e-7 ring 500"
pass=0; fail=0
# case NPROCS STYLE DIM RADIUS "FIX LINE" "EXPECTED MESSAGE"
case_() {
  local np=$1 style=$2 dim=$3 radius=$4 line=$5 expect=$6
  local n=$((pass + fail + 1))
  { preamble "$style" "$dim" "$radius"; echo "$line"; echo "run 1"; } > in.bad$n
  local cmd=("$LMP" -in in.bad$n -log none -echo none)
  [ "$np" -gt 1 ] && cmd=("$MPIRUN" --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}")
  set +e
  timeout 60 "${cmd[@]}" > out.bad$n 2>&1
  local rc=$?
  set -e
  if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "ERROR" out.bad$n && grep -qF -- "$expect" out.bad$n; then
    echo "ok  : exit $rc, '$expect' ($line)"; pass=$((pass + 1))
  else
    echo "FAIL: exit $rc, expected '$expect' for: $line"; sed 's/^/      /' out.bad$n | grep -v "^ *$" | tail -5; fail=$((fail + 1))
  fi
}

case_ 1 atomic 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL" "requires atom_style sphere"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work -1 cohesion 1.0e8 modulus 1.0e9" "work W (energy/area) = -1 is invalid: it must be > 0"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 0 cohesion 1.0e8 modulus 1.0e9" "work W (energy/area) = 0 is invalid: it must be > 0"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 10.0 cohesion abc modulus 1.0e9" "cohesion P0 (pressure) = 'abc' is not a finite number"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 10.0 cohesion 1.0e8 modulus -5" "modulus ESTAR (pressure) = -5 is invalid"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 10.0 cohesion 1.0e8 modulus" "missing value: expected modulus ESTAR (pressure) after 'modulus'"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane NULL NULL $WALL" "zplane NULL NULL defines no wall"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 1e-4 0.0 $WALL" "zplane LO = 0.0001 must be below HI = 0"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 $WALL" "zplane HI (a number or NULL) = 'work' is not a finite number"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall $WALL" "missing 'zplane ZLO ZHI'"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 10.0 modulus 1.0e9" "missing 'cohesion P0'"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL foo 3" "unknown keyword 'foo'"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL model bogus" "model = 'bogus' is invalid: it must be table or exact"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL table no_such_table.h5" "cannot use the table 'no_such_table.h5'"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL work 10.0 cohesion 2.0e9 modulus 1.0e9" "P0/ESTAR = 2 is outside the table's domain"
case_ 1 sphere 3 1e-12 "fix w all adhroll/wall zplane 0.0 NULL $WALL" "atom 2 has radius 1e-12, so gamma/(p0 rho) = W/(P0 radius) = 100000 lies outside the table's domain [1e-05, 1]"
case_ 2 sphere 3 1e-12 "fix w all adhroll/wall zplane 0.0 NULL $WALL" "atom 2 has radius 1e-12, so gamma/(p0 rho)"
case_ 1 sphere 3 0 "fix w all adhroll/wall zplane 0.0 NULL $WALL" "atom 2 has radius 0: every atom of the group must be a sphere of finite radius > 0"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 1.3e-4 NULL $WALL" "penetrates the lower wall by c = 0.00012 (c/radius = 12; at most 10 is supported)"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL cache 0" "the cache capacity (radii) = 0 is outside the valid range"
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL model exact table x.h5" "'table FILE' cannot be used with 'model exact'"
case_ 1 sphere 2 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL" "needs a 3-d simulation"
case_ 1 sphere 3 1e-5 "fix r all adhroll/roll $ROLL" "needs a 2-d simulation"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll yplane 0.0 NULL work 0.05 cohesion 1.0e8 modulus 1.0e9 rho 1e-7 ring 0" "ring N (asperities around the circumference) = 0 is outside the valid range [1, 10000000]"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll yplane 0.0 NULL work 0.05 cohesion 1.0e8 modulus 1.0e9 ring 500" "missing 'rho RHO'"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll yplane 0.0 NULL work 0.05 cohesion 1.0e8 modulus 1.0e9 rho 3e-5 ring 500" "atom 1 has radius 1e-05 (rho/R = 3"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll $ROLL sigma -1" "sigma S (r.m.s. asperity height, length) = -1 is invalid"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll $ROLL rows 1e5 inertia 0" "inertia F (I = F m R^2) = 0 is invalid"
case_ 1 sphere 2 1e-5 "fix r all adhroll/roll yplane 0.0 NULL work 0.05 cohesion 1.0e8 modulus 1.0e9 rho 1e-12 ring 500" "is outside the table's domain"
# The adhesion law: an unknown name, and (law lj) a radius whose Tabor mu lies outside the Lennard-Jones table.
case_ 1 sphere 3 1e-5 "fix w all adhroll/wall zplane 0.0 NULL $WALL law xx" "law = 'xx' is invalid: it must be md (Maugis-Dugdale) or lj (Lennard-Jones)"
case_ 1 sphere 3 1e-9 "fix w all adhroll/wall zplane 0.0 NULL $WALL law lj" "atom 2 has radius 1e-09, so Tabor's mu = 0.045222 lies outside the Lennard-Jones table's domain [0.05, 10]"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
