find_package(Catch2 REQUIRED)
include(Catch)

add_library(adhroll_test_main OBJECT test_main.cpp)
target_link_libraries(adhroll_test_main PUBLIC Catch2::Catch2)

# One executable per area; ctest sees every TEST_CASE through catch_discover_tests.
function(adhroll_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:adhroll_test_main>)
  target_link_libraries(${name} PRIVATE adhroll::adhroll Catch2::Catch2 Boost::headers Eigen3::Eigen adhroll_warnings)
  catch_discover_tests(${name})
endfunction()

adhroll_test(test_exact test_exact.cpp)
adhroll_test(test_cylinder test_cylinder.cpp)
adhroll_test(test_integral_equation test_integral_equation.cpp)
adhroll_test(test_contact test_contact.cpp)
adhroll_test(test_si test_si.cpp)
# The C API from C++ (its thread test runs under the tsan preset too, hence the label on the whole binary).
add_executable(test_c_api test_c_api.cpp $<TARGET_OBJECTS:adhroll_test_main>)
target_link_libraries(test_c_api PRIVATE adhroll::adhroll Catch2::Catch2 Threads::Threads adhroll_warnings)
catch_discover_tests(test_c_api PROPERTIES LABELS threads)

# Peer-code reference values live in tests/data (tests/data/README.md gives their provenance).
target_compile_definitions(test_exact PRIVATE ADHROLL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

adhroll_test(test_table test_table.cpp)
target_link_libraries(test_table PRIVATE adhroll_generator)
target_compile_definitions(test_table PRIVATE
  ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5"
  ADHROLL_DEFAULT_SPEC_PATH="${PROJECT_SOURCE_DIR}/tables/default.spec")

# The installed package works for downstream projects (find_package(adhroll CONFIG REQUIRED)) that enable
# only C++ or only C: each test installs into its own scratch prefix, builds the project and runs it.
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

# Each public header compiles on its own (one translation unit per header).
file(GLOB adhroll_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/include/adhroll/*.hpp)
set(header_sources "")
foreach(h ${adhroll_public_headers})
  string(MAKE_C_IDENTIFIER ${h} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
  file(WRITE ${src}.in "#include <${h}>\n#include <${h}>\n")
  configure_file(${src}.in ${src} COPYONLY)
  list(APPEND header_sources ${src})
endforeach()
add_library(header_check OBJECT ${header_sources})
target_link_libraries(header_check PRIVATE adhroll::adhroll Eigen3::Eigen adhroll_warnings)
target_compile_options(header_check PRIVATE -std=c++17)

# Reliability: bad input through the library and the CLI, corrupt tables, an interrupted
# generator. It runs the built programs, and damages copies of the default table with the HDF5 C API.
adhroll_test(test_reliability test_reliability.cpp)
target_include_directories(test_reliability PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(test_reliability PRIVATE ${HDF5_HL_LIBRARIES} ${HDF5_LIBRARIES})
target_compile_definitions(test_reliability PRIVATE
  ADHROLL_CLI="$<TARGET_FILE:adhroll_cli>"
  ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")
add_dependencies(test_reliability adhroll_cli)
if(TARGET adhroll-generate)
  target_compile_definitions(test_reliability PRIVATE ADHROLL_GENERATE="$<TARGET_FILE:adhroll-generate>")
  add_dependencies(test_reliability adhroll-generate)
else()
  target_compile_definitions(test_reliability PRIVATE ADHROLL_GENERATE="")
endif()

# Thread safety (Catch2 tag [threads]; ctest label "threads", which the tsan test preset selects).
add_executable(test_threads test_threads.cpp $<TARGET_OBJECTS:adhroll_test_main>)
target_link_libraries(test_threads PRIVATE adhroll::adhroll Catch2::Catch2 Threads::Threads adhroll_warnings)
target_compile_definitions(test_threads PRIVATE ADHROLL_DEFAULT_TABLE_PATH="${PROJECT_SOURCE_DIR}/tables/default.h5")
catch_discover_tests(test_threads PROPERTIES LABELS threads)

# The paper's figures (tag [paper]): the data functions and `adhroll figures` live in the CLI's command library.
adhroll_test(test_paper test_paper.cpp)
target_link_libraries(test_paper PRIVATE adhroll_cli_commands)
# test_reliability also replays the fuzz findings (fuzz/regressions/) through the fuzz targets' entry points.
target_link_libraries(test_reliability PRIVATE adhroll_cli_commands)
target_include_directories(test_reliability PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(test_reliability PRIVATE ADHROLL_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
