afm_add_gtest(afm_highorder_tests
  SOURCES TestQuadraticTetJacobian.cxx TestCurvedMeshRepair.cxx CurvedMeshFixtures.cxx
  LIBS afm_highorder afm_geometry)
