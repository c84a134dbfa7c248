#include "MeshValidation.h"

#include "Predicates.h"
#include "Quality.h"
#include "SyntheticSurfaces.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <vector>

namespace afm::testing
{

std::string MeshReport::summary() const
{
  std::ostringstream s;
  s << tets << " tets, S min " << minQuality << " mean " << meanQuality << ", "
    << 100 * fractionAbove08 << "% S>=0.8, min dihedral " << minDihedral << " deg, volume error "
    << relativeVolumeError << ", ops:";
  for (int i = 0; i < operatorCount; ++i)
    s << " " << operatorName(static_cast<Operator>(i)) << "=" << operatorCounts[i];
  if (!valid())
    s << " INVALID: bad indices " << badTets << ", nonpositive " << nonPositive << ", faces>2 "
      << facesSharedByMoreThanTwo << ", same side " << facesSameSide << ", boundary not input "
      << boundaryFacesNotInInput << ", input not once " << inputTrianglesNotOnce
      << ", unused input points " << unusedInputPoints << ", moved input points "
      << movedInputPoints << (operatorsMatch ? "" : ", operator tags do not match the tets");
  return s.str();
}

MeshReport checkMesh(const SurfaceTriangulation& input, const TetrahedralizeResult& result)
{
  MeshReport report;
  const auto& P = result.points;
  report.tets = static_cast<int>(result.tets.size());
  report.operatorsMatch = result.tetOperator.size() == result.tets.size();
  const int pointCount = static_cast<int>(P.size());
  std::vector<char> usedByTets(P.size(), 0);
  std::map<std::array<int, 3>, int> faceUses;
  std::map<std::array<int, 3>, int> faceParity;
  double sumQuality = 0;
  int above = 0;
  report.minQuality = 1;
  report.minDihedral = 180;
  for (size_t t = 0; t < result.tets.size(); ++t)
  {
    const auto& tet = result.tets[t];
    bool indicesOk = true;
    for (int i = 0; i < 4; ++i)
    {
      indicesOk = indicesOk && tet[i] >= 0 && tet[i] < pointCount;
      for (int j = 0; j < i; ++j)
        indicesOk = indicesOk && tet[i] != tet[j];
    }
    if (!indicesOk)
    {
      ++report.badTets;
      continue;
    }
    for (int n : tet)
      usedByTets[n] = 1;
    const double volume = tetVolume(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]);
    if (orient3d(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]) <= 0 || !(volume > 0))
      ++report.nonPositive;
    report.volume += volume;
    const double s = tetRadiusRatio(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]);
    report.minQuality = std::min(report.minQuality, s);
    sumQuality += s;
    above += s >= 0.8;
    report.minDihedral = std::min(
      report.minDihedral, dihedralAngles(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]).minDegrees);
    const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    for (const auto& f : faces)
    {
      std::array<int, 3> key{ tet[f[0]], tet[f[1]], tet[f[2]] };
      // Parity of the sort: the two tets on an interior face see it in opposite orientations.
      int swaps = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
          swaps += key[i] > key[j];
      std::sort(key.begin(), key.end());
      ++faceUses[key];
      faceParity[key] += swaps % 2 ? -1 : 1;
    }
    if (t < result.tetOperator.size())
      ++report.operatorCounts[static_cast<int>(result.tetOperator[t])];
  }
  if (report.tets > 0)
  {
    report.meanQuality = sumQuality / report.tets;
    report.fractionAbove08 = static_cast<double>(above) / report.tets;
  }
  std::map<std::array<int, 3>, int> inputFaces;
  for (auto t : input.triangles)
  {
    std::sort(t.begin(), t.end());
    ++inputFaces[t];
  }
  for (const auto& [key, uses] : faceUses)
  {
    if (uses > 2)
      ++report.facesSharedByMoreThanTwo;
    if (uses == 2 && faceParity[key] != 0)
      ++report.facesSameSide;
    if (uses == 1 && !inputFaces.count(key))
      ++report.boundaryFacesNotInInput;
  }
  for (const auto& [key, count] : inputFaces)
  {
    auto it = faceUses.find(key);
    if (count != 1 || it == faceUses.end() || it->second != 1)
      ++report.inputTrianglesNotOnce;
  }
  std::vector<char> usedByInput(input.points.size(), 0);
  for (const auto& t : input.triangles)
    for (int n : t)
      if (n >= 0 && n < static_cast<int>(input.points.size()))
        usedByInput[n] = 1;
  for (std::size_t i = 0; i < input.points.size(); ++i)
  {
    if (i >= P.size() || !(P[i] == input.points[i]))
      ++report.movedInputPoints;
    if (usedByInput[i] && (i >= P.size() || !usedByTets[i]))
      ++report.unusedInputPoints;
  }
  report.enclosedVolume = std::abs(enclosedVolume(input));
  report.relativeVolumeError =
    std::abs(report.volume - report.enclosedVolume) / std::max(report.enclosedVolume, 1e-300);
  return report;
}

} // namespace afm::testing
