# The version is written once, as the QTM_VERSION_MAJOR/MINOR/PATCH macros at the top of
# include/qtmesh.h: C users see it without a configure step, and project() takes it
# from there (this file), so the CMake package, qtmesh.pc and the shared library's
# version cannot drift from the header. Sets QTM_HEADER_VERSION ("MAJOR.MINOR.PATCH").
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../include/qtmesh.h" _qtm_version_lines
     REGEX "^#define QTM_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+ *$")
foreach(_qtm_part MAJOR MINOR PATCH)
  string(REGEX MATCH "QTM_VERSION_${_qtm_part} +([0-9]+)" _qtm_match "${_qtm_version_lines}")
  if(NOT _qtm_match)
    message(FATAL_ERROR "include/qtmesh.h: no '#define QTM_VERSION_${_qtm_part} N' line")
  endif()
  set(_qtm_${_qtm_part} "${CMAKE_MATCH_1}")
endforeach()
set(QTM_HEADER_VERSION "${_qtm_MAJOR}.${_qtm_MINOR}.${_qtm_PATCH}")
