find_package(Catch2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # asperity_eigen.hpp and the tests that use it
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)
include(Catch)

add_library(adhroll_test_main OBJECT test_main.cpp)
target_link_libraries(adhroll_test_main PUBLIC Catch2::Catch2)

# One executable per area; ctest sees every TEST_CASE through catch_discover_tests.
function(adhroll_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:adhroll_test_main>)
  target_link_libraries(${name} PRIVATE adhroll::adhroll adhroll_internal Catch2::Catch2 adhroll_warnings)
  catch_discover_tests(${name})
endfunction()

adhroll_test(test_exact test_exact.cpp)
foreach(t sums inverse models phase gaussian warnings public)
  adhroll_test(test_cylinder_${t} test_cylinder_${t}.cpp)
endforeach()
adhroll_test(test_sphere test_sphere.cpp)
adhroll_test(test_integral_equation test_integral_equation.cpp)
adhroll_test(test_contact test_contact.cpp)
adhroll_test(test_si test_si.cpp)
# The C API from C++ (its thread test runs under the tsan preset too, hence the label on the whole binary).
add_executable(test_c_api test_c_api.cpp $<TARGET_OBJECTS:adhroll_test_main>)
target_link_libraries(test_c_api PRIVATE adhroll::adhroll adhroll_internal Catch2::Catch2 Threads::Threads adhroll_warnings)
catch_discover_tests(test_c_api PROPERTIES LABELS threads)

