# Micro-benchmarks of the pipeline stages (Google Benchmark); the whole-job comparison with AUTO-07p is
# the script `run` beside this file.
add_executable(helicoseir_bench ShootingBench.cpp ContinuationBench.cpp AncfBench.cpp DynamicsBench.cpp GyroscopicBench.cpp)
target_link_libraries(helicoseir_bench PRIVATE helicoseir_lib benchmark::benchmark_main)
target_include_directories(helicoseir_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
