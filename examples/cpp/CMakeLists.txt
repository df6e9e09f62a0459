# The C++ examples: a C++-only project using the installed adhroll package.
cmake_minimum_required(VERSION 3.21)
project(adhroll_example_cpp LANGUAGES CXX)
find_package(adhroll CONFIG REQUIRED)
foreach(example quickstart si_units)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE adhroll::adhroll)
endforeach()
