# cmake -DSTAGE=name -DALLOWED=a|b -DFILES=f1|f2 -DSTAMP=file -P CheckLayering.cmake
# Fails when a file of STAGE includes a project header ("stage/Header.hpp") of a stage outside ALLOWED
# (STAGE itself and its DEPENDS): what a stage uses is then what CMake links it to.
cmake_minimum_required(VERSION 3.20)
string(REPLACE "|" ";" allowed "${ALLOWED}")
string(REPLACE "|" ";" files "${FILES}")
set(violations "")
foreach(file IN LISTS files)
  file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"/]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"/]+)/.*" "\\1" included "${line}")
    if(NOT included IN_LIST allowed)
      string(APPEND violations "\n  ${file}: ${line}")
    endif()
  endforeach()
endforeach()
if(violations)
  list(JOIN allowed ", " allowed)
  message(FATAL_ERROR "stage ${STAGE} may include only the stages ${allowed}. Add a lower stage to DEPENDS "
    "in src/${STAGE}/CMakeLists.txt; a higher stage (or cli) must not be included at all:${violations}")
endif()
file(TOUCH ${STAMP})
