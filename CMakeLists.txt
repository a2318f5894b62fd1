cmake_minimum_required(VERSION 3.20)
project(helicoseir VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HELICOSEIR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HELICOSEIR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HELICOSEIR_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HELICOSEIR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Python.cmake)
include(GNUInstallDirs)

include(cmake/Stages.cmake)
include(cmake/EmbedText.cmake)

# The whole library under the one name that tests, benchmarks and consumers link: every stage library.
add_library(helicoseir_lib INTERFACE)
set_target_properties(helicoseir_lib PROPERTIES EXPORT_NAME helicoseir)
add_library(helicoseir::helicoseir ALIAS helicoseir_lib)
target_compile_definitions(helicoseir_lib INTERFACE HELICOSEIR_VERSION="${PROJECT_VERSION}")

# The stages in layer order: each may depend only on stages before it (cmake/Stages.cmake).
foreach(stage common chain linear shooting continuation lumped ancf gyroscopic dynamics compare output report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/CMakeLists.txt)
    add_subdirectory(src/${stage})
  endif()
endforeach()
helicoseir_refuse_stray_sources()
get_property(HELICOSEIR_STAGES GLOBAL PROPERTY HELICOSEIR_STAGES)
list(TRANSFORM HELICOSEIR_STAGES PREPEND helicoseir_ OUTPUT_VARIABLE helicoseir_stage_targets)
target_link_libraries(helicoseir_lib INTERFACE ${helicoseir_stage_targets})
add_subdirectory(src/cli)
if(HELICOSEIR_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

if(HELICOSEIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HELICOSEIR_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/bench/CMakeLists.txt)
  add_subdirectory(analysis/bench)
endif()

include(cmake/Install.cmake)
