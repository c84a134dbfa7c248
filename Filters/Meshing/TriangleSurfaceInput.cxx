#include "TriangleSurfaceInput.h"

#include "SolidNodeSharing.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace afm
{
namespace
{
struct PointKey
{
  double x, y, z;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PointKeyHash
{
  size_t operator()(const PointKey& k) const
  {
    const std::hash<double> h;
    return h(k.x) ^ (h(k.y) * 31) ^ (h(k.z) * 131);
  }
};

// One warning per kind of contact, naming the solid pairs (by SolidId).
void reportContacts(const std::vector<SolidContact>& contacts,
                    const std::vector<int>& solidIds,
                    std::vector<std::string>& warnings)
{
  std::ostringstream overlapping, touching;
  int overlaps = 0, touches = 0;
  constexpr int listed = 12;
  for (const SolidContact& c : contacts)
  {
    const bool overlap = c.sameSideTriangles > 0;
    int& count = overlap ? overlaps : touches;
    std::ostringstream& list = overlap ? overlapping : touching;
    if (count < listed)
    {
      list << (count ? ", " : "") << solidIds[c.solidA] << " and " << solidIds[c.solidB] << " ("
           << (overlap ? c.sameSideTriangles : c.splitNodes) << ")";
    }
    ++count;
  }
  auto more = [](int count)
  { return count > listed ? ", and " + std::to_string(count - listed) + " more pairs" : ""; };
  if (overlaps)
  {
    warnings.push_back("solids " + overlapping.str() + more(overlaps) +
                       " overlap (in brackets: boundary triangles of both on the same side): each "
                       "is meshed on its own and their meshes share no nodes there");
  }
  if (touches)
  {
    warnings.push_back("solids " + touching.str() + more(touches) +
                       " meet at nodes (in brackets: how many) without a face they share there, "
                       "along an edge or at a point: their meshes are not joined at those nodes");
  }
}

// "faces 2, 5 and 6, open along 16 mesh edges (one near (x, y, z))": the mesh edges that only
// one of the triangles uses are where the faces stop without a neighbour.
std::string describeOpenFaces(vtkDataSet* input,
                              const std::vector<std::array<vtkIdType, 3>>& triangles,
                              const std::set<int>& faceIds)
{
  if (triangles.empty())
  {
    return {};
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (const auto& t : triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      ++uses[{ std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3]) }];
    }
  }
  int free = 0;
  std::pair<vtkIdType, vtkIdType> first{ -1, -1 };
  for (const auto& [edge, count] : uses)
  {
    if (count == 1 && free++ == 0)
    {
      first = edge;
    }
  }
  std::ostringstream text;
  constexpr size_t listed = 12;
  text << (faceIds.size() == 1 ? "face " : "faces ");
  size_t k = 0;
  for (const int id : faceIds)
  {
    if (k == listed)
    {
      text << " and " << faceIds.size() - listed << " more";
      break;
    }
    text << (k == 0 ? "" : (k + 1 == faceIds.size() ? " and " : ", ")) << id;
    ++k;
  }
  if (free == 0)
  {
    text << " (closed by their mesh edges, but not a solid)";
    return text.str();
  }
  double a[3], b[3];
  input->GetPoint(first.first, a);
  input->GetPoint(first.second, b);
  text << ", open along " << free << " mesh edge" << (free == 1 ? "" : "s") << " (one near ("
       << 0.5 * (a[0] + b[0]) << ", " << 0.5 * (a[1] + b[1]) << ", " << 0.5 * (a[2] + b[2]) << "))";
  return text.str();
}
}

