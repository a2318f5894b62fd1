include(GoogleTest)
# One test executable per pipeline stage; each stage folder lists its own test sources.
function(helicoseir_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE helicoseir_lib GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage common chain linear shooting continuation lumped ancf gyroscopic dynamics compare output report cli bench python docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

# The build's layering check (cmake/Stages.cmake) on a lower stage that includes a higher one: it must
# refuse, naming the stages allowed and the offending line.
set(helicoseir_layering_case ${CMAKE_CURRENT_BINARY_DIR}/layering/LowerIncludesHigher.cpp)
file(WRITE ${helicoseir_layering_case} "#include \"shooting/ShootingSolver.hpp\"\n")
add_test(NAME build.layering_refuses_a_higher_stage
  COMMAND ${CMAKE_COMMAND} -DSTAGE=linear -DALLOWED=linear|common -DFILES=${helicoseir_layering_case}
    -DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/layering/stamp -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
set_tests_properties(build.layering_refuses_a_higher_stage PROPERTIES
  PASS_REGULAR_EXPRESSION "stage linear may include only the stages linear, common.*LowerIncludesHigher.cpp: #include \"shooting/")
