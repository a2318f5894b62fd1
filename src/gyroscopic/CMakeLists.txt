helicoseir_add_stage(gyroscopic
  SOURCES GyroscopicSpectrum.cpp GyroscopicState.cpp QuadraticEigen.cpp ReducedSystem.cpp
  DEPENDS common shooting lumped ancf
  LIBRARIES Eigen3::Eigen)
