# paraview.plugin lives here, not at the root: paraview_plugin_build() adds this folder as a
# subdirectory, and the root's binary directory is already the build root.
paraview_add_plugin(AdvancingFrontMesher
  VERSION "${PROJECT_VERSION}"
  MODULES AFM::IOBRep
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Readers/vtk.module"
  SERVER_MANAGER_XML AdvancingFrontMesher.xml)
