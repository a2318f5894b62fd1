# The command line as a user meets it: exit codes, messages, files, byte-identical reruns.
add_test(NAME cli.exit_codes_and_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.exit_codes_and_outputs PROPERTIES TIMEOUT 900)

# cmake --install and find_package(helicoseir) from another project, as a user would. Not in the
# sanitizer build: its library needs the sanitizer runtime, which a plain consumer does not link.
if(NOT HELICOSEIR_SANITIZE)
  add_test(NAME cli.install_and_find_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/analysis/example-consumer)
  set_tests_properties(cli.install_and_find_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# simulate with hostile input: ranges, refused work, bounded files, the step cap.
add_test(NAME cli.simulate_bounds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.simulate_bounds PROPERTIES TIMEOUT 600)

# What happens to files: hostile output paths, symlinks, FIFOs and devices, long names, the folder lock,
# signals during a run (never a mix of two runs' files, never a temporary left).
add_test(NAME cli.files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/files_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.files PROPERTIES TIMEOUT 600)

# The README's example outputs are those of the committed list (byte for byte, wall-clock times masked);
# readme_outputs.sh says how to regenerate the list after a deliberate change. Release builds only: under
# the sanitizers the same runs take minutes.
if(NOT HELICOSEIR_SANITIZE)
  add_test(NAME cli.readme_outputs_unchanged
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_outputs.sh $<TARGET_FILE:helicoseir>
      ${CMAKE_CURRENT_BINARY_DIR}/readme_outputs ${CMAKE_CURRENT_SOURCE_DIR}/golden/readme_outputs.sha256)
  set_tests_properties(cli.readme_outputs_unchanged PROPERTIES TIMEOUT 600)
endif()

# stability --3d: hostile input, the verdicts of issue 12, the vertical state against the zeros of J0.
# 51 s in a release build; AddressSanitizer runs it about ten times slower.
add_test(NAME cli.stability3d COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stability3d_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.stability3d PROPERTIES TIMEOUT 1200)

# The "wrote" line of every command against its folder, with and without figures; report.md links.
add_test(NAME cli.written_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/written_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.written_files PROPERTIES TIMEOUT 600)
