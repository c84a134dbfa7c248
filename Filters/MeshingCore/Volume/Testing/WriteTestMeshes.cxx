// Meshes a few synthetic surfaces and writes each tetrahedral mesh (NAME.vtk, with the
// NormalizedRadiusRatio cell array) and its input surface (NAME_surface.vtk) into the directory
// given as the first argument, for the independent checker meshcheck.py. Exit code 1 when a
// surface does not mesh.
#include "LegacyVtkWriter.h"
#include "SyntheticSurfaces.h"

#include <iostream>

using namespace afm;
using namespace afm::testing;

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: afm_write_test_meshes OUTPUT_DIRECTORY\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::vector<std::pair<std::string, SurfaceTriangulation>> surfaces = {
    { "cube", subdividedCube(4) },        { "icosphere", icosphere(3) },
    { "torus", torus(2.0, 0.7, 32, 12) }, { "box3holes", boxWithHoles(3) },
    { "hollowsphere", hollowSphere(2) },  { "schonhardt", twistedPrism(30) },
    { "thinplate", thinPlate() },         { "poortriangles", cubeWithPoorTriangles() }
  };
  int failures = 0;
  for (const auto& [name, surface] : surfaces)
  {
    const TetrahedralizeResult result = tetrahedralize(surface, TetrahedralizeOptions{});
    if (result.status != TetrahedralizeResult::Status::Success)
    {
      std::cerr << name << ": " << result.message << "\n";
      ++failures;
      continue;
    }
    if (!writeTetrahedraVtk(dir + "/" + name + ".vtk", result) ||
        !writeSurfaceVtk(dir + "/" + name + "_surface.vtk", surface))
    {
      std::cerr << name << ": cannot write into " << dir << "\n";
      ++failures;
    }
    std::cout << name << ": " << result.tets.size() << " tetrahedra\n";
  }
  return failures == 0 ? 0 : 1;
}
