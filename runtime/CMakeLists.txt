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

add_executable(adhroll_cli cli/main.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll adhroll_warnings)
