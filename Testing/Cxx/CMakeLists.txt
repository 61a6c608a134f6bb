find_package(GTest REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS FiltersCore FiltersGeneral FiltersSources IOXML)

add_executable(CenterlineVoteTests
  TestShapes.cxx
  TestNormalAccumulation.cxx
  TestAccumulationConfidence.cxx
  TestExtractAccumulationMaps.cxx
  TestGeodesicCenterlineGraph.cxx
  TestGraphStages.cxx
  TestRayStages.cxx
  TestCenterlineExtraction.cxx
  TestCenterlineGeometry.cxx
  TestOFFReader.cxx
  TestPointListReader.cxx
  TestImageSurface.cxx
  TestBadInput.cxx
  TestThreads.cxx)
target_link_libraries(CenterlineVoteTests PRIVATE
  CenterlineVote::Filters
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::IOXML
  GTest::gtest GTest::gtest_main)
# The stage tests reach the graph's stages (Filters/Private, not installed).
target_include_directories(CenterlineVoteTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_compile_definitions(CenterlineVoteTests PRIVATE
  CENTERLINEVOTE_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  CENTERLINEVOTE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
include(GoogleTest)
gtest_discover_tests(CenterlineVoteTests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
