cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's FindHDF5 compiles a C test program.
project(AdvancingFrontMesher VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(ParaView 5.11 REQUIRED)
find_package(OpenCASCADE REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(GNUInstallDirs)
include(CTest)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

include(cmake/AFMWarnings.cmake)

# The meshing core: plain C++17 on Eigen, no VTK or OCCT in its interface.
add_subdirectory(Filters/MeshingCore)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS ${plugins})

# Data/: the program that generates the shipped CAD models, and its regeneration test.
option(AFM_BUILD_DATA_GENERATOR "Build the Data model generator" ON)
if(AFM_BUILD_DATA_GENERATOR)
  add_subdirectory(Data)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
