helicoseir_add_stage(common SOURCES AtomicFile.cpp Format.cpp OutputRun.cpp Progress.cpp TrackedFile.cpp)
