helicoseir_add_test(test_shooting FreeEndSeriesTest.cpp ShootingSolverTest.cpp EquilibriumChecksTest.cpp
  RandomizedSolveTest.cpp OnsetFormulationTest.cpp NormalFormTest.cpp NodesTest.cpp)
target_link_libraries(test_shooting PRIVATE GSL::gsl)
