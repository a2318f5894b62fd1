helicoseir_add_stage(report SOURCES
  DiagramReport.cpp ComparisonReport.cpp Json.cpp
  StabilityReport.cpp SimulationReport.cpp Reproduction.cpp
  GyroscopicReport.cpp GyroscopicSweepReport.cpp ModeRange.cpp RunLimits.cpp TextTable.cpp
  DEPENDS common chain linear shooting continuation lumped ancf gyroscopic dynamics compare output LIBRARIES nlohmann_json::nlohmann_json)
# reproduce's default comparison data is compiled in: an installed binary needs no source tree.
helicoseir_embed_text(helicoseir_report ${PROJECT_SOURCE_DIR}/analysis/data/example-comparison.csv
  ExampleData.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ExampleData.cpp)
