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

add_library(adhroll
  src/material.cpp
  src/exact.cpp
  src/family.cpp
  src/asperity.cpp
  src/table.cpp
  src/h5.cpp
  src/embedded.cpp
  src/cylinder.cpp
  src/contact.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded.S
)
add_library(adhroll::adhroll ALIAS adhroll)
target_include_directories(adhroll PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(adhroll PRIVATE ${HDF5_INCLUDE_DIRS} ${ADHROLL_XXHASH_INCLUDE_DIR})
target_link_libraries(adhroll PRIVATE Boost::headers ${HDF5_HL_LIBRARIES} ${HDF5_LIBRARIES} ${ADHROLL_XXHASH_LIBRARY}
                      $<BUILD_INTERFACE:adhroll_warnings>)
target_compile_features(adhroll PUBLIC cxx_std_17)

# The CLI's commands as a library, so that tests and the fuzzer call them in-process.
add_library(adhroll_cli_commands STATIC cli/args.cpp cli/commands.cpp cli/figures.cpp)
target_include_directories(adhroll_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(adhroll_cli_commands PUBLIC adhroll PRIVATE adhroll_warnings)

add_executable(adhroll_cli cli/main.cpp)
set_target_properties(adhroll_cli PROPERTIES OUTPUT_NAME adhroll RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(adhroll_cli PRIVATE adhroll_cli_commands adhroll_warnings)

# Installation: headers, the library (with its embedded table), the default table file, and an
# exported package (find_package(adhroll CONFIG REQUIRED) -> adhroll::adhroll).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/adhroll DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS adhroll EXPORT adhrollTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS adhroll_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(EXISTS "${ADHROLL_DEFAULT_TABLE}")
  install(FILES "${ADHROLL_DEFAULT_TABLE}" DESTINATION ${CMAKE_INSTALL_DATADIR}/adhroll)
endif()
install(EXPORT adhrollTargets NAMESPACE adhroll:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/adhrollConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/adhrollConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/adhrollConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/adhroll)
