helicoseir_add_stage(gyroscopic
  SOURCES GyroscopicSpectrum.cpp QuadraticEigen.cpp ReducedSystem.cpp
  DEPENDS common ancf lumped
  LIBRARIES Eigen3::Eigen)
