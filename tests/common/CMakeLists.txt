helicoseir_add_test(test_common AtomicFileTest.cpp FormatTest.cpp OutputRunTest.cpp)
