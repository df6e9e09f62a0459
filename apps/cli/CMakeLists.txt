# `adhroll`, the query tool (docs/design.md, "The adhroll command line"). Its commands are a library, so
# that the tests and the fuzzer call them in-process; `adhroll figures` (the paper's figures, paper/) is
# added by the executable alone, so that the fuzzer's build never writes files or runs gnuplot.
find_package(CLI11 2 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)

add_library(adhroll_cli_commands STATIC commands.cpp options.cpp)
target_include_directories(adhroll_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adhroll_cli_commands PUBLIC adhroll PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json adhroll_warnings)

add_executable(adhroll_cli main.cpp figures_command.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll_cli_commands adhroll_paper CLI11::CLI11 nlohmann_json::nlohmann_json adhroll_warnings)
