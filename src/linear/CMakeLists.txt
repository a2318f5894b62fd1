helicoseir_add_stage(linear SOURCES BesselLinearization.cpp DEPENDS common LIBRARIES GSL::gsl)
