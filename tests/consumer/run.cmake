# ctest driver: install the build tree into a scratch prefix, configure and build one downstream project
# (SOURCE_DIR) against it with find_package(adhroll CONFIG REQUIRED), and run its program.
#   -DBUILD_DIR=  the adhroll build tree        -DSOURCE_DIR=  the downstream project
#   -DWORK=       scratch directory (wiped)      -DFLAGS=       compile and link flags of the tree (sanitizers)
#   -DLANG=       C or CXX (which flags variable FLAGS sets)
#   -DPROGRAM=    the program to run (default: consumer), given the installed default table as its argument
set(prefix "${WORK}/prefix")
if(NOT PROGRAM)
  set(PROGRAM consumer)
endif()
file(REMOVE_RECURSE "${WORK}")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR};-B;${WORK}/build;-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release;-DCMAKE_${LANG}_FLAGS=${FLAGS};-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}"
    "${CMAKE_COMMAND};--build;${WORK}/build"
    "${WORK}/build/${PROGRAM};${prefix}/share/adhroll/default.h5")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "${out}")
