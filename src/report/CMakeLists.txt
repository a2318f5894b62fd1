helicoseir_add_stage(report SOURCES
  DiagramReport.cpp ComparisonReport.cpp Json.cpp
  StabilityReport.cpp SimulationReport.cpp Reproduction.cpp
  DEPENDS common chain linear shooting continuation ancf dynamics compare output LIBRARIES nlohmann_json::nlohmann_json)
