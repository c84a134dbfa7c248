afm_add_gtest(afm_geometry_tests
  SOURCES TestPredicates.cxx TestIntersections.cxx TestQuality.cxx TestAabbTree.cxx TestDistance.cxx
    TestStaticBoxTree.cxx TestSurfaceIntersections.cxx
  LIBS afm_geometry)
