helicoseir_add_test(test_gyroscopic GyroscopicSpectrumTest.cpp GyroscopicStateTest.cpp GyroscopicSweepTest.cpp)
# Thousands of states, with nothing for the sanitizers to add: release builds only.
if(NOT HELICOSEIR_SANITIZE)
  helicoseir_add_test(test_window_completeness WindowCompletenessTest.cpp)
endif()
