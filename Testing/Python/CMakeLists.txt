# pytest, run by ctest with the build tree's package on the path.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
  RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if (_no_pytest)
  message(FATAL_ERROR "The Python tests need pytest for ${Python3_EXECUTABLE} "
    "(Debian: apt install python3-pytest), or configure with -DCENTERLINEVOTE_WRAP_PYTHON=OFF.")
endif ()

# In a sanitizer build the interpreter is not instrumented: preload the runtimes.
# CPython keeps memory until exit, so leaks are not checked here.
set(_sanitizer_environment)
if (CENTERLINEVOTE_SANITIZE MATCHES "address")
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_preload "${_asan}")
  if (CENTERLINEVOTE_SANITIZE MATCHES "undefined")
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libubsan.so
      OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(_preload "${_preload}:${_ubsan}")
  endif ()
  set(_sanitizer_environment "LD_PRELOAD=${_preload}" "ASAN_OPTIONS=detect_leaks=0")
endif ()

foreach (_suite IN ITEMS filters cli parameters readme accuracy)
  add_test(NAME Python.${_suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${_suite}.py")
  set_tests_properties(Python.${_suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CENTERLINEVOTE_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;${_sanitizer_environment}"
    TIMEOUT 600)
endforeach ()

# The filters on a surface split among 2 MPI processes (Debian: openmpi-bin,
# python3-mpi4py, and VTK built with MPI), when they are there.
find_program(CENTERLINEVOTE_MPIEXEC NAMES mpiexec mpirun)
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import mpi4py, vtkmodules.vtkParallelMPI"
  RESULT_VARIABLE _no_mpi OUTPUT_QUIET ERROR_QUIET)
if (CENTERLINEVOTE_MPIEXEC AND NOT _no_mpi)
  # 2 processes, and 3 for a cut into uneven thirds (an odd count of slabs).
  foreach (_processes 2 3)
    set(_name Python.mpi)
    if (_processes GREATER 2)
      set(_name Python.mpi${_processes})
    endif ()
    add_test(NAME ${_name}
      COMMAND "${CENTERLINEVOTE_MPIEXEC}" -n ${_processes} "${Python3_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/mpi_pieces.py")
    # OpenMPI refuses root and more processes than cores unless told (CI runs as root).
    set_tests_properties(${_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CENTERLINEVOTE_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;${_sanitizer_environment}"
      TIMEOUT 300)
  endforeach ()
else ()
  message(STATUS "CenterlineVote: no mpiexec, mpi4py or VTK MPI module: the MPI test is skipped")
endif ()
