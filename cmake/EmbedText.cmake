# helicoseir_embed_text(TARGET FILE TEMPLATE OUTPUT): the text of FILE, as a raw string literal, into the
# source OUTPUT generated from TEMPLATE (@HELICOSEIR_EMBED_TEXT@ between R"@HELICOSEIR_EMBED_DELIMITER@( and
# )@HELICOSEIR_EMBED_DELIMITER@"), compiled into TARGET. Configuration reruns when FILE changes.
function(helicoseir_embed_text target file template output)
  set(HELICOSEIR_EMBED_DELIMITER helicoseir_data)  # at most 16 characters
  file(READ ${file} HELICOSEIR_EMBED_TEXT)
  # Either would make the literal differ from the file: the delimiter ends it, and a compiler may read a
  # carriage return before a newline as part of the line break.
  string(FIND "${HELICOSEIR_EMBED_TEXT}" ")${HELICOSEIR_EMBED_DELIMITER}\"" delimiter_at)
  string(FIND "${HELICOSEIR_EMBED_TEXT}" "\r" carriage_return_at)
  if(NOT delimiter_at EQUAL -1 OR NOT carriage_return_at EQUAL -1)
    message(FATAL_ERROR "${file} cannot be embedded as it is: it contains ')${HELICOSEIR_EMBED_DELIMITER}\"' "
      "or a carriage return")
  endif()
  configure_file(${template} ${output} @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  target_sources(${target} PRIVATE ${output})
endfunction()
