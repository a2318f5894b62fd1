target_sources(helicoseir_lib PRIVATE PaperCases.hpp DiagramReport.cpp ComparisonReport.cpp Json.cpp)
target_link_libraries(helicoseir_lib PUBLIC nlohmann_json::nlohmann_json)
