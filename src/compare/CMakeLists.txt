target_sources(helicoseir_lib PRIVATE DataFile.cpp Comparison.cpp)
