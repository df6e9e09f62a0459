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
pybind11_add_module(adhroll_python MODULE src/module.cpp src/common.cpp src/calls.cpp src/asperity.cpp
                    src/contact.cpp src/cylinder.cpp src/sphere.cpp src/si.cpp)
set_target_properties(adhroll_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${adhroll_py_dir})
target_link_libraries(adhroll_python PRIVATE adhroll::adhroll adhroll_tools_text adhroll_warnings)

# The package's own files (its Python modules, type stubs and py.typed), copied beside the extension
# (re-copied when they change; a file added to python/adhroll/ is picked up at the next configure).
file(GLOB adhroll_py_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/adhroll CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/adhroll/*.py ${CMAKE_CURRENT_SOURCE_DIR}/adhroll/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/adhroll/py.typed)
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
  set(adhroll_pytest_env "ADHROLL_CLI=$<TARGET_FILE:adhroll_cli>;ADHROLL_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;ADHROLL_DEFAULT_TABLE_PATH=${PROJECT_SOURCE_DIR}/tables/default.h5")
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;${adhroll_pytest_env}")
  # The same suite against the package as pip installs it (pyproject.toml, setup.py) into a fresh virtual
  # environment, with this build's module (no second CMake build); it also builds a wheel.
  add_test(NAME python_pip_install
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_installed.py --source ${PROJECT_SOURCE_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/pip-install-check --prebuilt ${adhroll_py_dir})
  set_tests_properties(python_pip_install PROPERTIES ENVIRONMENT "${adhroll_pytest_env}" TIMEOUT 600)
endif()
