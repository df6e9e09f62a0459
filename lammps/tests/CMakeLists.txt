# Tests of adhroll inside LAMMPS (lammps/tests/README.md): each runs adhroll-lammps on an input script (most of
# them the examples in examples/lammps/) and checks the dumps with adhroll-lammps-check, on 1 and on 2 ranks.
find_package(CLI11 CONFIG REQUIRED)
add_executable(adhroll-lammps-check check.cpp check_pair.cpp)
target_link_libraries(adhroll-lammps-check PRIVATE adhroll::adhroll CLI11::CLI11 adhroll_warnings)

set(ADHROLL_LAMMPS_MPIRUN "${MPIEXEC_EXECUTABLE}" CACHE FILEPATH "mpirun used by the 2-rank LAMMPS tests")
function(adhroll_lammps_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
    $<TARGET_FILE:adhroll-lammps> $<TARGET_FILE:adhroll-lammps-check> ${ADHROLL_LAMMPS_MPIRUN}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  # Under the asan preset: OpenMPI and LAMMPS (not instrumented, partly dlopen'ed) leak at exit in ways no
  # suppression can name, so leak checking is off for these tests; ASan and UBSan still check adhroll's code.
  set_tests_properties(${name} PROPERTIES LABELS lammps TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endfunction()

adhroll_lammps_test(lammps_cycle_exact cycle.sh exact)
adhroll_lammps_test(lammps_cycle_table cycle.sh table)
adhroll_lammps_test(lammps_migration migrate.sh)
adhroll_lammps_test(lammps_deposition deposition.sh)
adhroll_lammps_test(lammps_restart restart.sh)
adhroll_lammps_test(lammps_bad_input bad_input.sh)
adhroll_lammps_test(lammps_cli cli.sh)
adhroll_lammps_test(lammps_roll roll.sh)
adhroll_lammps_test(lammps_pair_cycle_exact pair_cycle.sh exact)
adhroll_lammps_test(lammps_pair_cycle_table pair_cycle.sh table)
adhroll_lammps_test(lammps_pair_migration pair_band.sh)
adhroll_lammps_test(lammps_pair_restart pair_restart.sh)
adhroll_lammps_test(lammps_pair_pile pile.sh)
adhroll_lammps_test(lammps_pair_bad_input pair_bad_input.sh)
adhroll_lammps_test(lammps_pair_friction pair_friction.sh)
adhroll_lammps_test(lammps_pair_rough_exact pair_rough.sh exact)
adhroll_lammps_test(lammps_pair_rough_table pair_rough.sh table)
if(EXISTS "${PROJECT_SOURCE_DIR}/tables/lennard_jones.h5")  # the Lennard-Jones law on its embedded table
  adhroll_lammps_test(lammps_lj_cycle lj_cycle.sh)
endif()
if(ADHROLL_BUILD_PYTHON)
  # LAMMPS's own Python module (python3-lammps) with adhroll.lammps.register.
  adhroll_lammps_test(lammps_python_register python_register.sh ${Python3_EXECUTABLE})
  set_tests_properties(lammps_python_register PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_NUM_THREADS=1")
endif()

# The benchmark scripts run (a few spheres, a few steps; timings are not checked): three starts with two ratio
# lines each for the walls, two starts with five ratio lines each for the pair styles (three smooth, two rough).
add_test(NAME lammps_bench_smoke COMMAND bash -c
  "${PROJECT_SOURCE_DIR}/lammps/bench/bench.sh $<TARGET_FILE:adhroll-lammps> 1 4 200 | tee /dev/stderr | grep -c 'adhroll/wall / wall/gran' | grep -qx 6")
add_test(NAME lammps_bench_pair_smoke COMMAND bash -c
  "${PROJECT_SOURCE_DIR}/lammps/bench/bench_pair.sh $<TARGET_FILE:adhroll-lammps> 1 4 50 | tee /dev/stderr | grep -c '^adhroll \\(rough \\)\\?/ ' | grep -qx 10")
set_tests_properties(lammps_bench_smoke lammps_bench_pair_smoke PROPERTIES LABELS lammps TIMEOUT 120
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The rule at omega ~ 0 on its own (Catch2; no LAMMPS needed).
find_package(Catch2 REQUIRED)
include(Catch)
add_executable(test_rolling_rule test_rolling_rule.cpp $<TARGET_OBJECTS:adhroll_test_main>)
target_include_directories(test_rolling_rule PRIVATE ${PROJECT_SOURCE_DIR}/lammps/src)
target_link_libraries(test_rolling_rule PRIVATE Catch2::Catch2 adhroll_warnings)
catch_discover_tests(test_rolling_rule PROPERTIES LABELS lammps)
