helicoseir_add_test(test_dynamics BandLdltTest.cpp GeneralizedAlphaTest.cpp RotatingChainTest.cpp WorkEstimateTest.cpp
  SpatialSimulationTest.cpp)
