# C++ tests of the VTK layer of the meshers (the filters as VTK algorithms, their arrays and ports).
# The VTK module system adds this folder when testing is on.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(TestAdvancingFrontTetrahedralize TestAdvancingFrontTetrahedralize.cxx)
target_link_libraries(TestAdvancingFrontTetrahedralize PRIVATE AFM::FiltersMeshing
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel GTest::gtest_main)
target_compile_options(TestAdvancingFrontTetrahedralize PRIVATE ${AFM_VTK_WARNING_FLAGS})
gtest_discover_tests(TestAdvancingFrontTetrahedralize TEST_PREFIX "tetrahedralize.cxx."
  DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "tetrahedralize" TIMEOUT 300)

# The B-Rep surface mesher on shapes made with OCCT and on a Data model (its sources are private
# to the module), on one and on several threads.
add_executable(TestBRepSurfaceMesher TestBRepSurfaceMesher.cxx
  ${PROJECT_SOURCE_DIR}/Filters/Meshing/BRepSurfaceMesher.cxx
  ${PROJECT_SOURCE_DIR}/Filters/Meshing/BRepFaceSurface.cxx
  ${PROJECT_SOURCE_DIR}/Filters/Meshing/TangentCorners.cxx)
target_include_directories(TestBRepSurfaceMesher PRIVATE ${PROJECT_SOURCE_DIR}/Filters/Meshing)
target_link_libraries(TestBRepSurfaceMesher PRIVATE
  afm_surface afm_geometry afm_threads afm_occt_brep TKPrim TKFillet GTest::gtest_main)
target_compile_definitions(TestBRepSurfaceMesher PRIVATE
  "AFM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_compile_options(TestBRepSurfaceMesher PRIVATE ${AFM_WARNING_FLAGS})
gtest_discover_tests(TestBRepSurfaceMesher TEST_PREFIX "surface.brep." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "surface")
