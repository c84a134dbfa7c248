# C++ tests of the solver-format writers on hand-made grids (the VTK module system adds this
# folder when testing is on). GmshReadsItBack runs /usr/bin/gmsh and skips without it.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(TestSolverFormatWriters TestSolverFormatWriters.cxx)
target_link_libraries(TestSolverFormatWriters PRIVATE AFM::IOSolverFormats
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOCore GTest::gtest_main)
target_compile_options(TestSolverFormatWriters PRIVATE ${AFM_VTK_WARNING_FLAGS})
gtest_discover_tests(TestSolverFormatWriters TEST_PREFIX "io.solverformats."
  DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "solverformats" TIMEOUT 120)
