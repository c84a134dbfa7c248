# afm_volume: the edge-based advancing-front tetrahedralizer (front, operators, checks, sizing,
# recovery, driver, the boxes that put one solid on several threads) on top of afm_geometry.
add_library(afm_volume
  Tetrahedralizer.cxx
  SurfaceValidation.cxx
  VolumeSizeField.cxx
  Front.cxx
  MeshState.cxx
  Move.cxx
  OverlapCheck.cxx
  NodeFaceDistanceCheck.cxx
  EdgeDistanceCheck.cxx
  CornerTet.cxx
  TrimmingOperator.cxx
  WedgingOperator.cxx
  DiggingOperator.cxx
  SplittingOperator.cxx
  LocalFinishingOperator.cxx
  OctahedralOperator.cxx
  KernelPoint.cxx
  Recovery.cxx
  AdvancingFrontDriver.cxx
  ParallelFront.cxx)
target_include_directories(afm_volume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_volume PUBLIC afm_geometry Eigen3::Eigen PRIVATE afm_threads)
target_compile_options(afm_volume PRIVATE ${AFM_WARNING_FLAGS})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(Testing)
endif()
