# afm_pipeline: the volume step without VTK: solids -> tets -> optimize (on a thread pool) ->
# one mesh with shared interface nodes -> 10-node -> repair of curved elements.
add_library(afm_pipeline
  ParallelSolidMesher.cxx
  SolidNodeSharing.cxx
  TetMeshAssembly.cxx
  VolumePipeline.cxx)
target_include_directories(afm_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_pipeline PUBLIC afm_volume afm_optimization afm_highorder afm_threads
  Eigen3::Eigen)
target_compile_options(afm_pipeline PRIVATE ${AFM_WARNING_FLAGS})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(Testing)
endif()
