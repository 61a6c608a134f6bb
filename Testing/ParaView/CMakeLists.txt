# The plugin in ParaView: pvbatch headless (one thread and two, two MPI processes),
# and the GUI under Xvfb.
find_program(CENTERLINEVOTE_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin" REQUIRED)
find_program(CENTERLINEVOTE_PARAVIEW paraview HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(CENTERLINEVOTE_XVFB_RUN xvfb-run)
find_program(CENTERLINEVOTE_CHECK_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)

# Debian's pvbatch finds paraview.simple in the unpacked python3-paraview
# (prepare-debian-paraview.sh puts it beside the CMake package); an SDK's finds its own.
set(_unpacked "${ParaView_DIR}/../python3-paraview/usr/lib/python3/dist-packages")
if (EXISTS "${_unpacked}")
  get_filename_component(_unpacked "${_unpacked}" ABSOLUTE)
  set(_pythonpath "PYTHONPATH=${_unpacked}")
else ()
  set(_pythonpath "")
endif ()

set(_plugin "${CENTERLINEVOTE_PLUGIN_DIR}/CenterlineVote.so")
set(_sample "${PROJECT_SOURCE_DIR}/Data/y-branch-partial.off")
set(_baseline "${PROJECT_SOURCE_DIR}/Testing/Data/y-branch-partial.graph.vtp")

add_test(NAME ParaView.pvbatch
  COMMAND "${CENTERLINEVOTE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/test_pvbatch.py" "${_plugin}" "${_sample}" "${_baseline}" 1)
set_tests_properties(ParaView.pvbatch PROPERTIES
  ENVIRONMENT "${_pythonpath};VTK_SMP_BACKEND_IN_USE=Sequential" TIMEOUT 300)

# ParaView 5.11 runs the filters on one thread unless told otherwise.
add_test(NAME ParaView.pvbatch.TwoThreads
  COMMAND "${CENTERLINEVOTE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/test_pvbatch.py" "${_plugin}" "${_sample}" "${_baseline}" 2)
set_tests_properties(ParaView.pvbatch.TwoThreads PROPERTIES
  ENVIRONMENT "${_pythonpath};VTK_SMP_BACKEND_IN_USE=STDThread;VTK_SMP_MAX_THREADS=2" TIMEOUT 300)

# ParaView's parallel engine: 2 MPI processes, the surface cut unevenly among them.
find_program(CENTERLINEVOTE_MPIEXEC NAMES mpiexec mpirun)
if (CENTERLINEVOTE_MPIEXEC)
  add_test(NAME ParaView.pvbatch.MPI
    COMMAND "${CENTERLINEVOTE_MPIEXEC}" -n 2 "${CENTERLINEVOTE_PVBATCH}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_pvbatch_mpi.py" "${_plugin}" "${_sample}" "${_baseline}")
  # OpenMPI refuses root and more processes than cores unless told (CI runs as root).
  set_tests_properties(ParaView.pvbatch.MPI PROPERTIES
    ENVIRONMENT "${_pythonpath};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    TIMEOUT 300)
else ()
  message(WARNING "mpiexec not found: the parallel pvbatch test is skipped")
endif ()

if (CENTERLINEVOTE_PARAVIEW AND CENTERLINEVOTE_XVFB_RUN AND CENTERLINEVOTE_CHECK_PYTHON)
  set(_report "${CMAKE_CURRENT_BINARY_DIR}/gui_report.txt")
  set(_screenshot "${CMAKE_CURRENT_BINARY_DIR}/gui_screenshot.png")
  add_test(NAME ParaView.gui
    COMMAND "${CMAKE_COMMAND}" -E env "${_pythonpath}"
            "CENTERLINEVOTE_GUI_REPORT=${_report}" "CENTERLINEVOTE_GUI_SCREENSHOT=${_screenshot}"
            "CENTERLINEVOTE_SAMPLE=${_sample}"
            sh -c "rm -f '${_report}' '${_screenshot}' && '${CENTERLINEVOTE_XVFB_RUN}' -a -s '-screen 0 1280x1024x24' '${CENTERLINEVOTE_PARAVIEW}' --dr '--plugin-search-paths=${CENTERLINEVOTE_PLUGIN_DIR}' --plugins=CenterlineVote '--script=${CMAKE_CURRENT_SOURCE_DIR}/gui_smoke.py' >/dev/null 2>&1; '${CENTERLINEVOTE_CHECK_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.py' '${_report}' '${_screenshot}'")
  set_tests_properties(ParaView.gui PROPERTIES TIMEOUT 300)
else ()
  message(WARNING "paraview or xvfb-run not found: the GUI smoke test is skipped")
endif ()
