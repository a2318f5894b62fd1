helicoseir_add_stage(output SOURCES Figure.cpp Quoting.cpp DEPENDS common LIBRARIES Boost::iostreams Boost::filesystem)
# Only Figure.cpp includes gnuplot-iostream: its include folder stays out of the exported interface.
target_include_directories(helicoseir_output PRIVATE ${GNUPLOT_IOSTREAM_INCLUDE_DIR})
