# pytest, run by ctest with the build tree's package on the path.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
  RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if (_no_pytest)
  message(FATAL_ERROR "The Python tests need pytest for ${Python3_EXECUTABLE} "
    "(Debian: apt install python3-pytest), or configure with -DCENTERLINEVOTE_WRAP_PYTHON=OFF.")
endif ()

foreach (_suite IN ITEMS filters cli)
  add_test(NAME Python.${_suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${_suite}.py")
  set_tests_properties(Python.${_suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CENTERLINEVOTE_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endforeach ()
