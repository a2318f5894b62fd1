helicoseir_add_stage(continuation
  SOURCES Continuation.cpp HelicoseirProblems.cpp BifurcationDiagram.cpp
  DEPENDS common shooting
  LIBRARIES Eigen3::Eigen Boost::headers)
