# The programs over the library: `adhroll`, the query tool (docs/design.md, "The adhroll command line"),
# and `adhroll-figures`, the paper's figures (paper/). Each only parses its arguments, calls the library
# and prints.
find_package(CLI11 2 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)
include(GNUInstallDirs)

# The query commands are a library, so that the tests and the fuzzer call them in-process.
add_library(adhroll_cli_commands STATIC cli/commands.cpp cli/options.cpp)
target_include_directories(adhroll_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(adhroll_cli_commands PUBLIC adhroll PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json adhroll_warnings)

add_executable(adhroll_cli cli/main.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll_cli_commands adhroll_warnings)
install(TARGETS adhroll_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(adhroll-figures figures/main.cpp)
set_target_properties(adhroll-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-figures PRIVATE adhroll_paper adhroll_tools_common CLI11::CLI11 adhroll_warnings)
install(TARGETS adhroll-figures RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `adhroll-lj-figures`: the Lennard-Jones and Maugis-Dugdale laws compared (docs/model.md §12), drawn with the
# gnuplot scripts in lj_figures/. Not installed.
add_executable(adhroll-lj-figures lj_figures/main.cpp)
set_target_properties(adhroll-lj-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-lj-figures PRIVATE adhroll adhroll_tools_common CLI11::CLI11 Boost::headers adhroll_warnings)
target_compile_definitions(adhroll-lj-figures PRIVATE ADHROLL_LJ_FIGURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lj_figures")
