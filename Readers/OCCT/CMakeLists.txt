# OCCT 7.6's imported targets carry no include directories: add them here.
add_library(afm_occt_brep STATIC
  BRepModel.cxx CADFileReaders.cxx SolidBuilder.cxx AssemblyGlue.cxx LengthUnits.cxx
  ShapeSummary.cxx ShapeText.cxx IsolatedLoad.cxx IsolatedWorker.cxx DisplayTessellation.cxx
  OCCTGuard.cxx OCCTMessages.cxx CreaseSplit.cxx)
set_target_properties(afm_occt_brep PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(afm_occt_brep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The thresholds CreaseSplit shares with the face mesher (ParameterDistortion.h).
target_include_directories(afm_occt_brep PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/MeshingCore/Surface)
target_include_directories(afm_occt_brep SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(afm_occt_brep PUBLIC
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKBO TKShHealing TKMesh
  TKXSBase TKIGES TKSTEP)
target_compile_options(afm_occt_brep PRIVATE ${AFM_WARNING_FLAGS})
# OCC_CATCH_SIGNALS is empty unless this is defined (OCCT itself is built with it on Linux).
set_source_files_properties(OCCTGuard.cxx PROPERTIES COMPILE_DEFINITIONS OCC_CONVERT_SIGNALS)
