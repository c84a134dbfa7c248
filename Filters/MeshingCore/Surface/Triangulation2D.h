#pragma once
// A 2D triangulation with adjacency: the working data structure of the parameter-plane mesher.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

namespace afm
{

class Triangulation2D
{
public:
  /// Counter-clockwise triangle. Edge i is (v[i+1], v[i+2]), opposite v[i]; nb[i] is the
  /// triangle across it (-1 on the hull) and constrained[i] marks boundary segments.
  struct Triangle
  {
    std::array<int, 3> v{ { -1, -1, -1 } };
    std::array<int, 3> nb{ { -1, -1, -1 } };
    std::array<bool, 3> constrained{ { false, false, false } };
    bool alive = true;
  };

  /// Result of a point insertion: the new vertex and the triangles that replaced the cavity.
  struct Insertion
  {
    int vertex = -1;
    std::vector<int> removed;
    std::vector<int> created;
  };

  /// An edge of a cavity boundary, counter-clockwise around the cavity; the inserted point
  /// makes the triangle (a, b, point).
  struct CavityEdge
  {
    int a, b, outer;
    bool constrained;
  };
  using FanTest = std::function<bool(const std::vector<CavityEdge>&)>;

  static int next(int i) { return i == 2 ? 0 : i + 1; }
  static int prev(int i) { return i == 0 ? 2 : i - 1; }

  int addPoint(const Eigen::Vector2d& p);
  int addTriangle(int a, int b, int c);

  const Eigen::Vector2d& point(int vertex) const
  {
    return points_[static_cast<std::size_t>(vertex)];
  }
  void movePoint(int vertex, const Eigen::Vector2d& p)
  {
    points_[static_cast<std::size_t>(vertex)] = p;
  }
  Triangle& triangle(int t) { return triangles_[static_cast<std::size_t>(t)]; }
  const Triangle& triangle(int t) const { return triangles_[static_cast<std::size_t>(t)]; }
  int pointCount() const { return static_cast<int>(points_.size()); }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }

  /// Index of vertex in triangle t, or -1.
  int vertexIndex(int t, int vertex) const;
  /// The index j such that triangle(nb[i]).nb[j] == t.
  int mirrorEdge(int t, int i) const;
  /// Twice the signed uv area of triangle t.
  double orientation(int t) const;
  /// Sets neighbour links across edge i of t and the matching edge of n (n may be -1).
  void link(int t, int i, int n, bool constrained);

  /// True when flipping edge i of t yields two strictly counter-clockwise triangles.
  bool canFlip(int t, int i) const;
  /// Flips edge i of t (the diagonal of the quad formed with its neighbour). After the flip,
  /// t = (a, b, d) and its neighbour = (d, c, a), where a = v[i] and d is the far vertex.
  void flip(int t, int i);

  /// Walks from start towards p; returns the triangle containing p (on its closure), or -1 when
  /// the walk leaves the triangulation, would cross a constrained edge, or exceeds maxSteps.
  int locate(const Eigen::Vector2d& p, int start, int maxSteps) const;

  /// Bowyer-Watson insertion of p, seeded at the triangle `containing`. The cavity grows through
  /// unconstrained edges into triangles accepted by inCavity, then is shrunk until it is
  /// star-shaped from p (every boundary edge strictly visible), which keeps the triangulation valid
  /// whatever inCavity answers. Returns false, changing nothing, when no valid cavity exists,
  /// and when the cavity encloses a vertex (which the insertion would drop).
  /// existingVertex >= 0 connects the fan to that (not yet connected) vertex at p instead of a
  /// new one. acceptFan, when given, may veto the final cavity.
  bool insert(const Eigen::Vector2d& p,
              int containing,
              const std::function<bool(int)>& inCavity,
              Insertion& result,
              int existingVertex = -1,
              const FanTest& acceptFan = FanTest());

  /// Marks triangles dead without touching links (callers unlink themselves).
  void kill(int t) { triangle(t).alive = false; }

private:
  bool inCavity(int t) const { return cavityStamp_[static_cast<std::size_t>(t)] == stamp_; }
  bool excluded(int t) const { return excludedStamp_[static_cast<std::size_t>(t)] == stamp_; }
  void reconnectCavity(int seed, std::vector<int>& cavity);

  std::vector<Eigen::Vector2d> points_;
  std::vector<Triangle> triangles_;
  // Generation stamps mark cavity membership without clearing arrays for every insertion.
  std::vector<unsigned> cavityStamp_, excludedStamp_;
  unsigned stamp_ = 0;
};

} // namespace afm
