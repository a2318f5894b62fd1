target_sources(helicoseir_lib PRIVATE FreeEndSeries.cpp ShootingSolver.cpp OnsetFormulation.cpp NormalForm.cpp Nodes.cpp)
