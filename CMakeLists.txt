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
include(GNUInstallDirs)

# One library holds every pipeline stage; each stage folder adds its own sources.
add_library(helicoseir_lib)
set_target_properties(helicoseir_lib PROPERTIES OUTPUT_NAME helicoseir EXPORT_NAME helicoseir)
add_library(helicoseir::helicoseir ALIAS helicoseir_lib)
target_include_directories(helicoseir_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/helicoseir>)
target_link_libraries(helicoseir_lib PUBLIC Eigen3::Eigen GSL::gsl Boost::headers Spectra::Spectra)
target_compile_definitions(helicoseir_lib PUBLIC HELICOSEIR_VERSION="${PROJECT_VERSION}")

foreach(stage common linear shooting continuation ancf dynamics compare output report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/CMakeLists.txt)
    add_subdirectory(src/${stage})
  endif()
endforeach()
add_subdirectory(src/cli)

if(HELICOSEIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HELICOSEIR_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/bench/CMakeLists.txt)
  add_subdirectory(analysis/bench)
endif()

include(cmake/Install.cmake)
