helicoseir_add_stage(gyroscopic
  SOURCES GyroscopicSpectrum.cpp QuadraticEigen.cpp ReducedSystem.cpp
  DEPENDS common ancf
  LIBRARIES Eigen3::Eigen)
