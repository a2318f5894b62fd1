add_executable(helicoseir main.cpp PhysicalInput.cpp CriticalCommand.cpp SolveCommand.cpp DiagramCommand.cpp CompareCommand.cpp ReproduceCommand.cpp SimulateCommand.cpp StabilityCommand.cpp)
target_link_libraries(helicoseir PRIVATE helicoseir_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
# reproduce's default comparison data is compiled in: an installed binary needs no source tree.
helicoseir_embed_text(helicoseir ${PROJECT_SOURCE_DIR}/analysis/data/example-comparison.csv
  ExampleData.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ExampleData.cpp)
