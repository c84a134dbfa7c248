# Writers of the tetrahedralizer's mesh for solvers (CalculiX/Abaqus .inp, Gmsh .msh 4.1), with
# element sets per solid and node sets / element-face surfaces / physical groups per B-Rep face.
vtk_module_add_module(AFM::IOSolverFormats
  CLASSES vtkSolverMeshWriter vtkCalculiXInpWriter vtkGmshMeshWriter
  SOURCES SolverMesh.cxx
  PRIVATE_HEADERS SolverMesh.h)
vtk_module_compile_options(AFM::IOSolverFormats PRIVATE ${AFM_VTK_WARNING_FLAGS})
