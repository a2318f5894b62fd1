helicoseir_add_stage(dynamics
  SOURCES MechanicalSystem.cpp GeneralizedAlpha.cpp Integrator.cpp RotatingChain.cpp Simulation.cpp
  DEPENDS common chain shooting ancf
  LIBRARIES Eigen3::Eigen)
