target_sources(helicoseir_lib PRIVATE PaperCases.hpp)
target_link_libraries(helicoseir_lib PUBLIC nlohmann_json::nlohmann_json)
