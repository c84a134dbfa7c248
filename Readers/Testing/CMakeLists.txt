# C++ tests of the reader's OCCT core (Readers/OCCT). The VTK module system adds this folder
# when testing is on.
find_package(GTest REQUIRED)

add_executable(TestBRepModel Cxx/TestBRepModel.cxx)
target_link_libraries(TestBRepModel PRIVATE afm_occt_brep TKPrim TKBRep GTest::gtest_main)
target_compile_options(TestBRepModel PRIVATE ${AFM_WARNING_FLAGS})
add_test(NAME reader.core COMMAND TestBRepModel)
set_tests_properties(reader.core PROPERTIES LABELS "reader")

# The display tessellation in a worker process with time limits, and the worker itself.
add_executable(TestDisplayTessellation Cxx/TestDisplayTessellation.cxx)
target_link_libraries(TestDisplayTessellation PRIVATE afm_occt_brep TKPrim TKBO GTest::gtest_main)
target_compile_options(TestDisplayTessellation PRIVATE ${AFM_WARNING_FLAGS})
add_test(NAME reader.display COMMAND TestDisplayTessellation)
set_tests_properties(reader.display PROPERTIES LABELS "reader" TIMEOUT 300)

# Assemblies: outward, valid solids, their volume, gluing of touching parts.
add_executable(TestAssemblySolids Cxx/TestAssemblySolids.cxx)
target_link_libraries(TestAssemblySolids PRIVATE afm_occt_brep TKPrim TKBRep GTest::gtest_main)
target_compile_options(TestAssemblySolids PRIVATE ${AFM_WARNING_FLAGS})
add_test(NAME reader.assemblies COMMAND TestAssemblySolids)
set_tests_properties(reader.assemblies PROPERTIES LABELS "reader")

# The crash and time guards around OCCT.
add_executable(TestOCCTGuard Cxx/TestOCCTGuard.cxx)
target_link_libraries(TestOCCTGuard PRIVATE afm_occt_brep TKPrim GTest::gtest_main)
target_compile_options(TestOCCTGuard PRIVATE ${AFM_WARNING_FLAGS})
target_compile_definitions(TestOCCTGuard PRIVATE
  AFM_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions")
add_test(NAME reader.guard COMMAND TestOCCTGuard)
set_tests_properties(reader.guard PROPERTIES LABELS "reader")

# Truncated, byte-changed and reformatted copies of the Data models through the reader.
add_executable(TestReaderMutations Cxx/TestReaderMutations.cxx)
target_link_libraries(TestReaderMutations PRIVATE afm_occt_brep GTest::gtest_main)
target_compile_options(TestReaderMutations PRIVATE ${AFM_WARNING_FLAGS})
target_compile_definitions(TestReaderMutations PRIVATE AFM_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
add_test(NAME reader.mutations COMMAND TestReaderMutations)
set_tests_properties(reader.mutations PROPERTIES LABELS "reader" TIMEOUT 900 COST 170)

# Where the worker process may be forked: not in a multi-process MPI rank, never while another
# thread runs OCCT in this process.
add_executable(TestWorkerForkSafety Cxx/TestWorkerForkSafety.cxx)
target_link_libraries(TestWorkerForkSafety PRIVATE afm_occt_brep GTest::gtest_main)
target_compile_options(TestWorkerForkSafety PRIVATE ${AFM_WARNING_FLAGS})
target_compile_definitions(TestWorkerForkSafety PRIVATE AFM_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  AFM_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions")
add_test(NAME reader.fork_safety COMMAND TestWorkerForkSafety)
set_tests_properties(reader.fork_safety PROPERTIES LABELS "reader" TIMEOUT 300)
