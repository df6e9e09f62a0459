# bench/: adhroll-bench (Google Benchmark timings) and adhroll-report (speed against error, REPORT.md + PNG).
# Both binaries land in the build directory's top, beside adhroll and adhroll-generate.
find_package(benchmark REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)

# What the figures were built with: they are published next to the compiler and flags.
# A configured header, not -D definitions, so that flags with spaces and brackets survive intact.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _adhroll_bt)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_adhroll_bt}} [${CMAKE_BUILD_TYPE}]" _adhroll_flags)
configure_file(build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp @ONLY)

add_executable(adhroll-bench bench.cpp bench_cylinder.cpp bench_sphere.cpp bench_lennard_jones.cpp)
set_target_properties(adhroll-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-bench PRIVATE adhroll::adhroll adhroll_internal benchmark::benchmark adhroll_warnings)
target_include_directories(adhroll-bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# BM_TableLoad reads the shipped table itself (file and image paths).
target_compile_definitions(adhroll-bench PRIVATE ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")

# Runs every benchmark once, briefly: proves they still build and run, asserts nothing about speed.
add_test(NAME bench_smoke COMMAND adhroll-bench --benchmark_min_time=0.01)

# adhroll-bench-embed: the C API and the Python module beside the C++ calls, in one run (embeds Python).
if(TARGET adhroll_python)
  # Imported targets are per directory: find them again (the same cached interpreter as python/).
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  find_package(pybind11 CONFIG REQUIRED)
  add_executable(adhroll-bench-embed bench_embed.cpp)
  set_target_properties(adhroll-bench-embed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(adhroll-bench-embed PRIVATE adhroll::adhroll benchmark::benchmark pybind11::embed adhroll_warnings)
  target_include_directories(adhroll-bench-embed PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_definitions(adhroll-bench-embed PRIVATE ADHROLL_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(adhroll-bench-embed adhroll_python)
  add_test(NAME bench_embed_smoke COMMAND adhroll-bench-embed --benchmark_min_time=0.01)
endif()

# adhroll-report generates its coarse and fine tables with adhroll-generate (found beside itself).
if(TARGET adhroll-generate)
  # One file per section of REPORT.md (report/report.hpp lists them).
  add_executable(adhroll-report report/main.cpp report/environment.cpp report/queries.cpp report/measure.cpp
                 report/asperity_methods.cpp report/cylinder.cpp report/stages.cpp report/lammps.cpp
                 report/rolling.cpp report/speed_vs_error.cpp report/details.cpp report/embedding.cpp
                 report/lennard_jones.cpp)
  set_target_properties(adhroll-report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  find_package(nlohmann_json 3.2 CONFIG REQUIRED)
  target_link_libraries(adhroll-report PRIVATE adhroll::adhroll adhroll_internal adhroll_tools_common CLI11::CLI11 nlohmann_json::nlohmann_json adhroll_warnings)
  target_include_directories(adhroll-report PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(adhroll-report PRIVATE ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")
  add_dependencies(adhroll-report adhroll-generate)
  # A small run (one generated table, few points, no plot) into the build tree: the report still works.
  add_test(NAME bench_report_smoke
           COMMAND adhroll-report --quick --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/report-smoke)
endif()
