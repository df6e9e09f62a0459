# paper/: the paper's figures 3-7 (and Figs. 8 and 9 beyond it: the phase average, mu_r against the load) as a library (figures.hpp: their data; output.hpp: `adhroll-figures`,
# which writes CSV and draws them with the checked-in gnuplot scripts fig3.gp .. fig9.gp). Used by
# tests/test_paper.cpp and by the `adhroll` tool. Internal: never installed.
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)

# The scripts are compiled in (.incbin, as the default table is), so that `adhroll-figures` works from any
# directory; editing one rebuilds the library.
set(scripts "")
set(ADHROLL_PAPER_SCRIPTS "")
foreach(n 3 4 5 6 7 8 9)
  set(gp "${CMAKE_CURRENT_SOURCE_DIR}/fig${n}.gp")
  list(APPEND scripts "${gp}")
  string(APPEND ADHROLL_PAPER_SCRIPTS
    "    .global adhroll_paper_fig${n}_gp\nadhroll_paper_fig${n}_gp:\n    .incbin \"${gp}\"\n    .byte 0\n")
endforeach()
enable_language(ASM)
configure_file(scripts.S.in ${CMAKE_CURRENT_BINARY_DIR}/scripts.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/scripts.S PROPERTIES OBJECT_DEPENDS "${scripts}")

add_library(adhroll_paper STATIC figures.cpp output.cpp ${CMAKE_CURRENT_BINARY_DIR}/scripts.S)
target_include_directories(adhroll_paper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adhroll_paper PUBLIC adhroll adhroll_internal
  PRIVATE adhroll_tools_common Boost::headers nlohmann_json::nlohmann_json Threads::Threads adhroll_warnings)
