# The meshing core: plain C++17 on Eigen, no VTK or OCCT types in its interface.
# Builds inside the plugin project or on its own:
#   cmake -S Filters/MeshingCore -B build-core && cmake --build build-core && ctest --test-dir build-core
cmake_minimum_required(VERSION 3.16)
if(NOT DEFINED PROJECT_NAME)
  project(MeshingCore CXX)
  enable_testing()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Static: the core links into the plugin's modules and needs no installing of its own.
set(BUILD_SHARED_LIBS OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/AFMWarnings.cmake)

include(GoogleTest)
# Adds a GoogleTest executable NAME (afm_<module>_<what>_tests) from SOURCES linked to LIBS, and
# one ctest per test case, named core.<module>.<what>.<Suite>.<Test>, so that they run side by
# side and a failure names its case.
function(afm_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${AFM_WARNING_FLAGS})
  string(REGEX REPLACE "^afm_(.*)_tests$" "\\1" prefix "${name}")
  string(REPLACE "_" "." prefix "core.${prefix}.")
  gtest_discover_tests(${name} TEST_PREFIX "${prefix}" DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "core" TIMEOUT 600)
endfunction()

option(AFM_WITH_VOLUME "Build the advancing-front tetrahedralizer core" ON)
option(AFM_WITH_SURFACE "Build the parametric surface (2D) mesher core" ON)

# Threads/: parallelFor and thread counts, shared by the optimizer and the pipeline.
add_subdirectory(Threads)
# Geometry/ (predicates, quality measures, spatial search) is shared by both meshers.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Geometry/CMakeLists.txt)
  add_subdirectory(Geometry)
endif()
if(AFM_WITH_VOLUME AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Volume/CMakeLists.txt)
  add_subdirectory(Volume)
endif()
if(AFM_WITH_SURFACE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Surface/CMakeLists.txt)
  add_subdirectory(Surface)
endif()
# HighOrder/: exact validity and repair of curved 10-node tetrahedra.
add_subdirectory(HighOrder)
# Optimization/: quality smoothing and 2-3 / 3-2 swaps of tetrahedral meshes.
add_subdirectory(Optimization)
# Pipeline/: the whole volume step (solids -> tets -> optimize -> 10-node -> repair, threads).
if(AFM_WITH_VOLUME)
  add_subdirectory(Pipeline)
endif()
