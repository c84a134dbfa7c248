# afm_highorder: validity and repair of 10-node (quadratic) tetrahedra: exact Bezier bounds of the
# Jacobian determinant, and the repair of curved elements that are inverted anywhere.
add_library(afm_highorder
  QuadraticTetJacobian.cxx
  CurvedMeshRepair.cxx)
target_include_directories(afm_highorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_highorder PUBLIC afm_threads Eigen3::Eigen PRIVATE afm_geometry)
target_compile_options(afm_highorder PRIVATE ${AFM_WARNING_FLAGS})
# sqrt without errno (its arguments are sums of squares), and a division evaluated where its
# result is then not used (no trap is ever enabled), let the compiler evaluate the scaled
# Jacobian's sample points two at a time; the values are the same.
set_source_files_properties(QuadraticTetJacobian.cxx
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(Testing)
endif()
