# Tests that are not per-module: the reader core in C++, pvpython pipelines, corpus, MPI, GUI.
find_package(GTest REQUIRED)

add_executable(TestBRepModel Cxx/TestBRepModel.cxx)
target_link_libraries(TestBRepModel PRIVATE afm_occt_brep TKPrim TKBRep GTest::gtest_main)
target_compile_options(TestBRepModel PRIVATE ${AFM_WARNING_FLAGS})
add_test(NAME reader.core COMMAND TestBRepModel)
set_tests_properties(reader.core PROPERTIES LABELS "reader")

# The fuzzer's regression inputs through the read path (and, with clang, the fuzz target itself).
add_subdirectory(Fuzz)

add_subdirectory(Python)
