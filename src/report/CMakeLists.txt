helicoseir_add_stage(report SOURCES PaperCases.hpp
  DiagramReport.cpp ComparisonReport.cpp Json.cpp
  StabilityReport.cpp SimulationReport.cpp Reproduction.cpp
  DEPENDS common linear shooting continuation ancf dynamics compare output LIBRARIES nlohmann_json::nlohmann_json)
