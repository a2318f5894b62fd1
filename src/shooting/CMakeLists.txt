helicoseir_add_stage(shooting
  SOURCES FreeEndSeries.cpp ShootingSolver.cpp OnsetFormulation.cpp NormalForm.cpp Nodes.cpp ContinuumReference.cpp
  DEPENDS common chain linear
  LIBRARIES Eigen3::Eigen GSL::gsl Boost::headers)
