# The plugin over the CenterlineVote::Filters module: the server-manager XML
# that puts the filters and the reader in ParaView's menus.

# The proxies' XML: CenterlineVote.xml.in with each `<!-- @include F -->` replaced by
# the file F. Properties/ holds each filter's parameters once, included in its own
# proxy and in CenterlineExtraction's (as TTK shares its debug widgets); the tests
# check them against the C++ defaults and ranges (Testing/Python/test_parameters.py).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/CenterlineVote.xml.in" _xml)
string(REGEX MATCHALL "<!-- @include [^ ]+ -->" _includes "${_xml}")
list(REMOVE_DUPLICATES _includes)
foreach (_include IN LISTS _includes)
  string(REGEX REPLACE "<!-- @include ([^ ]+) -->" "\\1" _file "${_include}")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${_file}" _text)
  string(REPLACE "${_include}" "${_text}" _xml "${_xml}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_file}")
endforeach ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS CenterlineVote.xml.in)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/CenterlineVote.xml.tmp" "${_xml}")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/CenterlineVote.xml.tmp"
  "${CMAKE_CURRENT_BINARY_DIR}/CenterlineVote.xml" COPYONLY)

paraview_add_plugin(CenterlineVote
  REQUIRED_ON_SERVER
  VERSION            "${PROJECT_VERSION}"
  MODULES            CenterlineVote::Filters
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML "${CMAKE_CURRENT_BINARY_DIR}/CenterlineVote.xml"
  XML_DOCUMENTATION  OFF)
