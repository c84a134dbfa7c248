# VTK wrappers of the meshing core. OCCT appears only in the private B-Rep sources.
vtk_module_add_module(AFM::FiltersMeshing
  CLASSES vtkAdvancingFrontTetrahedralize vtkBRepSurfaceMesh
  SOURCES TriangleSurfaceInput.cxx TetMeshOutput.cxx MeshQualitySummary.cxx
    SolidDistribution.cxx SystemMemory.cxx BRepSurfaceMesher.cxx BRepFaceSurface.cxx
    DataSetSizeField.cxx TangentCorners.cxx
  PRIVATE_HEADERS TriangleSurfaceInput.h TetMeshOutput.h MeshQualitySummary.h
    SolidDistribution.h SystemMemory.h BRepSurfaceMesher.h BRepFaceSurface.h DataSetSizeField.h
    TangentCorners.h)
vtk_module_link(AFM::FiltersMeshing PRIVATE
  afm_pipeline afm_volume afm_optimization afm_geometry afm_surface afm_highorder afm_occt_brep)
vtk_module_compile_options(AFM::FiltersMeshing PRIVATE ${AFM_VTK_WARNING_FLAGS})
