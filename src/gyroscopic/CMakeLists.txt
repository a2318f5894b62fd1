helicoseir_add_stage(gyroscopic
  SOURCES GyroscopicSpectrum.cpp GyroscopicState.cpp GyroscopicSweep.cpp QuadraticEigen.cpp ReducedSystem.cpp
  DEPENDS common chain shooting lumped ancf
  LIBRARIES Eigen3::Eigen Threads::Threads)
