helicoseir_add_test(test_output FigureTest.cpp QuotingTest.cpp)
