vtk_module_add_module(AFM::FiltersMeshing
  CLASSES vtkAdvancingFrontTetrahedralize
  SOURCES TriangleSurfaceInput.cxx TetMeshOutput.cxx
  PRIVATE_HEADERS TriangleSurfaceInput.h TetMeshOutput.h)
vtk_module_link(AFM::FiltersMeshing PRIVATE afm_volume afm_geometry)
vtk_module_compile_options(AFM::FiltersMeshing PRIVATE ${AFM_VTK_WARNING_FLAGS})
