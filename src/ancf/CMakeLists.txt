target_sources(helicoseir_lib PRIVATE CableElement.cpp CableModel.cpp EquilibriumStability.cpp ModalStability.cpp
  StabilitySweep.cpp StaticSolver.cpp)
