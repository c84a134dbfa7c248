// The advancing front: the oriented boundary triangulation of the region still to be meshed.
// Faces are stored with normals pointing out of that region. It is edge-based as in the paper:
// every front edge is seen through a FrontEdge (its left/right faces and four surrounding edges),
// built from the per-node face lists; a spatial index over the faces serves the checks.
#pragma once

#include "AabbTree.h"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

using Face = std::array<int, 3>;

struct NodePair
{
  int a;
  int b;
};

/// An edge IE = (a,b) of the front with its left face LF = (a,b,c) (holding a->b) and right face
/// RF = (b,a,d); surrounding edges EL1 = (b,c), EL2 = (c,a), ER1 = (a,d), ER2 = (d,b).
struct FrontEdge
{
  int a = -1, b = -1;
  int leftFace = -1, rightFace = -1;
  int c = -1, d = -1;
  NodePair el1{}, el2{}, er1{}, er2{};
  double angle = 0; // interior dihedral angle between LF and RF through the region, radians
};

struct FrontCounts
{
  int edges = 0;    // distinct node pairs
  int edgeUses = 0; // edges as the paper counts them: one per LF/RF pair, so an edge where the
                    // region is pinched (four faces, after splitting) counts once per domain
  int faces = 0;
  int nodes = 0;
};

class Front
{
public:
  explicit Front(const std::vector<Eigen::Vector3d>& points);

  int addFace(const Face& face);
  void removeFace(int faceId);
  bool alive(int faceId) const { return Faces[faceId].alive; }
  const Face& face(int faceId) const { return Faces[faceId].nodes; }
  int faceCount() const { return AliveCount; }
  /// Number of face ids ever issued (ids are never reused).
  int faceIdBound() const { return static_cast<int>(Faces.size()); }

  /// The live face with exactly these nodes in this cyclic order, or -1.
  int findFace(int a, int b, int c) const;
  /// Is (a,b) an edge of some live face (either direction)?
  bool hasEdge(int a, int b) const;
  const std::vector<int>& facesAt(int node) const;
  /// Number of distinct front edges meeting at the node.
  int nodeDegree(int node) const;

  /// Live faces holding the directed edge a->b.
  void facesWithDirectedEdge(int a, int b, std::vector<int>& out) const;
  /// For face f holding a->b, the face holding b->a that bounds the same part of the region
  /// (the one reached first rotating from f through the region); -1 if none. When `angle` is
  /// given and there is a partner, it receives the edge angle to it (what edge() computes).
  int partnerFace(int faceId, int a, int b, double* angle = nullptr) const;
  /// The edge view for face f's directed edge a->b with the given right face.
  FrontEdge edge(int leftFace, int a, int b, int rightFace) const;
  /// The same with the edge angle already known (from partnerFace()): saves its atan2.
  FrontEdge edge(int leftFace, int a, int b, int rightFace, double angle) const;
  /// Interior dihedral angle at a->b between face (a,b,c) and face (b,a,d), in [0, 2 pi).
  double interiorAngle(int a, int b, int c, int d) const;

  /// Live faces whose boxes overlap `box`, in the tree's order (digging ranks by it).
  void queryFaces(const Box& box, std::vector<int>& out) const { Tree.query(box, out); }
  /// The same faces in no particular order, from the open NearbyFaces when its box holds `box`:
  /// for the checks, which only answer yes or no.
  void queryFacesAnyOrder(const Box& box, std::vector<int>& out) const;

  /// While it lives, queryFacesAnyOrder() for boxes inside `box` is served from one tree query
  /// (a move's checks ask once for its new edges and once per tetrahedron, around the same few
  /// nodes). Faces removed since are skipped, faces added since are included (ids are issued in
  /// increasing order).
  class NearbyFaces
  {
  public:
    NearbyFaces(const Front& front, const Box& box);
    ~NearbyFaces();
    NearbyFaces(const NearbyFaces&) = delete;
    NearbyFaces& operator=(const NearbyFaces&) = delete;

  private:
    const Front& Owner;
  };
  Box faceBox(int faceId) const;
  std::vector<int> liveFaces() const;
  /// Counts of edges, faces and nodes of the front (O(front size); for tests and reports).
  FrontCounts counts() const;

private:
  struct Entry
  {
    Face nodes;
    int treeHandle = -1;
    bool alive = false;
  };
  void ensureNode(int node);

  const std::vector<Eigen::Vector3d>& Points;
  std::vector<Entry> Faces;
  std::vector<std::vector<int>> NodeFaces;
  AabbTree Tree;
  int AliveCount = 0;
  struct NearbyCache
  {
    bool open = false;
    Box box;
    std::vector<int> faces; // live, overlapping `box`, when it was opened
    int idBound = 0;        // faceIdBound() when it was opened
  };
  mutable NearbyCache Nearby;
};

} // namespace afm
