# libFuzzer targets (fuzz/README.md). Configure with the `fuzz` preset: clang++, every target built with
# -fsanitize=fuzzer-no-link,address,undefined (coverage for the fuzzer, ASan+UBSan for the findings);
# the fuzz targets themselves link -fsanitize=fuzzer (libFuzzer's main).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ADHROLL_BUILD_FUZZ=ON needs clang++ (libFuzzer); use `cmake --preset fuzz`")
endif()

set(ADHROLL_FUZZ_CORPUS "${CMAKE_CURRENT_BINARY_DIR}/corpus")

# Seed tables for fuzz_table_image: the default table is 10 MB, too big to mutate well, so two small
# valid tables are made with reduced specs (corpus/*.spec) by the generator of this build.
set(seed_tables "")
if(TARGET adhroll-generate)
  foreach(spec small tiny)
    set(out "${ADHROLL_FUZZ_CORPUS}/table_image/${spec}.h5")
    add_custom_command(OUTPUT "${out}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${ADHROLL_FUZZ_CORPUS}/table_image"
      COMMAND adhroll-generate --spec "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${spec}.spec" --out "${out}"
      DEPENDS adhroll-generate "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${spec}.spec"
      COMMENT "Generating the fuzz seed table ${spec}.h5"
      VERBATIM)
    list(APPEND seed_tables "${out}")
  endforeach()
  add_custom_target(fuzz_seed_tables ALL DEPENDS ${seed_tables})
else()
  message(WARNING "fuzz: no adhroll-generate in this build (ADHROLL_BUILD_GENERATOR=OFF): no seed tables")
endif()

function(adhroll_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  if(TARGET fuzz_seed_tables)
    add_dependencies(${name} fuzz_seed_tables)
  endif()
endfunction()

adhroll_fuzzer(fuzz_table_image)
target_link_libraries(fuzz_table_image PRIVATE adhroll::adhroll)

adhroll_fuzzer(fuzz_cli_args)
target_link_libraries(fuzz_cli_args PRIVATE adhroll_cli_commands)
target_compile_definitions(fuzz_cli_args PRIVATE ADHROLL_FUZZ_SMALL_TABLE="${ADHROLL_FUZZ_CORPUS}/table_image/tiny.h5")

# Regressions: each target replays its seeds and every saved finding (fuzz/regressions/<target>/) once.
# (libFuzzer runs the files it is given and exits; it fuzzes only when given a directory.)
foreach(target table_image cli_args)
  file(GLOB found CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*")
  if(target STREQUAL "table_image")
    # HDF5's own findings: the loader now refuses them before HDF5 parses them (fuzz/README.md).
    file(GLOB hdf5_findings CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/findings/hdf5/*")
    list(APPEND found ${hdf5_findings})
  endif()
  list(FILTER found EXCLUDE REGEX "README")
  if(target STREQUAL "table_image")
    set(seeds ${seed_tables})
  else()
    file(GLOB seeds CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/cli_args/*")
  endif()
  if(seeds OR found)
    # The limits of fuzz/run.sh: a hang or a runaway allocation fails the test instead of stalling it.
    add_test(NAME fuzz_${target}_regressions
             COMMAND fuzz_${target} -timeout=30 -rss_limit_mb=2048 -malloc_limit_mb=131072 ${seeds} ${found})
    set_tests_properties(fuzz_${target}_regressions PROPERTIES LABELS fuzz
      ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  endif()
endforeach()
