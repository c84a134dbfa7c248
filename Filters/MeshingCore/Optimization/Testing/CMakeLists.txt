afm_add_gtest(afm_optimization_tests
  SOURCES TestTetMeshOptimizer.cxx TestEdgeFaceSwaps.cxx
  LIBS afm_optimization afm_geometry)
