# Generator of the project's shipped CAD models (IGES B-Rep and trimmed-surface forms) and the
# data.regenerate test that checks the committed files still match what the generator writes.
# Builds inside the plugin project (add_subdirectory(Data)) or on its own:
#   cmake -S Data -B /tmp/build-data && cmake --build /tmp/build-data && ctest --test-dir /tmp/build-data
cmake_minimum_required(VERSION 3.16)
if(NOT DEFINED PROJECT_NAME)
  # C too: ParaView's find-modules (FindHDF5, FindMPI) need it, see below.
  project(AfmData C CXX)
  enable_testing()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(OpenCASCADE REQUIRED)
# models.json is read and written with the nlohmann/json that ParaView's VTK ships
# (VTK::nlohmannjson, header-only); inside the project find_package(ParaView) has made the target.
if(NOT TARGET VTK::nlohmannjson)
  find_package(ParaView 5.11 REQUIRED)
endif()

add_executable(afm_generate_models
  GenerateModels/main.cxx
  GenerateModels/SimpleModels.cxx
  GenerateModels/PaperModels.cxx
  GenerateModels/ModelCatalog.cxx
  GenerateModels/ModelingSupport.cxx
  GenerateModels/ShapeSummary.cxx
  GenerateModels/IgesExport.cxx
  GenerateModels/IgesImport.cxx
  GenerateModels/IgesDirectory.cxx
  GenerateModels/Manifest.cxx
  GenerateModels/Generate.cxx
  GenerateModels/Check.cxx)

# Keep the program at <build>/Data/afm_generate_models in the project build too (the project puts
# other executables in <build>/bin), so the regeneration command in README.md holds for both.
set_target_properties(afm_generate_models PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

# OCCT 7.6's imported targets carry no include directories; SYSTEM keeps its headers' warnings out.
target_include_directories(afm_generate_models SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(afm_generate_models PRIVATE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
  TKFillet TKOffset TKShHealing TKXSBase TKIGES TKSTEP
  VTK::nlohmannjson)
# Inside the project, use its warning flags (cmake/AFMWarnings.cmake); standalone, the same set.
if(NOT DEFINED AFM_WARNING_FLAGS)
  set(AFM_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual)
endif()
target_compile_options(afm_generate_models PRIVATE ${AFM_WARNING_FLAGS})

# Regenerates every model into the build tree and compares with the committed files in Data/.
set(AFM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "Folder of the shipped IGES models")
add_test(NAME data.regenerate
  COMMAND afm_generate_models --check "${CMAKE_CURRENT_SOURCE_DIR}"
          --work "${CMAKE_CURRENT_BINARY_DIR}/regenerated")
set_tests_properties(data.regenerate PROPERTIES LABELS "data" TIMEOUT 600)
