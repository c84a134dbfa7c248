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
afm_add_gtest(afm_volume_operator_tests SOURCES TestOperators.cxx TestChecks.cxx LIBS afm_volume_fixtures)
