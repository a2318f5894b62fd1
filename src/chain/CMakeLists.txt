helicoseir_add_stage(chain SOURCES ChainProperties.cpp DEPENDS common)
