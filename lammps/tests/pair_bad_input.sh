# Bad input to pair_style adhroll: every keyword's bad values, missing keywords, a missing 'comm_modify vel yes',
# an atom style without radius, materials and radii outside the table's domain, and the rough option (its values,
# RHO below every effective radius, the asperity inside the table's domain). Each stops adhroll-lammps through error->all
# with a message naming the keyword and the value (printed with %g), and a non-zero exit. One case runs on 2 ranks.
source "$(dirname "$0")/common.sh"

# preamble STYLE COMM RADIUS TYPES: two atoms in an SI box.
preamble() {
  local style=$1 comm=$2 radius=$3 types=$4
  echo "units si"
  echo "atom_style ${style/sphere1/sphere 1}"  # sphere1: radii that may change during a run
  echo "boundary f f f"
  echo "processors * 1 1"
  [ "$comm" = vel ] && echo "comm_modify vel yes"
  echo "region box block -2e-5 2e-5 -1e-5 1e-5 -1e-5 1e-5"
  echo "create_box $types box"
  echo "create_atoms 1 single -1e-5 0 0"
  echo "create_atoms $types single 1e-5 0 0"
  if [ "$style" != atomic ]; then
    echo "set atom 1 diameter 1e-5"
    echo "set atom 2 diameter $(awk "BEGIN{print 2*$radius}")"
  fi
  echo "neighbor 1e-7 bin"
}

MAT="work 0.08 cohesion 2.7e8 youngs 3.4e9 poisson 0.34"
pass=0; fail=0
# case NPROCS STYLE COMM RADIUS TYPES "PAIR LINES" "EXPECTED MESSAGE"
case_() {
  local np=$1 style=$2 comm=$3 radius=$4 types=$5 lines=$6 expect=$7
  local n=$((pass + fail + 1))
  { preamble "$style" "$comm" "$radius" "$types"; printf '%b\n' "$lines"; echo "run 0"; } > in.bad$n
  local cmd=("$LMP" -in in.bad$n -log none -echo none)
  [ "$np" -gt 1 ] && cmd=("$MPIRUN" --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}")
  set +e
  timeout 60 "${cmd[@]}" > out.bad$n 2>&1
  local rc=$?
  set -e
  if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "ERROR" out.bad$n && grep -qF -- "$expect" out.bad$n; then
    echo "ok  : exit $rc, '$expect' ($lines)"; pass=$((pass + 1))
  else
    echo "FAIL: exit $rc, expected '$expect' for: $lines"; sed 's/^/      /' out.bad$n | grep -v "^ *$" | tail -5; fail=$((fail + 1))
  fi
}
ok() { case_ 1 sphere vel 5e-6 1 "pair_style adhroll\npair_coeff 1 1 $1" "$2"; }
style() { case_ 1 sphere vel 5e-6 1 "pair_style adhroll $1\npair_coeff 1 1 $MAT" "$2"; }

