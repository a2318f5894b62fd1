helicoseir_add_stage(compare SOURCES DataFile.cpp Comparison.cpp DEPENDS common shooting continuation)
