# adhroll-generate: solves the exact model and writes tables through the library's internal interface
# (adhroll_internal: the table's writer and reader, the HDF5 layer). Its verification takes a second opinion from
# GSL (second_opinion.cpp), which is GPL-3: GSL is linked here and in the tests, never into the runtime library.
find_package(Threads REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)
find_package(GSL REQUIRED)

add_library(adhroll_generator STATIC build.cpp spec.cpp second_opinion.cpp lj_build.cpp)
target_include_directories(adhroll_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adhroll_generator PUBLIC adhroll adhroll_internal GSL::gsl PRIVATE Threads::Threads adhroll_warnings)

add_executable(adhroll-generate main.cpp)
set_target_properties(adhroll-generate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll-generate PRIVATE adhroll_generator adhroll_tools_common CLI11::CLI11 adhroll_warnings)
include(GNUInstallDirs)
install(TARGETS adhroll-generate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
