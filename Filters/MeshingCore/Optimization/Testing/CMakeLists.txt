afm_add_gtest(afm_optimization_tests
  SOURCES TestTetMeshOptimizer.cxx TestEdgeFaceSwaps.cxx TestSliverNodeInsertion.cxx
  LIBS afm_optimization afm_geometry)

# Meshes of the synthetic surfaces need the volume mesher and its test surfaces.
if(TARGET afm_volume_testing)
  afm_add_gtest(afm_optimization_surface_tests
    SOURCES TestSyntheticSurfaces.cxx
    LIBS afm_optimization afm_volume_testing)
  # Not a test: quality and time of the optimization on advancing-front meshes.
  add_executable(afm_optimization_benchmark OptimizationBenchmark.cxx)
  target_link_libraries(afm_optimization_benchmark PRIVATE afm_optimization afm_volume_testing)
  target_compile_options(afm_optimization_benchmark PRIVATE ${AFM_WARNING_FLAGS})
endif()
