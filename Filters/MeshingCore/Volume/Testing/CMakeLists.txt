add_library(afm_volume_testing STATIC SyntheticSurfaces.cxx MeshValidation.cxx LegacyVtkWriter.cxx)
target_include_directories(afm_volume_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_volume_testing PUBLIC afm_volume)
target_compile_options(afm_volume_testing PRIVATE ${AFM_WARNING_FLAGS})

afm_add_gtest(afm_volume_surface_tests SOURCES TestSurfaces.cxx LIBS afm_volume_testing)

# Not a test: prints tets/s on surfaces of growing size.
add_executable(afm_volume_benchmark VolumeBenchmark.cxx)
target_link_libraries(afm_volume_benchmark PRIVATE afm_volume_testing)
target_compile_options(afm_volume_benchmark PRIVATE ${AFM_WARNING_FLAGS})

add_library(afm_volume_fixtures STATIC FrontFixtures.cxx)
target_link_libraries(afm_volume_fixtures PUBLIC afm_volume_testing)
target_compile_options(afm_volume_fixtures PRIVATE ${AFM_WARNING_FLAGS})
afm_add_gtest(afm_volume_operator_tests SOURCES TestOperators.cxx TestChecks.cxx TestRecovery.cxx LIBS afm_volume_fixtures)
afm_add_gtest(afm_volume_interface_tests SOURCES TestInterface.cxx LIBS afm_volume_testing)
# The interior size field: grading at the growth rate, faster only near undercutting features.
afm_add_gtest(afm_volume_sizefield_tests SOURCES TestVolumeSizeField.cxx LIBS afm_volume_testing)
# One solid on several threads: boxes, merge, same mesh for any thread count.
afm_add_gtest(afm_volume_parallel_tests SOURCES TestParallelFront.cxx LIBS afm_volume_testing)
# 500 random closed surfaces from a fixed seed (issue 7); prints the outcome per family.
afm_add_gtest(afm_volume_property_tests SOURCES TestProperty.cxx RandomSurfaces.cxx
  LIBS afm_volume_testing)
# The first 30 cases of each family again, meshed in boxes of about 300 elements on two threads
# (ParallelFront), as large solids are. Not in the sanitizer build (Testing/Sanitizers): there
# the cases' budget of 20 s of CPU, summed over both threads, does not hold (uneven:7 takes 5 s
# in boxes in a normal build); the boxes' own tests (TestParallelFront) run there.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME core.volume.property.boxes
    COMMAND afm_volume_property_tests --gtest_filter=RandomSurfaces/RandomSurfaceFamily.*)
  set_tests_properties(core.volume.property.boxes PROPERTIES LABELS "core" TIMEOUT 900
    ENVIRONMENT "AFM_PROPERTY_TETS_PER_BOX=300;AFM_PROPERTY_CASES=30")
endif()

# Independent check of written meshes with the project's meshcheck.py (needs VTK's Python
# modules; the tests are not added when the checker or the modules are missing).
set(AFM_MESHCHECK "${CMAKE_CURRENT_SOURCE_DIR}/../../../../../shared/tools/meshcheck.py"
  CACHE FILEPATH "Path of meshcheck.py, the independent tetrahedral mesh checker")
set(AFM_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with vtkmodules for meshcheck.py")
add_executable(afm_write_test_meshes WriteTestMeshes.cxx)
target_link_libraries(afm_write_test_meshes PRIVATE afm_volume_testing)
target_compile_options(afm_write_test_meshes PRIVATE ${AFM_WARNING_FLAGS})
if(EXISTS "${AFM_MESHCHECK}" AND EXISTS "${AFM_PYTHON}")
  execute_process(COMMAND "${AFM_PYTHON}" -c "import vtkmodules, numpy"
    RESULT_VARIABLE afm_python_has_vtk OUTPUT_QUIET ERROR_QUIET)
  if(afm_python_has_vtk EQUAL 0)
    set(mesh_dir "${CMAKE_CURRENT_BINARY_DIR}/meshes")
    file(MAKE_DIRECTORY "${mesh_dir}")
    add_test(NAME core.volume.write_test_meshes COMMAND afm_write_test_meshes "${mesh_dir}")
    set_tests_properties(core.volume.write_test_meshes PROPERTIES FIXTURES_SETUP afm_meshes
      LABELS "core")
    foreach(mesh cube icosphere torus box3holes hollowsphere schonhardt thinplate poortriangles)
      add_test(NAME core.volume.meshcheck.${mesh}
        COMMAND "${AFM_PYTHON}" "${AFM_MESHCHECK}" "${mesh_dir}/${mesh}.vtk"
          --surface "${mesh_dir}/${mesh}_surface.vtk" --array NormalizedRadiusRatio)
      set_tests_properties(core.volume.meshcheck.${mesh} PROPERTIES FIXTURES_REQUIRED afm_meshes
        LABELS "core")
    endforeach()
  else()
    message(STATUS "meshcheck tests skipped: ${AFM_PYTHON} has no vtkmodules/numpy")
  endif()
else()
  message(STATUS "meshcheck tests skipped: ${AFM_MESHCHECK} not found")
endif()
