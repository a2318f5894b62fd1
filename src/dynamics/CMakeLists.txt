target_sources(helicoseir_lib PRIVATE
  MechanicalSystem.cpp GeneralizedAlpha.cpp Integrator.cpp RotatingChain.cpp Simulation.cpp)
