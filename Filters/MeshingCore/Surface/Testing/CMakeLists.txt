afm_add_gtest(afm_surface_tests
  SOURCES
    FaceTestSupport.cpp
    TestFaceMesher.cpp
  LIBS afm_surface)
