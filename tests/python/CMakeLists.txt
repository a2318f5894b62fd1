# The Python module's tests (pytest), run with the built module on the path and the command line beside it
# for the agreement tests, and the example of analysis/python. In the sanitizer build the extension needs
# the sanitizer runtimes loaded before python starts (LD_PRELOAD), and python's own allocations, freed by no
# one at exit, are no finding: leak detection is off for these tests only.
if(NOT HELICOSEIR_BUILD_PYTHON)
  return()
endif()
set(helicoseir_python_env PYTHONPATH=${HELICOSEIR_PYTHON_BUILD_DIR} HELICOSEIR_BINARY=$<TARGET_FILE:helicoseir>
  PYTHONDONTWRITEBYTECODE=1)
if(HELICOSEIR_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND helicoseir_python_env LD_PRELOAD=${asan}:${ubsan} ASAN_OPTIONS=detect_leaks=0)
endif()

add_test(NAME python.module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.module PROPERTIES ENVIRONMENT "${helicoseir_python_env}" TIMEOUT 1200)

# The example writes its figure; the test checks it is a PNG of the size asked for.
add_test(NAME python.example_figure
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py
    ${PROJECT_SOURCE_DIR}/analysis/python/diagram_and_data.py ${CMAKE_CURRENT_BINARY_DIR}/example)
set_tests_properties(python.example_figure PROPERTIES ENVIRONMENT "${helicoseir_python_env}" TIMEOUT 900)

# cmake --install (into a staging root) puts the module on the interpreter's path under the install prefix.
# Not in the sanitizer build, whose module needs the sanitizer runtime preloaded.
if(NOT HELICOSEIR_SANITIZE)
  add_test(NAME python.install_location
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py ${PROJECT_BINARY_DIR}
      ${CMAKE_INSTALL_PREFIX} ${HELICOSEIR_PYTHON_INSTALL_DIR} ${CMAKE_CURRENT_BINARY_DIR}/staged)
  set_tests_properties(python.install_location PROPERTIES TIMEOUT 300)
endif()
