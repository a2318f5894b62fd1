# The Python module `helicoseir` (pybind11): in the build tree under build/python, so that the tests import
# it with PYTHONPATH=build/python; `cmake --install` puts it in the platform site directory of the
# interpreter under the install prefix (on Debian /usr/local/lib/python3.11/dist-packages), where that
# interpreter finds it.
pybind11_add_module(helicoseir_python Module.cpp Bindings.cpp Input.cpp Equilibria.cpp Stability.cpp Simulation.cpp)
target_link_libraries(helicoseir_python PRIVATE helicoseir_lib nlohmann_json::nlohmann_json)
target_include_directories(helicoseir_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(helicoseir_python PROPERTIES OUTPUT_NAME helicoseir
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
set(HELICOSEIR_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the built module is imported from")

# Where the interpreter looks under the install prefix (Debian: lib/python3/dist-packages under /usr/local,
# which the posix_prefix scheme of sysconfig misses), else the scheme's platform directory.
set(helicoseir_python_site_script [=[
import os, sys, sysconfig
prefix = os.path.realpath(sys.argv[1])
seen = [p for p in sys.path if p.endswith("-packages") and os.path.realpath(p).startswith(prefix + os.sep)]
where = seen[0] if seen else sysconfig.get_path("platlib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
print(os.path.relpath(where, prefix))
]=])
execute_process(COMMAND ${Python3_EXECUTABLE} -c "${helicoseir_python_site_script}" ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE helicoseir_python_site OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(HELICOSEIR_PYTHON_INSTALL_DIR ${helicoseir_python_site} CACHE STRING
  "where cmake --install puts the Python module, relative to the install prefix")
install(TARGETS helicoseir_python LIBRARY DESTINATION ${HELICOSEIR_PYTHON_INSTALL_DIR})
