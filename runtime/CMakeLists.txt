# The default table, embedded as an HDF5 file image (assembled from tables/default.h5 with .incbin;
# the generated .S lives in the build tree, never in the source tree).
set(ADHROLL_DEFAULT_TABLE "${PROJECT_SOURCE_DIR}/tables/default.h5" CACHE FILEPATH "Table embedded in the library")
if(EXISTS "${ADHROLL_DEFAULT_TABLE}")
  set(ADHROLL_EMBED_DIRECTIVE ".incbin \"${ADHROLL_DEFAULT_TABLE}\"")
  set(ADHROLL_EMBED_DEPENDS "${ADHROLL_DEFAULT_TABLE}")
else()
  # Bootstrap only: without a table, TableSet::embedded() raises adhroll::Error saying so.
  message(WARNING "ADHROLL_DEFAULT_TABLE=${ADHROLL_DEFAULT_TABLE} does not exist: the library embeds no table")
  set(ADHROLL_EMBED_DIRECTIVE "")
  set(ADHROLL_EMBED_DEPENDS "")
endif()
enable_language(ASM)
configure_file(src/embedded.S.in ${CMAKE_CURRENT_BINARY_DIR}/embedded.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/embedded.S PROPERTIES OBJECT_DEPENDS "${ADHROLL_EMBED_DEPENDS}")
# The default Lennard-Jones table, embedded the same way (LJTable::embedded()).
set(ADHROLL_LJ_TABLE "${PROJECT_SOURCE_DIR}/tables/lennard_jones.h5" CACHE FILEPATH "Lennard-Jones table embedded in the library")
if(EXISTS "${ADHROLL_LJ_TABLE}")
  set(ADHROLL_EMBED_LJ_DIRECTIVE ".incbin \"${ADHROLL_LJ_TABLE}\"")
  set(ADHROLL_EMBED_LJ_DEPENDS "${ADHROLL_LJ_TABLE}")
else()
  message(STATUS "ADHROLL_LJ_TABLE=${ADHROLL_LJ_TABLE} does not exist: the library embeds no Lennard-Jones table")
  set(ADHROLL_EMBED_LJ_DIRECTIVE "")
  set(ADHROLL_EMBED_LJ_DEPENDS "")
endif()
configure_file(src/embedded_lj.S.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_lj.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/embedded_lj.S PROPERTIES OBJECT_DEPENDS "${ADHROLL_EMBED_LJ_DEPENDS}")

add_library(adhroll
  src/buffer.cpp
  src/material.cpp
  src/exact.cpp
  src/lennard_jones.cpp
  src/lj_mesh.cpp
  src/lj_solver.cpp
  src/lj_family.cpp
  src/lj_table.cpp
  src/lj_table_asperity.cpp
  src/lj_asperity.cpp
  src/family.cpp
  src/asperity.cpp
  src/table.cpp
  src/h5.cpp
  src/embedded.cpp
  src/cylinder_engine.cpp
  src/cylinder.cpp
  src/evaluation.cpp
  src/sphere.cpp
  src/sphere_contact.cpp
  src/contact.cpp
  src/model.cpp
  src/si.cpp
  src/c_api.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded.S
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_lj.S
)
add_library(adhroll::adhroll ALIAS adhroll)
# family.cpp passes 8-double vectors between always-inline functions of its own; g++ and clang warn that
# their by-value ABI depends on AVX-512 (-Wpsabi), which cannot matter for functions that are never called.
set_source_files_properties(src/family.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>")
# version.hpp is generated from project(VERSION) into the build tree and installed with the other headers.
configure_file(include/adhroll/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/adhroll/version.hpp @ONLY)
target_include_directories(adhroll PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(adhroll PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${ADHROLL_XXHASH_INCLUDE_DIR})
# Boost is header-only and private: consumers never see it. HDF5: the imported targets in the build tree;
# the installed package names its libraries by path, which the exported target records, so the package
# config needs no FindHDF5 (which would require the C language).
set(adhroll_hdf5_installed "")
foreach(lib ${HDF5_HL_LIBRARIES} ${HDF5_LIBRARIES})
  list(APPEND adhroll_hdf5_installed "$<INSTALL_INTERFACE:${lib}>")
endforeach()
# Eigen (header-only, private): the Lennard-Jones solver's dense algebra.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(adhroll PRIVATE $<BUILD_INTERFACE:Boost::headers> $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:hdf5::hdf5_hl> $<BUILD_INTERFACE:hdf5::hdf5> ${adhroll_hdf5_installed}
  ${ADHROLL_XXHASH_LIBRARY} $<BUILD_INTERFACE:adhroll_warnings>)
target_compile_features(adhroll PUBLIC cxx_std_17)

# The library's internal interface, never installed: the engine's headers (runtime/internal/adhroll/detail:
# the cylinder engine, the curve family, the schema, the root finders, the argument checks) and the table's
# reader and writer with the HDF5 layer, for the generator, the tests, the benchmarks and the figures.
add_library(adhroll_internal INTERFACE)
target_include_directories(adhroll_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(adhroll_internal INTERFACE adhroll hdf5::hdf5 Boost::headers Eigen3::Eigen)


# Installation: headers, the library (with its embedded table), the default table file, and an
# exported package (find_package(adhroll CONFIG REQUIRED) -> adhroll::adhroll).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/adhroll DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/adhroll/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adhroll)
install(TARGETS adhroll EXPORT adhrollTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(EXISTS "${ADHROLL_DEFAULT_TABLE}")
  install(FILES "${ADHROLL_DEFAULT_TABLE}" DESTINATION ${CMAKE_INSTALL_DATADIR}/adhroll)
endif()
install(EXPORT adhrollTargets NAMESPACE adhroll:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
# The C++ runtime a C-only consumer must add when it links this static library with its C compiler: the
# libraries the C++ compiler links implicitly beyond those of the C compiler (libstdc++ and libm with g++).
set(ADHROLL_CXX_RUNTIME_LIBRARIES ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
list(REMOVE_ITEM ADHROLL_CXX_RUNTIME_LIBRARIES ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
list(REMOVE_DUPLICATES ADHROLL_CXX_RUNTIME_LIBRARIES)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/adhrollConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/adhrollConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
