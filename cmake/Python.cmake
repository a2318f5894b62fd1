# The Python module (src/python): on by default when pybind11 and the Python headers are found.
# The interpreter is the first python3 on PATH that imports numpy (the module returns numpy arrays): on a
# machine where another Python (pyenv, a virtualenv without numpy) comes first on PATH, the module is built
# for, tested with and installed for the system Python that .ci/install-deps equipped. -DPython3_EXECUTABLE
# chooses another.
function(helicoseir_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
  if(failed)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()

if(NOT DEFINED Python3_EXECUTABLE)
  find_program(HELICOSEIR_PYTHON3 NAMES python3 VALIDATOR helicoseir_python_has_numpy)
  if(HELICOSEIR_PYTHON3)
    set(Python3_EXECUTABLE ${HELICOSEIR_PYTHON3})
  endif()
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(helicoseir_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(helicoseir_python_default ON)
endif()
option(HELICOSEIR_BUILD_PYTHON "Build the helicoseir Python module (pybind11)" ${helicoseir_python_default})
if(HELICOSEIR_BUILD_PYTHON)
  helicoseir_require(Python3_FOUND "the Python 3 headers and numpy" "python3-dev python3-numpy")
  helicoseir_require(pybind11_FOUND "pybind11" pybind11-dev)
  # The stage libraries are static and linked into a shared extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
