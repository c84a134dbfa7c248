#include "Front.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_set>

namespace afm
{
namespace
{
// Position of node n in the face, or -1.
int localIndex(const Face& f, int n)
{
  for (int i = 0; i < 3; ++i)
    if (f[i] == n)
      return i;
  return -1;
}

bool holdsDirectedEdge(const Face& f, int a, int b)
{
  const int i = localIndex(f, a);
  return i >= 0 && f[(i + 1) % 3] == b;
}

int thirdNode(const Face& f, int a, int b)
{
  for (int n : f)
    if (n != a && n != b)
      return n;
  return -1;
}

const std::vector<int> noFaces;
} // namespace

Front::Front(const std::vector<Eigen::Vector3d>& points)
  : Points(points)
{
}

void Front::ensureNode(int node)
{
  if (node >= static_cast<int>(NodeFaces.size()))
    NodeFaces.resize(node + 1);
}

Box Front::faceBox(int faceId) const
{
  const Face& f = Faces[faceId].nodes;
  const Eigen::Vector3d& p0 = Points[f[0]];
  const Eigen::Vector3d& p1 = Points[f[1]];
  const Eigen::Vector3d& p2 = Points[f[2]];
  return { p0.cwiseMin(p1).cwiseMin(p2), p0.cwiseMax(p1).cwiseMax(p2) };
}

int Front::addFace(const Face& face)
{
  const int id = static_cast<int>(Faces.size());
  Entry entry;
  entry.nodes = face;
  entry.alive = true;
  Faces.push_back(entry);
  Faces[id].treeHandle = Tree.insert(faceBox(id), id);
  for (int n : face)
  {
    ensureNode(n);
    NodeFaces[n].push_back(id);
  }
  ++AliveCount;
  return id;
}

void Front::removeFace(int faceId)
{
  Entry& entry = Faces[faceId];
  if (!entry.alive)
    return;
  entry.alive = false;
  Tree.remove(entry.treeHandle);
  entry.treeHandle = -1;
  for (int n : entry.nodes)
  {
    auto& list = NodeFaces[n];
    list.erase(std::find(list.begin(), list.end(), faceId));
  }
  --AliveCount;
}

const std::vector<int>& Front::facesAt(int node) const
{
  return node < static_cast<int>(NodeFaces.size()) ? NodeFaces[node] : noFaces;
}

int Front::findFace(int a, int b, int c) const
{
  for (int f : facesAt(a))
  {
    const Face& face = Faces[f].nodes;
    const int i = localIndex(face, a);
    if (face[(i + 1) % 3] == b && face[(i + 2) % 3] == c)
      return f;
  }
  return -1;
}

bool Front::hasEdge(int a, int b) const
{
  for (int f : facesAt(a))
    if (localIndex(Faces[f].nodes, b) >= 0)
      return true;
  return false;
}

int Front::nodeDegree(int node) const
{
  thread_local std::vector<int> neighbours; // reused: the octahedral operator asks at every step
  neighbours.clear();
  for (int f : facesAt(node))
    for (int n : Faces[f].nodes)
      if (n != node && std::find(neighbours.begin(), neighbours.end(), n) == neighbours.end())
        neighbours.push_back(n);
  return static_cast<int>(neighbours.size());
}

void Front::facesWithDirectedEdge(int a, int b, std::vector<int>& out) const
{
  out.clear();
  for (int f : facesAt(a))
    if (holdsDirectedEdge(Faces[f].nodes, a, b))
      out.push_back(f);
}

double Front::interiorAngle(int a, int b, int c, int d) const
{
  const Eigen::Vector3d& pa = Points[a];
  const Eigen::Vector3d e = (Points[b] - pa).normalized();
  Eigen::Vector3d u1 = Points[c] - pa;
  u1 -= e * e.dot(u1);
  Eigen::Vector3d u2 = Points[d] - pa;
  u2 -= e * e.dot(u2);
  u1.normalize();
  u2.normalize();
  // Face (a,b,c) has outward normal e x u1; the region lies towards -(e x u1).
  const Eigen::Vector3d inward = -e.cross(u1);
  double angle = std::atan2(u2.dot(inward), u2.dot(u1));
  if (angle < 0)
    angle += 2 * M_PI;
  return angle;
}

int Front::partnerFace(int faceId, int a, int b, double* angle) const
{
  const Face& f = Faces[faceId].nodes;
  const int c = thirdNode(f, a, b);
  int best = -1;
  double bestAngle = 1e300;
  for (int g : facesAt(b))
  {
    const Face& face = Faces[g].nodes;
    if (!holdsDirectedEdge(face, b, a))
      continue;
    const int d = thirdNode(face, a, b);
    // The same triangle with the opposite orientation closes a zero-volume pocket: angle 0.
    const double gAngle = d == c ? 0.0 : interiorAngle(a, b, c, d);
    if (gAngle < bestAngle)
    {
      bestAngle = gAngle;
      best = g;
    }
  }
  if (angle && best >= 0)
    *angle = bestAngle;
  return best;
}

FrontEdge Front::edge(int leftFace, int a, int b, int rightFace) const
{
  const int c = thirdNode(Faces[leftFace].nodes, a, b);
  const int d = thirdNode(Faces[rightFace].nodes, a, b);
  return edge(leftFace, a, b, rightFace, c == d ? 0.0 : interiorAngle(a, b, c, d));
}

FrontEdge Front::edge(int leftFace, int a, int b, int rightFace, double angle) const
{
  FrontEdge e;
  e.a = a;
  e.b = b;
  e.leftFace = leftFace;
  e.rightFace = rightFace;
  e.c = thirdNode(Faces[leftFace].nodes, a, b);
  e.d = thirdNode(Faces[rightFace].nodes, a, b);
  e.el1 = { b, e.c };
  e.el2 = { e.c, a };
  e.er1 = { a, e.d };
  e.er2 = { e.d, b };
  e.angle = angle;
  return e;
}

void Front::queryFacesAnyOrder(const Box& box, std::vector<int>& out) const
{
  if (!Nearby.open || !Nearby.box.contains(box))
  {
    Tree.query(box, out);
    return;
  }
  auto take = [&](int g)
  {
    if (Faces[g].alive && Tree.box(Faces[g].treeHandle).overlaps(box))
      out.push_back(g);
  };
  for (int g : Nearby.faces)
    take(g);
  for (int g = Nearby.idBound; g < faceIdBound(); ++g)
    take(g);
}

Front::NearbyFaces::NearbyFaces(const Front& front, const Box& box)
  : Owner(front)
{
  assert(!Owner.Nearby.open);
  Owner.Nearby.open = true;
  Owner.Nearby.box = box;
  Owner.Nearby.faces.clear();
  Owner.Tree.query(box, Owner.Nearby.faces);
  Owner.Nearby.idBound = Owner.faceIdBound();
}

Front::NearbyFaces::~NearbyFaces()
{
  Owner.Nearby.open = false;
}

std::vector<int> Front::liveFaces() const
{
  std::vector<int> out;
  out.reserve(AliveCount);
  for (int i = 0; i < static_cast<int>(Faces.size()); ++i)
    if (Faces[i].alive)
      out.push_back(i);
  return out;
}

FrontCounts Front::counts() const
{
  FrontCounts result;
  std::unordered_set<long long> edges;
  std::unordered_set<int> nodes;
  for (int f : liveFaces())
  {
    const Face& face = Faces[f].nodes;
    for (int i = 0; i < 3; ++i)
    {
      const long long lo = std::min(face[i], face[(i + 1) % 3]);
      const long long hi = std::max(face[i], face[(i + 1) % 3]);
      edges.insert((lo << 32) | hi);
      nodes.insert(face[i]);
    }
  }
  result.edges = static_cast<int>(edges.size());
  result.edgeUses = 3 * AliveCount / 2;
  result.faces = AliveCount;
  result.nodes = static_cast<int>(nodes.size());
  return result;
}

} // namespace afm