TriangleSurfaceInput extractTriangleSurface(vtkDataSet* input)
{
  TriangleSurfaceInput result;
  const vtkIdType nCells = input->GetNumberOfCells();
  vtkDataArray* solidIds = input->GetCellData()->GetArray("SolidId");
  vtkDataArray* faceIds = input->GetCellData()->GetArray("FaceId");

  // Points with identical coordinates are one node (STL files repeat them per triangle).
  std::unordered_map<PointKey, vtkIdType, PointKeyHash> firstAt;
  std::vector<vtkIdType> canonical(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate";
      result.error = msg.str();
      return result;
    }
    canonical[i] = firstAt.emplace(PointKey{ p[0], p[1], p[2] }, i).first->second;
  }

  std::map<int, std::vector<std::array<vtkIdType, 3>>> trianglesBySolid;
  std::map<int, std::vector<int>> faceIdsBySolid; // beside trianglesBySolid
  int linear = 0, quadratic = 0;
  std::vector<std::array<vtkIdType, 3>> openTriangles;
  std::set<int> openFaceIds;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const int type = input->GetCellType(c);
    if (type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_LINE ||
        type == VTK_POLY_LINE || type == VTK_EMPTY_CELL)
    {
      continue;
    }
    if (type != VTK_TRIANGLE && type != VTK_QUADRATIC_TRIANGLE)
    {
      std::ostringstream msg;
      msg << "cell " << c << " is not a triangle (VTK cell type " << type
          << "); the input must be a closed triangle surface";
      result.error = msg.str();
      return result;
    }
    const int solid = solidIds ? static_cast<int>(solidIds->GetComponent(c, 0)) : 0;
    input->GetCellPoints(c, ids);
    std::array<vtkIdType, 3> corners = { canonical[ids->GetId(0)],
                                         canonical[ids->GetId(1)],
                                         canonical[ids->GetId(2)] };
    if (solid < 0)
    {
      openTriangles.push_back(corners);
      openFaceIds.insert(faceIds ? static_cast<int>(faceIds->GetComponent(c, 0)) : 0);
      continue;
    }
    if (type == VTK_QUADRATIC_TRIANGLE)
    {
      ++quadratic;
      for (int e = 0; e < 3; ++e)
      {
        const vtkIdType a = corners[e], b = corners[(e + 1) % 3];
        const vtkIdType mid = canonical[ids->GetId(3 + e)];
        InputMidNode& node = result.volume.edgeMidNodes[{ std::min(a, b), std::max(a, b) }];
        node.inputId = mid;
        input->GetPoint(mid, node.position.data());
      }
    }
    else
    {
      ++linear;
    }
    trianglesBySolid[solid].push_back(corners);
    faceIdsBySolid[solid].push_back(faceIds ? static_cast<int>(faceIds->GetComponent(c, 0)) : 0);
  }
  if (linear > 0 && quadratic > 0)
  {
    result.error = "the input mixes linear and quadratic triangles";
    return result;
  }
  result.quadratic = quadratic > 0;
  result.openFaces = describeOpenFaces(input, openTriangles, openFaceIds);

  std::vector<std::vector<std::array<std::int64_t, 3>>> solidTriangles;
  std::vector<int> solidIdOfIndex;
  for (const auto& [solidId, triangles] : trianglesBySolid)
  {
    solidIdOfIndex.push_back(solidId);
    auto& list = solidTriangles.emplace_back();
    for (const auto& t : triangles)
    {
      list.push_back({ t[0], t[1], t[2] });
    }
  }
  NodeCopies copies;
  if (solidTriangles.size() > 1)
  {
    std::vector<Eigen::Vector3d> points(static_cast<size_t>(input->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoint(i, points[i].data());
    }
    copies = assignNodeCopies(solidTriangles, points);
    reportContacts(copies.contacts, solidIdOfIndex, result.warnings);
  }

  for (const auto& [solidId, triangles] : trianglesBySolid)
  {
    const size_t index = result.volume.solids.size();
    SolidInput solid;
    solid.solidId = solidId;
    std::unordered_map<vtkIdType, int> local;
    for (const auto& t : triangles)
    {
      std::array<int, 3> tri;
      for (int k = 0; k < 3; ++k)
      {
        auto it = local.find(t[k]);
        if (it == local.end())
        {
          it = local.emplace(t[k], static_cast<int>(solid.inputIds.size())).first;
          solid.inputIds.push_back(t[k]);
          solid.pointCopies.push_back(copies.copyOf(index, t[k]));
          double p[3];
          input->GetPoint(t[k], p);
          solid.surface.points.emplace_back(p[0], p[1], p[2]);
        }
        tri[k] = it->second;
      }
      solid.surface.triangles.push_back(tri);
    }
    solid.faceIds = std::move(faceIdsBySolid[solidId]);
    result.volume.solids.push_back(std::move(solid));
  }
  result.ok = true;
  return result;
}
}
