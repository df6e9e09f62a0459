# bench/: adhroll-bench (Google Benchmark timings) and adhroll-report (speed against error, REPORT.md + PNG).
# Both binaries land in the build directory's top, beside adhroll and adhroll-generate.
find_package(benchmark REQUIRED)

# What the figures were built with: they are published next to the compiler and flags (engineering.md).
# A configured header, not -D definitions, so that flags with spaces and quotes survive intact.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _adhroll_bt)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_adhroll_bt}} [${CMAKE_BUILD_TYPE}]" _adhroll_flags)
configure_file(build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp @ONLY)

add_executable(adhroll-bench bench.cpp)
set_target_properties(adhroll-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-bench PRIVATE adhroll::adhroll benchmark::benchmark adhroll_warnings)
target_include_directories(adhroll-bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# Runs every benchmark once, briefly: proves they still build and run, asserts nothing about speed.
add_test(NAME bench_smoke COMMAND adhroll-bench --benchmark_min_time=0.01)
