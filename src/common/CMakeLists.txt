helicoseir_add_stage(common SOURCES AtomicFile.cpp Format.cpp OutputRun.cpp Progress.cpp RotationRate.cpp TrackedFile.cpp)
