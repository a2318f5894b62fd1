helicoseir_add_test(test_compare DataFileTest.cpp ComparisonTest.cpp ValidatorsTest.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/CompareCommand.cpp ${PROJECT_SOURCE_DIR}/src/cli/DiagramCommand.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/PhysicalInput.cpp)
target_link_libraries(test_compare PRIVATE CLI11::CLI11)
target_compile_definitions(test_compare PRIVATE HELICOSEIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
