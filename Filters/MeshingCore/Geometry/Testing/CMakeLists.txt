afm_add_gtest(afm_geometry_tests
  SOURCES TestPredicates.cxx TestIntersections.cxx TestQuality.cxx TestAabbTree.cxx TestDistance.cxx
  LIBS afm_geometry)
