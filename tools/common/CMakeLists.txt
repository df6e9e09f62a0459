# What adhroll's programs (adhroll, adhroll-generate, adhroll-report) and tests share: the time, whole-file
# I/O, running another program, and gnuplot. Internal: never installed.
find_package(Threads REQUIRED)
add_library(adhroll_tools_common STATIC src/time.cpp src/files.cpp src/process.cpp src/gnuplot.cpp)
target_include_directories(adhroll_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(adhroll_tools_common PUBLIC adhroll PRIVATE Threads::Threads adhroll_warnings)

# The header-only text helpers (edit_distance.hpp), for surfaces that link none of the above (the Python module).
add_library(adhroll_tools_text INTERFACE)
target_include_directories(adhroll_tools_text INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
