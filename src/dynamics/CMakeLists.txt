helicoseir_add_stage(dynamics
  SOURCES MechanicalSystem.cpp BandLdlt.cpp GeneralizedAlpha.cpp Integrator.cpp RotatingChain.cpp Simulation.cpp
          SpatialSimulation.cpp
  DEPENDS common chain shooting ancf gyroscopic
  LIBRARIES Eigen3::Eigen)
