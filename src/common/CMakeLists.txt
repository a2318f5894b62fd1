target_sources(helicoseir_lib PRIVATE AtomicFile.cpp Format.cpp OutputRun.cpp Progress.cpp TrackedFile.cpp)
