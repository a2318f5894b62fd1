# A separate project that uses an installed helicoseir from C++:
#   cmake --install build --prefix /tmp/hx
#   cmake -S analysis/example-consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/hx && cmake --build /tmp/consumer
cmake_minimum_required(VERSION 3.20)
project(helicoseir_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(helicoseir REQUIRED)
add_executable(paper_case paper_case.cpp)
target_link_libraries(paper_case PRIVATE helicoseir::helicoseir)
