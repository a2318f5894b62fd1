helicoseir_add_stage(ancf
  SOURCES CableElement.cpp CableModel.cpp EquilibriumStability.cpp ModalStability.cpp StabilitySweep.cpp
    StaticSolver.cpp
  DEPENDS common chain shooting lumped
  LIBRARIES Eigen3::Eigen Spectra::Spectra)
