# The AUTO-07p problem of analysis/bench, on a small job, against the shooting solver (needs auto-07p and
# python3-numpy from Debian; skipped when AUTO is not installed).
add_test(NAME bench.auto_matches_shooting
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/auto_matches_shooting.py $<TARGET_FILE:helicoseir>)
set_tests_properties(bench.auto_matches_shooting PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
