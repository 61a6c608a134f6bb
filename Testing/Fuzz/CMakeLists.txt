# libFuzzer targets (clang only). The whole build carries the fuzzer's coverage
# instrumentation and ASan/UBSan: see CENTERLINEVOTE_BUILD_FUZZERS at the top level.
add_executable(OFFReaderFuzzer OFFReaderFuzzer.cxx)
target_link_libraries(OFFReaderFuzzer PRIVATE CenterlineVote::Filters VTK::CommonDataModel)
target_link_options(OFFReaderFuzzer PRIVATE -fsanitize=fuzzer)
