# C++ tests of the VTK layer of the meshers (the filters as VTK algorithms, their arrays and ports).
# The VTK module system adds this folder when testing is on.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(TestAdvancingFrontTetrahedralize TestAdvancingFrontTetrahedralize.cxx)
target_link_libraries(TestAdvancingFrontTetrahedralize PRIVATE AFM::FiltersMeshing
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel GTest::gtest_main)
target_compile_options(TestAdvancingFrontTetrahedralize PRIVATE ${AFM_WARNING_FLAGS})
gtest_discover_tests(TestAdvancingFrontTetrahedralize TEST_PREFIX "tetrahedralize.cxx."
  DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "tetrahedralize" TIMEOUT 300)
