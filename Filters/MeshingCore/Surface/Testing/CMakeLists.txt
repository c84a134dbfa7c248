afm_add_gtest(afm_surface_tests
  SOURCES
    FaceTestSupport.cpp
    TestCurveAndSize.cpp
    TestFaceMesher.cpp
    TestFaceMesherRandom.cpp
    TestPredicates2D.cpp
  LIBS afm_surface)
