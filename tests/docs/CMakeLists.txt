# The README's "Plot it yourself" snippets (gnuplot and pandas) run on fresh outputs and checked against
# solve and simulate's history. Release builds only: the sanitizers add nothing to a shell and Python test.
if(NOT HELICOSEIR_SANITIZE)
  add_test(NAME docs.plot_snippets
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_snippets_test.sh $<TARGET_FILE:helicoseir> ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(docs.plot_snippets PROPERTIES TIMEOUT 300)
endif()

# docs/formats.md against the files and stdout the tool writes: every CSV header and JSON key set, in order.
if(NOT HELICOSEIR_SANITIZE AND Python3_EXECUTABLE)
  add_test(NAME docs.formats
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/formats_test.py $<TARGET_FILE:helicoseir>
            ${PROJECT_SOURCE_DIR}/docs/formats.md)
  set_tests_properties(docs.formats PROPERTIES TIMEOUT 600)
endif()
