# adhroll inside LAMMPS (lammps/README.md): the styles, the adhroll-lammps executable, their tests, and the
# plugin glue where the LAMMPS found has the PLUGIN package. Included by the top-level CMakeLists.txt only when
# find_package(LAMMPS) succeeds.
find_package(MPI REQUIRED COMPONENTS CXX)

# The styles, as a library that the executable (and the plugin) link.
add_library(adhroll_lammps_styles STATIC
  src/adhroll_lammps_common.cpp
  src/fix_adhroll_base.cpp
  src/fix_adhroll_wall.cpp
  src/fix_adhroll_roll.cpp
  src/fix_adhroll_pair_history.cpp
  src/pair_adhroll.cpp
  src/register.cpp)
target_include_directories(adhroll_lammps_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(adhroll_lammps_styles PUBLIC adhroll::adhroll LAMMPS::lammps MPI::MPI_CXX PRIVATE adhroll_warnings)
# The installed headers need a declaration Debian's fmt 9 lacks (src/lammps_headers.h).
target_compile_definitions(adhroll_lammps_styles PUBLIC ADHROLL_LAMMPS_FMT_COMPAT)
# LAMMPS's headers are not -Wpedantic clean; ours are.
target_compile_options(adhroll_lammps_styles PRIVATE -Wno-unused-parameter)
set_target_properties(adhroll_lammps_styles PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "")

add_executable(adhroll-lammps src/main.cpp)
# BUILD_WITH_INSTALL_RPATH: the MPI link flags carry an rpath that CMake cannot rewrite at install time.
set_target_properties(adhroll-lammps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  BUILD_WITH_INSTALL_RPATH ON)
target_link_libraries(adhroll-lammps PRIVATE adhroll_lammps_styles adhroll_warnings)
install(TARGETS adhroll-lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Plugin glue, only where LAMMPS was built with the PLUGIN package (its lammpsplugin.h is installed).
find_file(ADHROLL_LAMMPSPLUGIN_H lammpsplugin.h PATHS ${LAMMPS_INCLUDE_DIRS} /usr/include/lammps NO_DEFAULT_PATH)
if(ADHROLL_LAMMPSPLUGIN_H)
  add_library(adhrollplugin MODULE src/plugin.cpp)
  target_link_libraries(adhrollplugin PRIVATE adhroll_lammps_styles)
  set_target_properties(adhrollplugin PROPERTIES PREFIX "" SUFFIX ".so")
  message(STATUS "adhroll: LAMMPS has the PLUGIN package; building adhrollplugin.so")
else()
  message(STATUS "adhroll: LAMMPS has no PLUGIN package (no lammpsplugin.h); adhrollplugin.so is not built")
endif()

if(ADHROLL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# For LAMMPS's own Python module (python3-lammps): adhroll.lammps.register(lmp) loads this library from beside
# the package and calls adhroll_lammps_register (src/register.cpp) on the instance.
if(ADHROLL_BUILD_PYTHON)
  add_library(adhroll_lammps_python MODULE src/register.cpp)
  target_link_libraries(adhroll_lammps_python PRIVATE adhroll_lammps_styles)
  set_target_properties(adhroll_lammps_python PROPERTIES OUTPUT_NAME _lammps_styles PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/adhroll BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS adhroll_lammps_python LIBRARY DESTINATION ${ADHROLL_PYTHON_INSTALL_DIR}/adhroll)
endif()
