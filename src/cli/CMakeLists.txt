add_executable(helicoseir main.cpp PhysicalInput.cpp CriticalCommand.cpp SolveCommand.cpp DiagramCommand.cpp CompareCommand.cpp ReproduceCommand.cpp SimulateCommand.cpp StabilityCommand.cpp)
target_link_libraries(helicoseir PRIVATE helicoseir_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
