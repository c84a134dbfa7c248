# afm_geometry: exact predicates, intersection tests, tetrahedron quality, spatial indices.
add_library(afm_geometry
  ExactArithmetic.cxx
  Predicates.cxx
  Intersections.cxx
  Distance.cxx
  Quality.cxx
  BatchedRadiusRatios.cxx
  AabbTree.cxx
  StaticBoxTree.cxx
  SurfaceIntersections.cxx)
target_include_directories(afm_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_geometry PUBLIC Eigen3::Eigen PRIVATE afm_threads)
target_compile_options(afm_geometry PRIVATE ${AFM_WARNING_FLAGS})
# sqrt without errno (its arguments are sums of squares) lets the compiler evaluate batches of
# tets two at a time; the values are the same.
set_source_files_properties(BatchedRadiusRatios.cxx PROPERTIES COMPILE_OPTIONS -fno-math-errno)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(Testing)
endif()
