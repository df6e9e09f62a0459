# A downstream project: finds the installed adhroll package and links it (run by the consumer test).
cmake_minimum_required(VERSION 3.20)
project(adhroll_consumer LANGUAGES C CXX)
find_package(adhroll 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE adhroll::adhroll)
