# OCCT-only helpers (reading, sewing, healing, serialization); private to the project's modules.
add_subdirectory(OCCT)

vtk_module_add_module(AFM::IOBRep
  CLASSES vtkIGESBRepReader
  SOURCES BRepToPolyData.cxx
  PRIVATE_HEADERS BRepToPolyData.h)
vtk_module_link(AFM::IOBRep PRIVATE afm_occt_brep)
vtk_module_compile_options(AFM::IOBRep PRIVATE ${AFM_VTK_WARNING_FLAGS})
