#pragma once
// Target edge length h(x) in 3D, and the graded field built from the user's size settings.
#include "ParametricSurface.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace afm
{

/// Target edge length at a 3D point. (Not named SizeField: the volume core has an unrelated
/// afm::SizeField, and both libraries link into one module.)
class SizeFunction
{
public:
  virtual ~SizeFunction() = default;
  virtual double size(const Eigen::Vector3d& x) const = 0;
};

/// The same size everywhere.
class UniformSizeField : public SizeFunction
{
public:
  explicit UniformSizeField(double h)
    : h_(h)
  {
  }
  double size(const Eigen::Vector3d&) const override { return h_; }

private:
  double h_;
};

/// Another size function, no larger than `cap` anywhere (a face's or an edge's own size).
class CappedSizeFunction : public SizeFunction
{
public:
  CappedSizeFunction(const SizeFunction& base, double cap)
    : base_(base)
    , cap_(cap)
  {
  }
  double size(const Eigen::Vector3d& x) const override
  {
    const double h = base_.size(x);
    return h < cap_ ? h : cap_;
  }

private:
  const SizeFunction& base_;
  double cap_;
};

/// The smaller of two size functions, the second no smaller than `floor` (a size field given
/// as data, which must not ask for less than the smallest size allowed).
class MinimumSizeFunction : public SizeFunction
{
public:
  MinimumSizeFunction(const SizeFunction& first, const SizeFunction& second, double floor)
    : first_(first)
    , second_(second)
    , floor_(floor)
  {
  }
  double size(const Eigen::Vector3d& x) const override
  {
    const double a = first_.size(x), b = second_.size(x);
    return b < a ? (b > floor_ ? b : floor_ < a ? floor_ : a) : a;
  }

private:
  const SizeFunction& first_;
  const SizeFunction& second_;
  double floor_;
};

/// The surface growth rate every layer defaults to (the B-Rep Surface Mesh's GrowthRate too).
constexpr double defaultSurfaceGrowthRate = 1.3;

/// The user's size settings (the filter's properties).
struct SizeParameters
{
  double elementSize = 1.0;     ///< largest edge length
  double minElementSize = 0.0;  ///< smallest edge length curvature may ask for
  double curvatureElements = 0; ///< elements per 2*pi radians of curvature; 0 = off
  double growthRate =
    defaultSurfaceGrowthRate; ///< largest ratio of neighbouring sizes (clamped to >= 1.01)
};

/// h(x) = clamp(min(elementSize, min_i h_i + (growthRate - 1) |x - x_i|), minElementSize),
/// where the sources (x_i, h_i) come from curvature samples (h_i = 2 pi rho_i / N) or local sizes.
/// The slope (growthRate - 1) makes the sizes of neighbouring elements differ by at most about
/// growthRate. Queries search bounding-box trees of the sources, best first, skipping every
/// subtree whose smallest h plus slope times its distance cannot beat the best found: sources
/// that cluster (tens of thousands along narrow faces) cost a few boxes, not a scan of them all.
class GradedSizeField : public SizeFunction
{
public:
  explicit GradedSizeField(const SizeParameters& parameters);

  /// A local size request at x (clamped to [max(minElementSize, source floor), elementSize]).
  void addSizeSource(const Eigen::Vector3d& x, double h);
  /// The smallest size the sources added from now on may ask for (never below minElementSize):
  /// a model's parts may have floors of their own above the smallest.
  void setSourceFloor(double floor) { sourceFloor_ = floor; }
  /// The curvature size at x for absolute curvature kappa (no-op when curvature is off or kappa=0).
  void addCurvatureSample(const Eigen::Vector3d& x, double kappa);
  /// Samples the surface curvature on an n x n grid of the parameter rectangle, and more densely
  /// along a direction whose 3D length spans many curvature sizes (at most 40000 samples).
  void addSurfaceCurvature(const ParametricSurface& surface,
                           double u0,
                           double u1,
                           double v0,
                           double v1,
                           int samplesPerDirection = 24);
  /// Samples the curvature of a 3D curve at n points (finite differences of curve(t)).
  void addCurveCurvature(const std::function<Eigen::Vector3d(double)>& curve,
                         double t0,
                         double t1,
                         int samples = 32);

  double size(const Eigen::Vector3d& x) const override;
  std::size_t sourceCount() const { return sources_.size(); }

private:
  struct Source
  {
    Eigen::Vector3d x;
    double h;
  };
  struct Node
  {
    Eigen::AlignedBox3d box;
    double minH;
    int left, right; // children, -1 for a leaf
    int begin, end;  // a leaf's range of order_
  };
  // A tree over the sources [begin, end), which arrived one after the other.
  struct Block
  {
    int begin, end;
    std::vector<Node> nodes; // nodes[0] is the root
  };
  // Indexes the unindexed tail as a block, then merges the last blocks while the one before is
  // no larger than twice the last (a binary counter: O(log n) blocks, each source rebuilt
  // O(log n) times), so that no query scans more than a short tail.
  void indexTail();
  int build(std::vector<Node>& nodes, int begin, int end);
  void searchBlock(const Block& block, const Eigen::Vector3d& x, double& best) const;

  SizeParameters parameters_;
  double slope_;
  double sourceFloor_ = 0;
  std::vector<Source> sources_;
  std::vector<int> order_; // source indices, grouped by leaf within each block's range
  std::vector<Block> blocks_;
  std::size_t indexed_ = 0; // sources_[0, indexed_) are in blocks, the rest are scanned
};

} // namespace afm
