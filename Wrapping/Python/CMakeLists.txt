# VTK's own Python wrapping of CenterlineVote::Filters, inside the pure-Python
# package `centerlinevote` (the command line tool and helpers around it).
# Where the package goes below the prefix. Debian's layout by default; a pip or
# venv install passes its own (sysconfig's platlib, relative to the prefix).
if (NOT CENTERLINEVOTE_PYTHON_DESTINATION)
  vtk_module_python_default_destination(CENTERLINEVOTE_PYTHON_DESTINATION)
endif ()
set(CENTERLINEVOTE_PYTHON_DESTINATION "${CENTERLINEVOTE_PYTHON_DESTINATION}" CACHE STRING
  "Where the centerlinevote Python package is installed, relative to the prefix")

vtk_module_wrap_python(
  MODULES             CenterlineVote::Filters
  TARGET              CenterlineVote::Python
  PYTHON_PACKAGE      centerlinevote
  MODULE_DESTINATION  "${CENTERLINEVOTE_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/CenterlineVote"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# The pure-Python part, copied beside the compiled module so that the build tree
# is a usable package (PYTHONPATH=<build>/<destination>).
set(_python_files
  centerlinevote/__init__.py
  centerlinevote/__main__.py
  centerlinevote/cli.py
  centerlinevote/errors.py
  centerlinevote/export.py
  centerlinevote/parameters.py
  centerlinevote/pipeline.py
  centerlinevote/preview.py
  centerlinevote/reading.py)
set(_package_dir "${CMAKE_BINARY_DIR}/${CENTERLINEVOTE_PYTHON_DESTINATION}/centerlinevote")
set(_copied)
foreach (_file IN LISTS _python_files)
  get_filename_component(_name "${_file}" NAME)
  add_custom_command(
    OUTPUT  "${_package_dir}/${_name}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/${_file}" "${_package_dir}/${_name}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_file}"
    COMMENT "Copying ${_file}")
  list(APPEND _copied "${_package_dir}/${_name}")
endforeach ()
# The parameters' names, documentation and ranges (centerlinevote.parameters): the
# plugin's property files, one source for ParaView, Python and the command line.
set(_property_files ImageSurface.xml Accumulation.xml Confidence.xml Graph.xml Geometry.xml Extraction.xml)
set(_properties)
foreach (_file IN LISTS _property_files)
  set(_source "${PROJECT_SOURCE_DIR}/ParaViewPlugin/Properties/${_file}")
  add_custom_command(
    OUTPUT  "${_package_dir}/Properties/${_file}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${_source}" "${_package_dir}/Properties/${_file}"
    DEPENDS "${_source}"
    COMMENT "Copying Properties/${_file}")
  list(APPEND _copied "${_package_dir}/Properties/${_file}")
  list(APPEND _properties "${_source}")
endforeach ()
add_custom_target(centerlinevote_python_package ALL DEPENDS ${_copied})
install(FILES ${_python_files}
  DESTINATION "${CENTERLINEVOTE_PYTHON_DESTINATION}/centerlinevote"
  COMPONENT   python)
install(FILES ${_properties}
  DESTINATION "${CENTERLINEVOTE_PYTHON_DESTINATION}/centerlinevote/Properties"
  COMPONENT   python)

# `centerlinevote` in the build tree's bin/, for running from a build without installing.
set(CENTERLINEVOTE_PYTHONPATH "${CMAKE_BINARY_DIR}/${CENTERLINEVOTE_PYTHON_DESTINATION}" PARENT_SCOPE)
set(CENTERLINEVOTE_PYTHONPATH "${CMAKE_BINARY_DIR}/${CENTERLINEVOTE_PYTHON_DESTINATION}")
configure_file(centerlinevote-build.sh.in "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/centerlinevote"
  @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)
