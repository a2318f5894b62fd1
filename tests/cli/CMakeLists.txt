# The command line as a user meets it: exit codes, messages, files, byte-identical reruns.
add_test(NAME cli.exit_codes_and_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:helicoseir>)
set_tests_properties(cli.exit_codes_and_outputs PROPERTIES TIMEOUT 300)
