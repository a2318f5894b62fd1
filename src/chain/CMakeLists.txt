helicoseir_add_stage(chain SOURCES ChainProperties.cpp PaperCases.hpp DEPENDS common)
