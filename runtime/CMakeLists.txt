add_library(adhroll
  src/material.cpp
  src/exact.cpp
)
add_library(adhroll::adhroll ALIAS adhroll)
target_include_directories(adhroll PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(adhroll PRIVATE Boost::headers adhroll_warnings)
target_compile_features(adhroll PUBLIC cxx_std_17)

# The CLI's commands as a library, so that tests and the fuzzer call them in-process.
add_library(adhroll_cli_commands STATIC cli/args.cpp cli/commands.cpp)
target_include_directories(adhroll_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(adhroll_cli_commands PUBLIC adhroll PRIVATE adhroll_warnings)

add_executable(adhroll_cli cli/main.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll_cli_commands adhroll_warnings)
