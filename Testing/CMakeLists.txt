add_subdirectory(Cxx)
if (CENTERLINEVOTE_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
