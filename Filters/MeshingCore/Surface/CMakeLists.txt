# afm_surface: the parameter-plane surface mesher (curve discretization, size field, face mesher).
add_library(afm_surface
  BoundaryLoops.cpp
  ConstrainedDelaunay2D.cpp
  CurveDiscretizer.cpp
  EdgeSwap2D.cpp
  FaceMesher.cpp
  FaceMidsideNodes.cpp
  FaceTriangulation.cpp
  FrontalMesher2D.cpp
  MeshSmoother2D.cpp
  MidsideNode.cpp
  ParametricSurface.cpp
  Predicates2D.cpp
  SizeFunction.cpp
  SurfaceMetric.cpp
  Triangulation2D.cpp
  TriangleQuality.cpp)
target_include_directories(afm_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_surface PUBLIC Eigen3::Eigen)
target_compile_options(afm_surface PRIVATE ${AFM_WARNING_FLAGS})

add_subdirectory(Testing)