case_ 1 atomic vel 5e-6 1 "pair_style adhroll\npair_coeff 1 1 $MAT" "pair_style adhroll: requires atom_style sphere"
case_ 1 sphere none 5e-6 1 "pair_style adhroll\npair_coeff 1 1 $MAT" "add 'comm_modify vel yes'"
style "model bogus" "pair_style adhroll: model = 'bogus' is invalid: it must be table or exact"
style "model" "pair_style adhroll: missing value: expected table or exact after 'model'"
style "foo" "pair_style adhroll: unknown keyword 'foo'"
style "model exact table x.h5" "'table FILE' cannot be used with 'model exact'"
style "table no_such_table.h5" "pair_style adhroll: cannot use the table 'no_such_table.h5'"
style "cache 0" "pair_style adhroll: the cache capacity (radii) = 0 is outside the valid range"
style "fallback maybe" "fallback = 'maybe' is invalid: it must be none or exact"
ok "work -1 cohesion 2.7e8 modulus 1.9e9" "pair_coeff 1 1: work W (energy/area) = -1 is invalid: it must be > 0"
ok "work abc cohesion 2.7e8 modulus 1.9e9" "pair_coeff 1 1: work W (energy/area) = 'abc' is not a finite number"
ok "work 0.08 cohesion 0 modulus 1.9e9" "cohesion P0 (pressure) = 0 is invalid: it must be > 0"
ok "work 0.08 cohesion 2.7e8 modulus -5" "modulus ESTAR (pressure) = -5 is invalid: it must be > 0"
ok "work 0.08 cohesion 2.7e8 modulus" "missing value: expected modulus ESTAR (pressure) after 'modulus'"
ok "cohesion 2.7e8 modulus 1.9e9" "pair_coeff 1 1: missing 'work W'"
ok "work 0.08 modulus 1.9e9" "pair_coeff 1 1: missing 'cohesion P0'"
ok "work 0.08 cohesion 2.7e8" "missing 'modulus ESTAR' or 'youngs E poisson NU'"
ok "$MAT modulus 1.9e9" "give either 'modulus ESTAR' or 'youngs E poisson NU', not both"
ok "work 0.08 cohesion 2.7e8 youngs 3.4e9" "'youngs E' and 'poisson NU' go together"
ok "work 0.08 cohesion 2.7e8 youngs 0 poisson 0.3" "youngs E (Young's modulus, pressure) = 0 is invalid: it must be > 0"
ok "work 0.08 cohesion 2.7e8 youngs 3.4e9 poisson 0.5" "poisson NU = 0.5 is invalid: it must be in (-1, 0.5)"
ok "work 0.08 cohesion 2.7e8 youngs 3.4e9 poisson -1" "poisson NU = -1 is invalid: it must be in (-1, 0.5)"
ok "$MAT damping -1" "damping GN = -1 is invalid: it must be >= 0"
ok "$MAT tangential 0 0 0.5" "tangential KT (tangential stiffness, force/length) = 0 is invalid: it must be > 0"
ok "$MAT tangential 1e3 -1 0.5" "tangential GT = -1 is invalid: it must be >= 0"
ok "$MAT tangential 1e3 0 -0.1" "tangential MU = -0.1 is invalid: it must be >= 0"
ok "$MAT tangential 1e3 0" "missing value: expected tangential MU (friction coefficient) after '0'"
ok "$MAT rough -1e-7 1e14" "rough RHO (asperity tip radius, length) = -1e-07 is invalid: it must be > 0"
ok "$MAT rough 0 1e14" "rough RHO (asperity tip radius, length) = 0 is invalid: it must be > 0"
ok "$MAT rough 1e-7 0" "rough DENSITY (asperities per unit area) = 0 is invalid: it must be > 0"
ok "$MAT rough 1e-7 -1e14" "rough DENSITY (asperities per unit area) = -1e+14 is invalid: it must be > 0"
ok "$MAT rough 1e-7 abc" "rough DENSITY (asperities per unit area) = 'abc' is not a finite number"
ok "$MAT rough 1e-7" "missing value: expected rough DENSITY (asperities per unit area) after '1e-7'"
ok "$MAT rough 2.5e-6 1e14" "pair_coeff 1 1: rough RHO = 2.5e-06 is not below the effective radius R_eff = 2.5e-06"
ok "$MAT rough 3e-6 1e14" "pair_coeff 1 1: rough RHO = 3e-06 is not below the effective radius R_eff = 2.5e-06"
ok "$MAT rough 1e-12 1e14" "pair_coeff 1 1: rough RHO = 1e-12 DENSITY = 1e+14: gamma/(p0 rho) = 296.29"
ok "$MAT foo 3" "pair_coeff 1 1: unknown keyword 'foo'"
ok "work 0.08 cohesion 2.7e10 modulus 1.9e9" "pair_coeff 1 1: cohesion/modulus = P0/ESTAR = 14.2105 is outside the table's domain p0/E* in [0.001, 1]"
case_ 1 sphere vel 1e-12 1 "pair_style adhroll\npair_coeff 1 1 $MAT" "pair_coeff 1 1: effective radii from 5e-13 to 2.5e-06 give W/(P0 R) from 0.000118519 to 592.593, outside the table's domain [1e-05, 1]"
case_ 2 sphere vel 1e-12 1 "pair_style adhroll\npair_coeff 1 1 $MAT" "pair_coeff 1 1: effective radii from 5e-13"
case_ 1 sphere vel 0 1 "pair_style adhroll\npair_coeff 1 1 $MAT" "every atom must have a radius > 0"
case_ 1 sphere vel 5e-6 2 "pair_style adhroll\npair_coeff 1 1 $MAT" "All pair coeffs are not set"
# A radius that grows during a run beyond its type's largest at the start (fix adapt): the lists would miss it.
case_ 1 sphere1 vel 5e-6 1 "pair_style adhroll\npair_coeff 1 1 $MAT\nfix i all nve/sphere\nvariable d equal 1.0e-5*(1+elapsed)\nfix a all adapt 1 atom diameter v_d\nrun 3" "pair_style adhroll: atom 1 has radius 1e-05, larger than the largest radius of type 1 when the run started (5e-06)"
# The adhesion law: an unknown name, and (law lj) effective radii whose Tabor mu lies outside the Lennard-Jones table.
style "law xx" "pair_style adhroll: law = 'xx' is invalid: it must be md (Maugis-Dugdale) or lj (Lennard-Jones)"
case_ 1 sphere vel 1e-12 1 "pair_style adhroll law lj\npair_coeff 1 1 $MAT" "pair_coeff 1 1: the effective radius 5e-13 gives Tabor's mu = "
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
