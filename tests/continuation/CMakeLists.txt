helicoseir_add_test(test_continuation ContinuationTest.cpp BifurcationDiagramTest.cpp DiagramCommandTest.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/DiagramCommand.cpp ${PROJECT_SOURCE_DIR}/src/cli/PhysicalInput.cpp)
target_link_libraries(test_continuation PRIVATE CLI11::CLI11)
