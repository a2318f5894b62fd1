target_sources(helicoseir_lib PRIVATE Figure.cpp Quoting.cpp)
target_include_directories(helicoseir_lib PRIVATE ${GNUPLOT_IOSTREAM_INCLUDE_DIR})
target_link_libraries(helicoseir_lib PUBLIC Boost::iostreams Boost::filesystem)
