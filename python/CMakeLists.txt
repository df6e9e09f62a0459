# The Python module `adhroll` (pybind11 + NumPy, from Debian), built as a package directory in
# build/<preset>/python/adhroll: PYTHONPATH=build/<preset>/python makes it importable. `cmake --install`
# puts it in <prefix>/${ADHROLL_PYTHON_INSTALL_DIR}/adhroll.
#
# Debian's /usr/bin/python3 is used by default, not the first python3 on PATH (which may be another
# interpreter that does not see Debian's python3-numpy): override with -DPython3_EXECUTABLE=...
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.6 CONFIG REQUIRED)  # after Python3: pybind11 then uses the interpreter found above

set(ADHROLL_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")

set(adhroll_py_dir ${PROJECT_BINARY_DIR}/python/adhroll)
pybind11_add_module(adhroll_python MODULE src/module.cpp src/common.cpp src/asperity.cpp src/contact.cpp
                    src/cylinder.cpp src/si.cpp)
set_target_properties(adhroll_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${adhroll_py_dir})
target_link_libraries(adhroll_python PRIVATE adhroll::adhroll adhroll_warnings)

# The pure-Python files of the package, copied beside the extension (re-copied when they change).
set(adhroll_py_files __init__.py si.py)
foreach(f ${adhroll_py_files})
  configure_file(adhroll/${f} ${adhroll_py_dir}/${f} COPYONLY)
endforeach()

install(TARGETS adhroll_python LIBRARY DESTINATION ${ADHROLL_PYTHON_INSTALL_DIR}/adhroll)
list(TRANSFORM adhroll_py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/adhroll/)
install(FILES ${adhroll_py_files} DESTINATION ${ADHROLL_PYTHON_INSTALL_DIR}/adhroll)

if(ADHROLL_BUILD_TESTS)
  # The pytest suite, on the built package.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ADHROLL_CLI=$<TARGET_FILE:adhroll_cli>;ADHROLL_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;ADHROLL_DEFAULT_TABLE_PATH=${PROJECT_SOURCE_DIR}/tables/default.h5")
endif()
