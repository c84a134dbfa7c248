#include "QuadraticTetJacobian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

namespace afm
{
namespace
{

using Eigen::Vector3d;
using Eigen::Vector4d;

// Each column of J (d x / d r, d x / d s, d x / d t) is linear in the barycentrics:
// column_k(lambda) = sum_m lambda_m form[k][m]. Writing the quadratic map in Bernstein form
// (control points x_i at corners, 2 x_ij - (x_i + x_j)/2 on edges), form[k][m] =
// 2 (P(m,k) - P(m,0)) for the derivative along barycentric k minus barycentric 0.
using ColumnForms = std::array<std::array<Vector3d, 4>, 3>;

// Mid-node index of edge (i,j) in VTK order, or the corner itself for i == j.
int nodeOf(int i, int j)
{
  static const int table[4][4] = { { 0, 4, 6, 7 }, { 4, 1, 5, 8 }, { 6, 5, 2, 9 }, { 7, 8, 9, 3 } };
  return table[i][j];
}

ColumnForms columnForms(const QuadraticTetNodes& x)
{
  std::array<std::array<Vector3d, 4>, 4> control; // symmetric, control[i][j] = P(i,j)
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      control[i][j] = i == j ? x[i] : Vector3d(2.0 * x[nodeOf(i, j)] - 0.5 * (x[i] + x[j]));
  ColumnForms forms;
  for (int k = 0; k < 3; ++k)
    for (int m = 0; m < 4; ++m)
      forms[k][m] = 2.0 * (control[m][k + 1] - control[m][0]);
  return forms;
}

struct IndexTables
{
  std::array<std::array<int, 4>, 20> multiIndex;
  int bin[4][4][4];        // ordered triple (i,j,k) -> coefficient index
  double inverseCount[20]; // 1 / number of ordered triples in the bin
  int cornerBin[4];
};

const IndexTables& tables()
{
  static const IndexTables t = []
  {
    IndexTables r{};
    int n = 0;
    for (int a0 = 3; a0 >= 0; --a0)
      for (int a1 = 3 - a0; a1 >= 0; --a1)
        for (int a2 = 3 - a0 - a1; a2 >= 0; --a2)
          r.multiIndex[n++] = { a0, a1, a2, 3 - a0 - a1 - a2 };
    int count[20] = {};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
        {
          std::array<int, 4> a{ 0, 0, 0, 0 };
          ++a[i];
          ++a[j];
          ++a[k];
          const int b =
            int(std::find(r.multiIndex.begin(), r.multiIndex.end(), a) - r.multiIndex.begin());
          r.bin[i][j][k] = b;
          ++count[b];
        }
    for (int b = 0; b < 20; ++b)
      r.inverseCount[b] = 1.0 / count[b];
    for (int m = 0; m < 4; ++m)
      r.cornerBin[m] = r.bin[m][m][m];
    return r;
  }();
  return t;
}

// det J = det(sum_i l_i f0[i], sum_j l_j f1[j], sum_k l_k f2[k]) = sum over ordered (i,j,k) of
// l_i l_j l_k det(f0[i], f1[j], f2[k]); the Bernstein coefficient of a multi-index is therefore the
// mean of those determinants over the ordered triples with that multi-index (the blossom).
std::array<double, 20> coefficientsOf(const ColumnForms& f)
{
  const IndexTables& t = tables();
  // The 64 determinants det(f0[i], f1[j], f2[k]) first, in loops the compiler vectorizes over
  // the 16 (j, k) (Eigen's cross and dot written out in their operations' order), then summed
  // into their bins in the order (j, k, i), as one loop did before: the same bits.
  double cx[16], cy[16], cz[16];
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k)
    {
      const Vector3d &a = f[1][j], &b = f[2][k];
      cx[4 * j + k] = a.y() * b.z() - a.z() * b.y();
      cy[4 * j + k] = a.z() * b.x() - a.x() * b.z();
      cz[4 * j + k] = a.x() * b.y() - a.y() * b.x();
    }
  double det[4][16];
  for (int i = 0; i < 4; ++i)
  {
    const double x = f[0][i].x(), y = f[0][i].y(), z = f[0][i].z();
    for (int jk = 0; jk < 16; ++jk)
      det[i][jk] = x * cx[jk] + y * cy[jk] + z * cz[jk];
  }
  std::array<double, 20> c{};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 4; ++i)
        c[t.bin[i][j][k]] += det[i][4 * j + k];
  for (int b = 0; b < 20; ++b)
    c[b] *= t.inverseCount[b];
  return c;
}

