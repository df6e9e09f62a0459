# The C example: a C-only project using the installed adhroll package.
cmake_minimum_required(VERSION 3.20)
project(adhroll_example_c LANGUAGES C)
find_package(adhroll CONFIG REQUIRED)
add_executable(contact_cycle contact_cycle.c)
set_target_properties(contact_cycle PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(contact_cycle PRIVATE -Wall -Wextra -Werror)
target_link_libraries(contact_cycle PRIVATE adhroll::adhroll)
