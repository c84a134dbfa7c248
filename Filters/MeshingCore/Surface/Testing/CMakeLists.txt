afm_add_gtest(afm_surface_tests
  SOURCES
    FaceTestSupport.cxx
    TestBoundaryGaps.cxx
    TestCurveAndSize.cxx
    TestWallThickness.cxx
    TestFaceMesher.cxx
    TestFaceMesherFamilies.cxx
    TestFaceMesherRandom.cxx
    TestNodeRemoval2D.cxx
    TestPredicates2D.cxx
    TestTriangulation2D.cxx
  LIBS afm_surface)
