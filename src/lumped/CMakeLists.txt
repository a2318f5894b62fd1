helicoseir_add_stage(lumped
  SOURCES LumpedChainModel.cpp ModelKind.cpp
  DEPENDS common chain shooting
  LIBRARIES Eigen3::Eigen)
