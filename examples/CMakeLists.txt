# The examples the README shows, each run by a ctest test: the C and C++ ones as downstream projects built
# against a scratch install of the package (like tests/consumer/), the Python ones on the built module.
adhroll_consumer_test(example_c ${CMAKE_CURRENT_SOURCE_DIR}/c C contact_cycle)
adhroll_consumer_test(example_cpp_si ${CMAKE_CURRENT_SOURCE_DIR}/cpp CXX si_units)
adhroll_consumer_test(example_cpp_quickstart ${CMAKE_CURRENT_SOURCE_DIR}/cpp CXX quickstart)
if(ADHROLL_BUILD_PYTHON)
  set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  add_test(NAME example_python_basics COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/basics.py)
  add_test(NAME example_python_hysteresis_loop
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/hysteresis_loop.py
                   ${CMAKE_CURRENT_BINARY_DIR}/hysteresis_loop.png)
  set_tests_properties(example_python_basics example_python_hysteresis_loop PROPERTIES ENVIRONMENT "${env}")
endif()
# The README's example blocks are these files, verbatim.
add_test(NAME readme_examples_match COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
         -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.cmake)
