# A downstream C++ project (C++ only: no C language enabled) that finds the installed adhroll package.
cmake_minimum_required(VERSION 3.20)
project(adhroll_consumer_cxx LANGUAGES CXX)
find_package(adhroll 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE adhroll::adhroll)
