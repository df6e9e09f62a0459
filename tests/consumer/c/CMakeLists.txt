# A downstream C project (C only: no C++ language enabled) that finds the installed adhroll package and
# calls the C API, compiled as strict C99 with warnings as errors.
cmake_minimum_required(VERSION 3.20)
project(adhroll_consumer_c LANGUAGES C)
find_package(adhroll 0.1 CONFIG REQUIRED)
add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(consumer PRIVATE adhroll::adhroll)
