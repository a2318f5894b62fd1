helicoseir_add_test(test_compare DataFileTest.cpp ComparisonTest.cpp)
target_compile_definitions(test_compare PRIVATE HELICOSEIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
