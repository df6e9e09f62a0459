# adhroll-generate: solves the exact model and writes tables. (It may link GSL; the runtime may not.
# It currently needs nothing beyond the library.)
add_library(adhroll_generator STATIC build.cpp spec.cpp)
target_include_directories(adhroll_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(adhroll_generator PUBLIC adhroll::adhroll Threads::Threads PRIVATE adhroll_warnings)

add_executable(adhroll-generate main.cpp)
set_target_properties(adhroll-generate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-generate PRIVATE adhroll_generator adhroll_warnings)
