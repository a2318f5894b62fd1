target_sources(helicoseir_lib PRIVATE AtomicFile.cpp Format.cpp Progress.cpp)
