include(GoogleTest)
# One test executable per pipeline stage; each stage folder lists its own test sources.
function(helicoseir_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE helicoseir_lib GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage common chain linear shooting continuation ancf dynamics compare output report cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