# The exact curve by its contact radius, and Maugis' parameter in SI units.
adhroll_test(test_parametric test_parametric.cpp)
# Peer-code reference values live in tests/data (tests/data/README.md gives their provenance).
target_compile_definitions(test_exact PRIVATE ADHROLL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(test_parametric PRIVATE ADHROLL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The exact Lennard-Jones model; GSL's elliptic integrals are an independent reference for its ring kernel.
find_package(GSL REQUIRED)
adhroll_test(test_lennard_jones test_lennard_jones.cpp)
target_link_libraries(test_lennard_jones PRIVATE adhroll_internal GSL::gsl)
# One model, two laws: the law in AsperityModel, on every rough body.
adhroll_test(test_law test_law.cpp)
# The Lennard-Jones table: the committed default, its validation, bound materials against the exact model. Built
# only where tables/lennard_jones.h5 exists (it is made by adhroll-generate from tables/lennard_jones.spec).
if(EXISTS "${PROJECT_SOURCE_DIR}/tables/lennard_jones.h5")
  adhroll_test(test_lj_table test_lj_table.cpp)
  target_link_libraries(test_lj_table PRIVATE adhroll_generator adhroll_internal hdf5::hdf5)
  target_compile_definitions(test_lj_table PRIVATE
    ADHROLL_LJ_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/lennard_jones.h5"
    ADHROLL_LJ_SPEC_PATH="${PROJECT_SOURCE_DIR}/tables/lennard_jones.spec"
    ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5"
    ADHROLL_DEFAULT_SPEC_PATH="${PROJECT_SOURCE_DIR}/tables/default.spec"
    ADHROLL_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
else()
  message(STATUS "tables/lennard_jones.h5 is missing: test_lj_table is not built")
endif()

adhroll_test(test_table test_table.cpp)
target_link_libraries(test_table PRIVATE adhroll_generator Eigen3::Eigen)
target_compile_definitions(test_table PRIVATE
  ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5"
  ADHROLL_DEFAULT_SPEC_PATH="${PROJECT_SOURCE_DIR}/tables/default.spec")

# Every clone of the hot paths (runtime/internal/adhroll/detail/family.hpp): test_clones compares them in one
# process; the table and cylinder tests then run whole under each (ADHROLL_HOT_CLONE picks it; a clone the CPU
# cannot run leaves the CPU's choice, which test_clones' first case reports). The generator's cases are left out:
# they fit curves and call no hot path.
adhroll_test(test_clones test_clones.cpp)
adhroll_test(test_cylinder_edges test_cylinder_edges.cpp)

# A second opinion from GSL (generator/second_opinion.cpp; GSL is GPL-3: the generator and the tests only).
if(TARGET adhroll_generator)
  adhroll_test(test_gsl test_gsl.cpp)
  target_link_libraries(test_gsl PRIVATE adhroll_generator)
endif()
set(adhroll_clone_runs test_table "~[generator]")
foreach(t sums inverse models phase gaussian warnings public edges)
  list(APPEND adhroll_clone_runs test_cylinder_${t} "*")
endforeach()
foreach(clone x86-64-v4 x86-64-v3 baseline portable)
  set(args ${adhroll_clone_runs})
  while(args)
    list(POP_FRONT args exe filter)
    add_test(NAME clone_${clone}_${exe} COMMAND ${exe} ${filter})
    set_tests_properties(clone_${clone}_${exe} PROPERTIES ENVIRONMENT ADHROLL_HOT_CLONE=${clone} LABELS clones)
  endwhile()
  add_test(NAME clone_${clone}_check COMMAND test_clones "the hot-path clone ADHROLL_HOT_CLONE names*")
  set_tests_properties(clone_${clone}_check PROPERTIES ENVIRONMENT ADHROLL_HOT_CLONE=${clone} LABELS clones)
endforeach()

# The installed package works for downstream projects (find_package(adhroll CONFIG REQUIRED)) that enable
# only C++ or only C, and each installed header compiles on its own from the prefix: each test installs
# into its own scratch prefix, builds the project and runs it.
# adhroll_consumer_test(<name> <project dir> <C|CXX> [program]) is also used for examples/.
function(adhroll_consumer_test name dir lang)
  set(program consumer)
  if(ARGC GREATER 3)
    set(program ${ARGV3})
  endif()
  # The tree's sanitizer flags (asan preset) must reach the consumer's compile and link lines.
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${dir} -DLANG=${lang} -DPROGRAM=${program}
    "-DFLAGS=${CMAKE_CXX_FLAGS}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}_work
    -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
endfunction()
adhroll_consumer_test(consumer_cxx ${CMAKE_CURRENT_SOURCE_DIR}/consumer/cxx CXX)
adhroll_consumer_test(consumer_c ${CMAKE_CURRENT_SOURCE_DIR}/consumer/c C)
adhroll_consumer_test(consumer_headers ${CMAKE_CURRENT_SOURCE_DIR}/consumer/headers CXX)

# Reliability, one executable per area (they share reliability_util.hpp): bad input through the library
# (test_input) and the command-line tools (test_cli), corrupt tables (test_corrupt_tables), the generator's
# refusals and interruptions (test_generator), and the fuzzers' findings replayed through the fuzz targets'
# entry points (test_fuzz_regressions). They run the built programs.
set(adhroll_programs ADHROLL_CLI="$<TARGET_FILE:adhroll_cli>" ADHROLL_FIGURES="$<TARGET_FILE:adhroll-figures>"
    ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")
if(TARGET adhroll-generate)
  list(APPEND adhroll_programs ADHROLL_GENERATE="$<TARGET_FILE:adhroll-generate>")
else()
  list(APPEND adhroll_programs ADHROLL_GENERATE="")
endif()
if(TARGET adhroll-report)
  list(APPEND adhroll_programs ADHROLL_REPORT="$<TARGET_FILE:adhroll-report>")
else()
  list(APPEND adhroll_programs ADHROLL_REPORT="")
endif()
function(adhroll_reliability_test name)
  adhroll_test(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE adhroll_tools_common)
  target_compile_definitions(${name} PRIVATE ${adhroll_programs})
  add_dependencies(${name} adhroll_cli adhroll-figures)
  foreach(t adhroll-generate adhroll-report)
    if(TARGET ${t})
      add_dependencies(${name} ${t})
    endif()
  endforeach()
endfunction()

adhroll_reliability_test(test_input)
adhroll_reliability_test(test_cli)
target_link_libraries(test_cli PRIVATE adhroll_cli_commands nlohmann_json::nlohmann_json)
adhroll_reliability_test(test_cli_people)  # --format, SI flags, aliases, lists, the tool's own error words
target_link_libraries(test_cli_people PRIVATE nlohmann_json::nlohmann_json)
adhroll_reliability_test(test_cli_sphere)  # `adhroll sphere` against the library, its refusals and help
target_link_libraries(test_cli_sphere PRIVATE nlohmann_json::nlohmann_json)
adhroll_reliability_test(test_corrupt_tables)
target_link_libraries(test_corrupt_tables PRIVATE hdf5::hdf5)  # it damages copies of the default table
if(TARGET adhroll_generator)
  adhroll_reliability_test(test_generator)
  target_link_libraries(test_generator PRIVATE adhroll_generator)
endif()
adhroll_reliability_test(test_fuzz_regressions)
target_link_libraries(test_fuzz_regressions PRIVATE adhroll_cli_commands)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(test_fuzz_regressions PRIVATE ADHROLL_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")

# Thread safety (Catch2 tag [threads]; ctest label "threads", which the tsan test preset selects).
add_executable(test_threads test_threads.cpp $<TARGET_OBJECTS:adhroll_test_main>)
target_link_libraries(test_threads PRIVATE adhroll::adhroll adhroll_internal adhroll_tools_common Catch2::Catch2 Threads::Threads adhroll_warnings)
target_compile_definitions(test_threads PRIVATE ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")
catch_discover_tests(test_threads PROPERTIES LABELS threads)

# The paper's figures (tag [paper]): the data and `adhroll figures` (paper/).
adhroll_test(test_paper test_paper.cpp)
target_link_libraries(test_paper PRIVATE adhroll_paper adhroll_tools_common nlohmann_json::nlohmann_json)

# Recorded outputs (tests/recorded/recorded.py): the command line's and the Python module's results for a
# fixed set of queries, recorded before a refactor, must come back identical as parsed doubles.
set(adhroll_recorded_args check --cli $<TARGET_FILE:adhroll_cli> --data ${CMAKE_CURRENT_SOURCE_DIR}/data/recorded_outputs.json)
if(ADHROLL_BUILD_PYTHON)
  add_test(NAME recorded_outputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recorded/recorded.py ${adhroll_recorded_args})
  set_tests_properties(recorded_outputs PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
else()
  add_test(NAME recorded_outputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recorded/recorded.py ${adhroll_recorded_args} --cli-only)
endif()

# The docs' performance figures (scripts/perf-figures.py): every marked figure as bench/results gives it, and
# none outside a marker; and the checker itself on a small tree of its own (a wrong figure must fail).
add_test(NAME perf_figures COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/perf-figures.py --root
                                   ${PROJECT_SOURCE_DIR})
add_test(NAME perf_figures_selftest COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/perf_figures_selftest.py)
