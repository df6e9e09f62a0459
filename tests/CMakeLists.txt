find_package(Catch2 REQUIRED)
include(Catch)

add_library(adhroll_test_main OBJECT test_main.cpp)
target_link_libraries(adhroll_test_main PUBLIC Catch2::Catch2)

# One executable per area; ctest sees every TEST_CASE through catch_discover_tests.
function(adhroll_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:adhroll_test_main>)
  target_link_libraries(${name} PRIVATE adhroll::adhroll Catch2::Catch2 Boost::headers adhroll_warnings)
  catch_discover_tests(${name})
endfunction()

adhroll_test(test_exact test_exact.cpp)
adhroll_test(test_cylinder test_cylinder.cpp)
