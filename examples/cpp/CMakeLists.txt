# The C++ SI example: a C++-only project using the installed adhroll package.
cmake_minimum_required(VERSION 3.20)
project(adhroll_example_cpp LANGUAGES CXX)
find_package(adhroll CONFIG REQUIRED)
add_executable(si_units si_units.cpp)
target_link_libraries(si_units PRIVATE adhroll::adhroll)
