#include "LegacyVtkWriter.h"

#include "Quality.h"

#include <fstream>

namespace afm::testing
{
namespace
{
void writePoints(std::ofstream& out, const std::vector<Eigen::Vector3d>& points)
{
  out << "# vtk DataFile Version 3.0\nafm mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << points.size() << " double\n";
  out.precision(17);
  for (const auto& p : points)
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
}
} // namespace

bool writeTetrahedraVtk(const std::string& path, const TetrahedralizeResult& mesh)
{
  std::ofstream out(path);
  if (!out)
    return false;
  writePoints(out, mesh.points);
  const size_t n = mesh.tets.size();
  out << "CELLS " << n << " " << 5 * n << "\n";
  for (const auto& t : mesh.tets)
    out << "4 " << t[0] << " " << t[1] << " " << t[2] << " " << t[3] << "\n";
  out << "CELL_TYPES " << n << "\n";
  for (size_t i = 0; i < n; ++i)
    out << "10\n";
  out << "CELL_DATA " << n << "\nSCALARS NormalizedRadiusRatio double 1\nLOOKUP_TABLE default\n";
  const auto& P = mesh.points;
  for (const auto& t : mesh.tets)
    out << tetRadiusRatio(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) << "\n";
  out << "SCALARS Operator int 1\nLOOKUP_TABLE default\n";
  for (Operator op : mesh.tetOperator)
    out << static_cast<int>(op) << "\n";
  return static_cast<bool>(out);
}

bool writeSurfaceVtk(const std::string& path, const SurfaceTriangulation& surface)
{
  std::ofstream out(path);
  if (!out)
    return false;
  writePoints(out, surface.points);
  const size_t n = surface.triangles.size();
  out << "CELLS " << n << " " << 4 * n << "\n";
  for (const auto& t : surface.triangles)
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  out << "CELL_TYPES " << n << "\n";
  for (size_t i = 0; i < n; ++i)
    out << "5\n";
  return static_cast<bool>(out);
}

} // namespace afm::testing
