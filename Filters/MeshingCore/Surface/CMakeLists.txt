# afm_surface: the parameter-plane surface mesher (curve discretization, size field, face mesher).
add_library(afm_surface
  BoundaryGaps.cxx
  BoundaryLoops.cxx
  ConstrainedDelaunay2D.cxx
  CurveDiscretizer.cxx
  EdgeSwap2D.cxx
  FaceMesher.cxx
  FaceMidsideNodes.cxx
  FaceTriangulation.cxx
  FrontalMesher2D.cxx
  MeshSmoother2D.cxx
  MidsideNode.cxx
  NodeRemoval2D.cxx
  ProjectedSurface.cxx
  ParametricSurface.cxx
  Predicates2D.cxx
  SizeFunction.cxx
  SurfaceMetric.cxx
  Triangulation2D.cxx
  TriangleQuality.cxx
  WallThickness.cxx)
target_include_directories(afm_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_surface PUBLIC afm_geometry Eigen3::Eigen)
target_compile_options(afm_surface PRIVATE ${AFM_WARNING_FLAGS})

add_subdirectory(Testing)
