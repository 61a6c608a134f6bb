# The plugin over the CenterlineVote::Filters module: the server-manager XML
# that puts the filters and the reader in ParaView's menus.
paraview_add_plugin(CenterlineVote
  REQUIRED_ON_SERVER
  VERSION            "${PROJECT_VERSION}"
  MODULES            CenterlineVote::Filters
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML CenterlineVote.xml
  XML_DOCUMENTATION  OFF)
