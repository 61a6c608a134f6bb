# CenterlineVote: centerline graphs of tubular shapes by confidence vote in an
# accumulation map. BSD-3-Clause, see LICENSE.
cmake_minimum_required(VERSION 3.16)
project(CenterlineVote VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
include(GNUInstallDirs)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(CENTERLINEVOTE_BUILD_TESTING "Build the tests in Testing/" ON)
option(CENTERLINEVOTE_WRAP_PYTHON "Build the Python package (VTK's wrapping)" ON)
set(CENTERLINEVOTE_SANITIZE "" CACHE STRING
  "Sanitizers for the whole build, e.g. address,undefined (tests then stop at the first report)")
option(CENTERLINEVOTE_BUILD_FUZZERS "Build the libFuzzer targets in Testing/Fuzz (clang)" OFF)

if (CENTERLINEVOTE_BUILD_FUZZERS)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CENTERLINEVOTE_BUILD_FUZZERS needs clang (CXX=clang++).")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif (CENTERLINEVOTE_SANITIZE)
  add_compile_options(-fsanitize=${CENTERLINEVOTE_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CENTERLINEVOTE_SANITIZE})
endif ()

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Binaries land in one place of the build tree so that tests and tools find them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The ParaView plugin builds against ParaView's own VTK, in a build folder of its
# own (never with Debian's VTK in the same CMake run): see ParaViewPlugin/.
option(CENTERLINEVOTE_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView plugin (against ParaView's VTK) instead of the library and Python package" OFF)
if (CENTERLINEVOTE_BUILD_PARAVIEW_PLUGIN)
  # A ParaView SDK (5.11 or newer): -DParaView_DIR=<sdk>/lib/cmake/paraview-5.x. For
  # Debian 12's ParaView, run ParaViewPlugin/prepare-debian-paraview.sh first and
  # pass the folder it prints.
  find_package(ParaView 5.11 REQUIRED COMPONENTS
    RemotingCore RemotingServerManager RemotingApplication VTKExtensionsCore)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS  _centerlinevote_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS              ${_centerlinevote_plugins}
    TARGET               CenterlineVote::ParaViewPlugins)
  set(CENTERLINEVOTE_PLUGIN_DIR
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/CenterlineVote")
  if (CENTERLINEVOTE_BUILD_TESTING)
    enable_testing()
    add_subdirectory(Testing/ParaView)
  endif ()
  return()
endif ()

# VTK's imported Python targets need Python found first.
set(_centerlinevote_vtk_python_components)
if (CENTERLINEVOTE_WRAP_PYTHON)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(_centerlinevote_vtk_python_components Python WrappingPythonCore)
  # The package runs on VTK's Python modules: a Python without them would build a
  # package that cannot start (a venv made without --system-site-packages). Not
  # under pip, whose isolated build hides them (the command says so at start).
  set(_centerlinevote_no_vtk 0)
  if (NOT DEFINED SKBUILD_CORE_VERSION)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import vtkmodules.vtkCommonCore"
      RESULT_VARIABLE _centerlinevote_no_vtk OUTPUT_QUIET ERROR_QUIET)
  endif ()
  if (_centerlinevote_no_vtk)
    message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import VTK's Python modules "
      "(vtkmodules): use a Python that has them (Debian: /usr/bin/python3 with python3-vtk9; "
      "a virtual environment made from it with --system-site-packages), or configure "
      "with -DCENTERLINEVOTE_WRAP_PYTHON=OFF.")
  endif ()
endif ()

find_package(VTK 9.1 REQUIRED COMPONENTS
  ${_centerlinevote_vtk_python_components}
  CommonCore
  CommonDataModel
  CommonExecutionModel
  FiltersCore
  ParallelCore
  eigen)

# The library is one VTK module: Filters/vtk.module.
vtk_module_find_modules(_centerlinevote_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
vtk_module_scan(
  MODULE_FILES     ${_centerlinevote_module_files}
  REQUEST_MODULES  CenterlineVote::Filters
  PROVIDES_MODULES _centerlinevote_modules
  ENABLE_TESTS     OFF)

vtk_module_build(
  MODULES             ${_centerlinevote_modules}
  PACKAGE             CenterlineVote
  INSTALL_EXPORT      CenterlineVote
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/CenterlineVote"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/CenterlineVote"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0")

# find_package(CenterlineVote) for C++ applications.
include(CMakePackageConfigHelpers)
set(_centerlinevote_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/CenterlineVote")
configure_package_config_file(cmake/CenterlineVoteConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${_centerlinevote_cmake_dir}/CenterlineVoteConfig.cmake"
  INSTALL_DESTINATION "${_centerlinevote_cmake_dir}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${_centerlinevote_cmake_dir}/CenterlineVoteConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${_centerlinevote_cmake_dir}/CenterlineVoteConfig.cmake"
  "${CMAKE_BINARY_DIR}/${_centerlinevote_cmake_dir}/CenterlineVoteConfigVersion.cmake"
  DESTINATION "${_centerlinevote_cmake_dir}")

if (CENTERLINEVOTE_WRAP_PYTHON)
  add_subdirectory(Wrapping)
endif ()

if (CENTERLINEVOTE_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

if (CENTERLINEVOTE_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif ()
