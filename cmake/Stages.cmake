# One static library per pipeline stage, so that the build holds the layering: a stage links only the
# stages it includes, each of them added before it (the dependency graph is acyclic by construction), and
# a build step fails when a file of the stage includes a header of a stage it does not depend on.
set(HELICOSEIR_LAYERING_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/CheckLayering.cmake)

# helicoseir_add_stage(NAME SOURCES file.cpp... [DEPENDS stage...] [LIBRARIES external-target...])
# Call it from src/NAME/CMakeLists.txt: it defines helicoseir_NAME (exported as helicoseir::NAME), whose
# headers are included as "NAME/Header.hpp" from src/ in the build and from include/helicoseir installed.
function(helicoseir_add_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;LIBRARIES")
  set(target helicoseir_${name})
  add_library(${target} STATIC ${arg_SOURCES})
  add_library(helicoseir::${name} ALIAS ${target})
  # LINKER_LANGUAGE: a stage may still be headers only while its sources are being written.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} LINKER_LANGUAGE CXX)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/helicoseir>)
  foreach(dependency IN LISTS arg_DEPENDS)
    if(NOT TARGET helicoseir_${dependency})
      message(FATAL_ERROR "stage ${name} depends on '${dependency}', which is not a stage added before it "
        "(stages are added in layer order by the top CMakeLists.txt; a lower stage must not use a higher one)")
    endif()
    target_link_libraries(${target} PUBLIC helicoseir_${dependency})
  endforeach()
  target_link_libraries(${target} PUBLIC ${arg_LIBRARIES})
  helicoseir_check_layering(${name} "${arg_SOURCES}" "${arg_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY HELICOSEIR_STAGES ${name})
endfunction()

# A build step (rerun when a file of the stage changes) that fails on an include of a stage not depended on.
function(helicoseir_check_layering name sources dependencies)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  set(files ${headers})
  foreach(source IN LISTS sources)
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND files ${source})
  endforeach()
  list(REMOVE_DUPLICATES files)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp)
  # Lists travel as one argument each: ';' would split them on the command line.
  string(REPLACE ";" "|" files_arg "${files}")
  set(allowed ${name} ${dependencies})
  string(REPLACE ";" "|" allowed_arg "${allowed}")
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DSTAGE=${name} -DALLOWED=${allowed_arg} -DFILES=${files_arg} -DSTAMP=${stamp}
      -P ${HELICOSEIR_LAYERING_SCRIPT}
    DEPENDS ${files} ${HELICOSEIR_LAYERING_SCRIPT}
    COMMENT "Checking that stage ${name} includes only the stages it depends on"
    VERBATIM)
  target_sources(helicoseir_${name} PRIVATE ${stamp})
endfunction()

# helicoseir_lib takes no sources of its own: a stage's files belong to its helicoseir_add_stage call.
function(helicoseir_refuse_stray_sources)
  get_target_property(stray helicoseir_lib SOURCES)
  if(stray)
    message(FATAL_ERROR "helicoseir_lib is the interface over the stage libraries and compiles nothing: "
      "list these files in the SOURCES of helicoseir_add_stage in their stage's CMakeLists.txt: ${stray}")
  endif()
endfunction()
