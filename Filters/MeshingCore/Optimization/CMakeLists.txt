# afm_optimization: quality smoothing, 2-3 / 3-2 swaps and node collapse of tetrahedral meshes.
add_library(afm_optimization
  TetAdjacency.cxx
  QualitySmoothing.cxx
  EdgeFaceSwaps.cxx
  NodeCollapse.cxx
  SliverNodeInsertion.cxx
  TetMeshOptimizer.cxx)
target_include_directories(afm_optimization PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_optimization PUBLIC afm_geometry afm_threads Eigen3::Eigen)
target_compile_options(afm_optimization PRIVATE ${AFM_WARNING_FLAGS})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(Testing)
endif()
