# The programs over the library: `adhroll`, the query tool (docs/design.md, "The adhroll command line"),
# and `adhroll-figures`, the paper's figures (paper/). Each only parses its arguments, calls the library
# and prints.
find_package(CLI11 2 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)
include(GNUInstallDirs)

# The query commands are a library, so that the tests and the fuzzer call them in-process.
# One file per command (asperity, cylinder, sphere, info), the flag groups they share (flags), the output formats
# (output) and the tool itself (commands: help, version, errors).
add_library(adhroll_cli_commands STATIC cli/commands.cpp cli/options.cpp cli/flags.cpp cli/output.cpp
            cli/asperity.cpp cli/cylinder.cpp cli/sphere.cpp cli/info.cpp)
target_include_directories(adhroll_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(adhroll_cli_commands PUBLIC adhroll CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE adhroll_tools_text adhroll_warnings)

add_executable(adhroll_cli cli/main.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll_cli_commands adhroll_warnings)
install(TARGETS adhroll_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(adhroll-figures figures/main.cpp)
set_target_properties(adhroll-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-figures PRIVATE adhroll_paper adhroll_tools_common CLI11::CLI11 adhroll_warnings)
install(TARGETS adhroll-figures RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `adhroll-sphere-figures`: the rough sphere's figures' data (docs/figures/sphere_*.csv); sphere_figures/plot.py
# draws them. It reuses the tests' explicit tracking (tests/sphere_tracking.hpp).
add_executable(adhroll-sphere-figures sphere_figures/main.cpp)
set_target_properties(adhroll-sphere-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(adhroll-sphere-figures PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(adhroll-sphere-figures PRIVATE adhroll CLI11::CLI11 Boost::headers adhroll_warnings)

# `adhroll-lj-figures`: the Lennard-Jones and Maugis-Dugdale laws compared (docs/model.md §15), drawn with the
# gnuplot scripts in lj_figures/. Not installed.
add_executable(adhroll-lj-figures lj_figures/main.cpp)
set_target_properties(adhroll-lj-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-lj-figures PRIVATE adhroll adhroll_tools_common CLI11::CLI11 Boost::headers adhroll_warnings)
target_compile_definitions(adhroll-lj-figures PRIVATE ADHROLL_LJ_FIGURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lj_figures")
