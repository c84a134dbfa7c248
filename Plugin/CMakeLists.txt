# paraview.plugin lives here, not at the root: paraview_plugin_build() adds this folder as a
# subdirectory, and the root's binary directory is already the build root.
paraview_add_plugin(AdvancingFrontMesher
  VERSION "${PROJECT_VERSION}"
  MODULES AFM::IOBRep AFM::FiltersMeshing AFM::IOSolverFormats
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Readers/vtk.module" "${PROJECT_SOURCE_DIR}/Filters/Meshing/vtk.module"
    "${PROJECT_SOURCE_DIR}/IO/SolverFormats/vtk.module"
  SERVER_MANAGER_XML AdvancingFrontMesher.xml)

# The command-line entry point: bin/afm-mesh runs python/afm_mesh.py with pvpython and this
# build's plugin.
find_program(AFM_PVPYTHON pvpython REQUIRED)
set(AFM_PVPYTHON "${AFM_PVPYTHON}" PARENT_SCOPE)
set(AFM_MESH_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/python/afm_mesh.py")
set(AFM_PLUGIN_PATH "$<TARGET_FILE:AdvancingFrontMesher>")
configure_file(python/afm-mesh.in "${CMAKE_CURRENT_BINARY_DIR}/afm-mesh.gen" @ONLY)
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/afm-mesh"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/afm-mesh.gen"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)