// The column forms restricted to the sub-tetrahedron with barycentric vertices v (same
// parametrization, so the coefficients still bound det J of the element).
ColumnForms restrictForms(const ColumnForms& f, const std::array<Vector4d, 4>& v)
{
  ColumnForms g;
  for (int k = 0; k < 3; ++k)
    for (int m = 0; m < 4; ++m)
      g[k][m] = v[m][0] * f[k][0] + v[m][1] * f[k][1] + v[m][2] * f[k][2] + v[m][3] * f[k][3];
  return g;
}

// Red refinement (Bey): four corner children and the octahedron cut along the (02)-(13) diagonal.
std::array<std::array<Vector4d, 4>, 8> subdivide(const std::array<Vector4d, 4>& v)
{
  auto mid = [&](int i, int j) { return Vector4d(0.5 * (v[i] + v[j])); };
  const Vector4d m01 = mid(0, 1), m02 = mid(0, 2), m03 = mid(0, 3), m12 = mid(1, 2),
                 m13 = mid(1, 3), m23 = mid(2, 3);
  return { { { v[0], m01, m02, m03 },
             { m01, v[1], m12, m13 },
             { m02, m12, v[2], m23 },
             { m03, m13, m23, v[3] },
             { m02, m13, m01, m03 },
             { m02, m13, m03, m23 },
             { m02, m13, m23, m12 },
             { m02, m13, m12, m01 } } };
}

struct SubTet
{
  double minCoefficient;
  int depth;
  std::array<Vector4d, 4> vertices;
  bool operator<(const SubTet& o) const { return minCoefficient > o.minCoefficient; } // min-heap
};

} // namespace

std::array<int, 4> bezierMultiIndex(int i)
{
  return tables().multiIndex[i];
}

double quadraticTetDetJ(const QuadraticTetNodes& nodes, double r, double s, double t)
{
  const ColumnForms f = columnForms(nodes);
  const double l[4] = { 1 - r - s - t, r, s, t };
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k)
    j.col(k) = l[0] * f[k][0] + l[1] * f[k][1] + l[2] * f[k][2] + l[3] * f[k][3];
  return j.determinant();
}

std::array<double, 20> detJBezierCoefficients(const QuadraticTetNodes& nodes)
{
  return coefficientsOf(columnForms(nodes));
}

DetJBounds detJBounds(const QuadraticTetNodes& nodes, int maxDepth, int maxSubTets)
{
  const IndexTables& t = tables();
  const ColumnForms root = columnForms(nodes);
  double scale = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    double largest = 0.0;
    for (int m = 0; m < 4; ++m)
      largest = std::max(largest, root[k][m].norm());
    scale *= largest;
  }
  DetJBounds result{ 0.0, std::numeric_limits<double>::infinity(), 1e-12 * scale, false, 0 };

  std::priority_queue<SubTet> queue;
  auto examine = [&](const std::array<Vector4d, 4>& v, int depth)
  {
    const std::array<double, 20> c = coefficientsOf(depth == 0 ? root : restrictForms(root, v));
    ++result.subTetsVisited;
    // Corner coefficients are det J at the sub-tetrahedron's vertices: exact samples.
    for (int m = 0; m < 4; ++m)
      result.upper = std::min(result.upper, c[t.cornerBin[m]]);
    queue.push({ *std::min_element(c.begin(), c.end()), depth, v });
  };
  examine(
    { Vector4d(1, 0, 0, 0), Vector4d(0, 1, 0, 0), Vector4d(0, 0, 1, 0), Vector4d(0, 0, 0, 1) }, 0);
  // Best first: the queue's smallest coefficient is a lower bound over the whole element.
  while (true)
  {
    const SubTet worst = queue.top();
    result.lower = worst.minCoefficient;
    if (result.lower > result.tolerance || result.upper <= result.tolerance)
    {
      result.certified = true;
      break;
    }
    if (worst.depth >= maxDepth || result.subTetsVisited + 8 > maxSubTets)
      break;
    queue.pop();
    for (const auto& child : subdivide(worst.vertices))
      examine(child, worst.depth + 1);
  }
  return result;
}

double minDetJLowerBound(const QuadraticTetNodes& nodes)
{
  const DetJBounds b = detJBounds(nodes);
  // An uncertified bound is reported as nonpositive: the element is not known to be valid.
  return b.certified ? b.lower : std::min(b.lower, 0.0);
}

bool isValidEverywhere(const QuadraticTetNodes& nodes)
{
  const DetJBounds b = detJBounds(nodes);
  return b.certified && b.lower > b.tolerance;
}

namespace
{
// The barycentric lattice with n intervals per edge, one array per barycentric, in the order
// (a, b, c) = (lambda_1, lambda_2, lambda_3) n ascending, lambda_0 the rest.
struct BarycentricLattice
{
  std::vector<double> l0, l1, l2, l3;
  explicit BarycentricLattice(int n)
  {
    for (int a = 0; a <= n; ++a)
      for (int b = 0; a + b <= n; ++b)
        for (int c = 0; a + b + c <= n; ++c)
        {
          l0.push_back(double(n - a - b - c) / n);
          l1.push_back(double(a) / n);
          l2.push_back(double(b) / n);
          l3.push_back(double(c) / n);
        }
  }
};

// The lattices the repair and the quality arrays use, built once.
constexpr int kCachedLattices = 16;
const BarycentricLattice& cachedLattice(int n)
{
  static const std::vector<BarycentricLattice> lattices = []
  {
    std::vector<BarycentricLattice> r;
    for (int k = 1; k <= kCachedLattices; ++k)
      r.emplace_back(k);
    return r;
  }();
  return lattices[static_cast<std::size_t>(n - 1)];
}
} // namespace

double scaledJacobian(const QuadraticTetNodes& nodes, int samplesPerEdge)
{
  const ColumnForms f = columnForms(nodes);
  const int n = std::max(1, samplesPerEdge);
  const std::unique_ptr<BarycentricLattice> uncached =
    n > kCachedLattices ? std::make_unique<BarycentricLattice>(n) : nullptr;
  const BarycentricLattice& lattice = uncached ? *uncached : cachedLattice(n);
  const std::size_t count = lattice.l0.size();
  // The value at every lattice point first, in one loop the compiler vectorizes; then their
  // minimum in lattice order. Each value is Eigen's column sum, norms, cross and dot written
  // out in the same operations' order.
  thread_local std::vector<double> values;
  values.resize(count);
  double* out = values.data();
  const double *l0 = lattice.l0.data(), *l1 = lattice.l1.data(), *l2 = lattice.l2.data(),
               *l3 = lattice.l3.data();
  double form[3][3][4]; // [column][coordinate][barycentric]
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d)
      for (int m = 0; m < 4; ++m)
        form[k][d][m] = f[k][m][d];
  auto norm = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); };
#pragma GCC ivdep
  for (std::size_t p = 0; p < count; ++p)
  {
    auto column = [&](int k, int d)
    {
      const double* w = form[k][d];
      return l0[p] * w[0] + l1[p] * w[1] + l2[p] * w[2] + l3[p] * w[3];
    };
    const double ax = column(0, 0), ay = column(0, 1), az = column(0, 2);
    const double bx = column(1, 0), by = column(1, 1), bz = column(1, 2);
    const double cx = column(2, 0), cy = column(2, 1), cz = column(2, 2);
    const double norms = norm(ax, ay, az) * norm(bx, by, bz) * norm(cx, cy, cz);
    const double value =
      (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)) / norms;
    out[p] = norms > 0 ? value : 0.0;
  }
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < count; ++p)
    worst = std::min(worst, out[p]);
  return worst * std::sqrt(2.0);
}

} // namespace afm
