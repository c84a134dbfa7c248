#include "RandomSurfaces.h"

#include "Predicates.h"
#include "SyntheticSurfaces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace afm::testing
{

double Random::uniform()
{
  return static_cast<double>(Engine() >> 11) * 0x1.0p-53;
}

double Random::logUniform(double lo, double hi)
{
  return lo * std::pow(hi / lo, uniform());
}

int Random::integer(int lo, int hi)
{
  return lo + static_cast<int>(Engine() % static_cast<std::uint64_t>(hi - lo + 1));
}

double Random::normal()
{
  const double u = 1.0 - uniform(); // (0, 1]
  const double v = uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * M_PI * v);
}

Eigen::Vector3d Random::unitVector()
{
  const double z = uniform(-1, 1), angle = uniform(0, 2 * M_PI);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return { r * std::cos(angle), r * std::sin(angle), z };
}

Eigen::Vector3d Random::inBall()
{
  return unitVector() * std::cbrt(uniform());
}

void appendShells(SurfaceTriangulation& to, const SurfaceTriangulation& from, bool flip)
{
  const int offset = static_cast<int>(to.points.size());
  to.points.insert(to.points.end(), from.points.begin(), from.points.end());
  for (const auto& t : from.triangles)
    to.triangles.push_back(flip
                             ? std::array<int, 3>{ t[0] + offset, t[2] + offset, t[1] + offset }
                             : std::array<int, 3>{ t[0] + offset, t[1] + offset, t[2] + offset });
}

SurfaceTriangulation convexHull(const std::vector<Eigen::Vector3d>& P)
{
  const int n = static_cast<int>(P.size());
  // A first tetrahedron of four points not in a plane.
  int i1 = -1, i2 = -1, i3 = -1;
  for (int i = 1; i < n && i1 < 0; ++i)
    if (P[i] != P[0])
      i1 = i;
  for (int i = 1; i < n && i1 >= 0 && i2 < 0; ++i)
    for (int axis = 0; axis < 3; ++axis)
      if (i2 < 0 && orient2dProjected(P[0], P[i1], P[i], axis) != 0)
        i2 = i;
  for (int i = 1; i < n && i2 >= 0 && i3 < 0; ++i)
    if (orient3d(P[0], P[i1], P[i2], P[i]) != 0)
      i3 = i;
  if (i3 < 0)
    throw std::runtime_error("convexHull: the points are coplanar");
  int v[4] = { 0, i1, i2, i3 };
  if (orient3d(P[v[0]], P[v[1]], P[v[2]], P[v[3]]) < 0)
    std::swap(v[1], v[2]);
  // Faces of a positive tetrahedron seen from outside.
  std::vector<std::array<int, 3>> faces = {
    { v[1], v[2], v[3] }, { v[0], v[3], v[2] }, { v[0], v[1], v[3] }, { v[0], v[2], v[1] }
  };
  std::vector<char> alive(4, 1);
  for (int p = 0; p < n; ++p)
  {
    if (p == v[0] || p == v[1] || p == v[2] || p == v[3])
      continue;
    std::set<std::pair<int, int>> visibleEdges;
    std::vector<int> visible;
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (alive[f] && orient3d(P[faces[f][0]], P[faces[f][1]], P[faces[f][2]], P[p]) > 0)
      {
        visible.push_back(static_cast<int>(f));
        for (int k = 0; k < 3; ++k)
          visibleEdges.insert({ faces[f][k], faces[f][(k + 1) % 3] });
      }
    if (visible.empty())
      continue; // inside (or on) the hull
    for (int f : visible)
      alive[f] = 0;
    for (const auto& [a, b] : visibleEdges)
      if (!visibleEdges.count({ b, a })) // a horizon edge
      {
        faces.push_back({ a, b, p });
        alive.push_back(1);
      }
  }
  SurfaceTriangulation hull;
  std::map<int, int> index;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (!alive[f])
      continue;
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k)
    {
      auto it = index.find(faces[f][k]);
      if (it == index.end())
      {
        it = index.emplace(faces[f][k], static_cast<int>(hull.points.size())).first;
        hull.points.push_back(P[faces[f][k]]);
      }
      t[k] = it->second;
    }
    hull.triangles.push_back(t);
  }
  return hull;
}

SurfaceTriangulation gridBox(const std::vector<double>& xs,
                             const std::vector<double>& ys,
                             const std::vector<double>& zs,
                             Random* random)
{
  SurfaceTriangulation s;
  const std::vector<double>* coordinates[3] = { &xs, &ys, &zs };
  std::map<std::array<int, 3>, int> ids;
  auto node = [&](const std::array<int, 3>& g)
  {
    auto it = ids.find(g);
    if (it != ids.end())
      return it->second;
    s.points.push_back(
      Eigen::Vector3d((*coordinates[0])[g[0]], (*coordinates[1])[g[1]], (*coordinates[2])[g[2]]));
    return ids[g] = static_cast<int>(s.points.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    // In-plane axes b, c with (e_b x e_c) = e_axis.
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const int nb = static_cast<int>(coordinates[b]->size()) - 1;
    const int nc = static_cast<int>(coordinates[c]->size()) - 1;
    for (int side = 0; side < 2; ++side)
    {
      const int level = side == 0 ? 0 : static_cast<int>(coordinates[axis]->size()) - 1;
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < nc; ++j)
        {
          auto at = [&](int di, int dj)
          {
            std::array<int, 3> g{};
            g[axis] = level;
            g[b] = i + di;
            g[c] = j + dj;
            return node(g);
          };
          const int q00 = at(0, 0), q10 = at(1, 0), q11 = at(1, 1), q01 = at(0, 1);
          std::array<int, 3> t1, t2;
          if (random && random->chance(0.5))
          {
            t1 = { q00, q10, q01 };
            t2 = { q10, q11, q01 };
          }
          else
          {
            t1 = { q00, q10, q11 };
            t2 = { q00, q11, q01 };
          }
          if (side == 0) // normal along -axis
          {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          s.triangles.push_back(t1);
          s.triangles.push_back(t2);
        }
    }
  }
  return s;
}

SurfaceTriangulation locallyRefinedSphere(int baseLevel,
                                          const Eigen::Vector3d& focus,
                                          int levels,
                                          double radius0,
                                          int maxTriangles)
{
  SurfaceTriangulation s = icosphere(baseLevel);
  for (int level = 0; level < levels; ++level)
  {
    const double radius = radius0 / std::pow(2.0, level);
    auto key = [](int u, int v) { return std::make_pair(std::min(u, v), std::max(u, v)); };
    std::set<std::pair<int, int>> split;
    for (const auto& t : s.triangles)
    {
      const Eigen::Vector3d centre = (s.points[t[0]] + s.points[t[1]] + s.points[t[2]]) / 3.0;
      if ((centre.normalized() - focus).norm() < radius)
        for (int k = 0; k < 3; ++k)
          split.insert(key(t[k], t[(k + 1) % 3]));
    }
    // Closure: a triangle with two split edges is split red (all three).
    for (bool changed = true; changed;)
    {
      changed = false;
      for (const auto& t : s.triangles)
      {
        int count = 0;
        for (int k = 0; k < 3; ++k)
          count += static_cast<int>(split.count(key(t[k], t[(k + 1) % 3])));
        if (count == 2)
        {
          for (int k = 0; k < 3; ++k)
            split.insert(key(t[k], t[(k + 1) % 3]));
          changed = true;
        }
      }
    }
    SurfaceTriangulation next;
    next.points = s.points;
    std::map<std::pair<int, int>, int> mid;
    for (const auto& e : split)
    {
      next.points.push_back((s.points[e.first] + s.points[e.second]).normalized());
      mid[e] = static_cast<int>(next.points.size()) - 1;
    }
    for (const auto& t : s.triangles)
    {
      int m[3], count = 0;
      for (int k = 0; k < 3; ++k)
      {
        auto it = mid.find(key(t[k], t[(k + 1) % 3]));
        m[k] = it == mid.end() ? -1 : it->second;
        count += m[k] >= 0;
      }
      if (count == 0)
        next.triangles.push_back(t);
      else if (count == 3)
      {
        next.triangles.push_back({ t[0], m[0], m[2] });
        next.triangles.push_back({ t[1], m[1], m[0] });
        next.triangles.push_back({ t[2], m[2], m[1] });
        next.triangles.push_back({ m[0], m[1], m[2] });
      }
      else // green: the split edge k = (t[k], t[k+1]), joined to the opposite node
        for (int k = 0; k < 3; ++k)
          if (m[k] >= 0)
          {
            next.triangles.push_back({ t[k], m[k], t[(k + 2) % 3] });
            next.triangles.push_back({ m[k], t[(k + 1) % 3], t[(k + 2) % 3] });
          }
    }
    if (static_cast<int>(next.triangles.size()) > maxTriangles)
      break;
    s = std::move(next);
  }
  // Only the points the triangles use (every input point of a case is used).
  std::vector<int> index(s.points.size(), -1);
  SurfaceTriangulation compact;
  for (auto t : s.triangles)
  {
    for (int& n : t)
    {
      if (index[n] < 0)
      {
        index[n] = static_cast<int>(compact.points.size());
        compact.points.push_back(s.points[n]);
      }
      n = index[n];
    }
    compact.triangles.push_back(t);
  }
  return compact;
}

namespace
{
std::string fixed(double x)
{
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// Smallest distance from the centre to the face planes of a unit icosphere: a ball of this
// radius (times the smallest radial factor) is inside any radial perturbation of it.
double icosphereInradius(const SurfaceTriangulation& unit)
{
  double r = 1;
  for (const auto& t : unit.triangles)
  {
    const Eigen::Vector3d n = (unit.points[t[1]] - unit.points[t[0]])
                                .cross(unit.points[t[2]] - unit.points[t[0]])
                                .normalized();
    r = std::min(r, std::abs(n.dot(unit.points[t[0]])));
  }
  return r;
}

// Moves every node of a unit sphere along its ray to radius(direction). Any positive radii keep
// a star-shaped, non-self-intersecting surface: each triangle stays in its own cone.
template<class RadiusFunction>
SurfaceTriangulation radial(SurfaceTriangulation s, RadiusFunction radius)
{
  for (auto& p : s.points)
    p = radius(p.normalized()) * p.normalized();
  return s;
}

void transform(SurfaceTriangulation& s, const Eigen::Matrix3d& A, const Eigen::Vector3d& b)
{
  for (auto& p : s.points)
    p = A * p + b;
}

Eigen::Matrix3d randomRotation(Random& random)
{
  Eigen::Quaterniond q(random.normal(), random.normal(), random.normal(), random.normal());
  q.normalize();
  return q.toRotationMatrix();
}

// Half of the cases are placed at random: rotation, scale 1e-3..1e3, offset of up to ten sizes;
// `stretch` also scales the axes differently (up to 1:4), a linear map that keeps validity.
void randomPlacement(RandomCase& c, Random& random, bool stretch, std::ostringstream& what)
{
  if (random.chance(0.5))
    return;
  Eigen::Matrix3d A = randomRotation(random);
  if (stretch)
    A = A * Eigen::Vector3d(random.uniform(0.5, 2), random.uniform(0.5, 2), random.uniform(0.5, 2))
              .asDiagonal();
  const double scale = random.logUniform(1e-3, 1e3);
  const Eigen::Vector3d offset =
    scale *
    Eigen::Vector3d(random.uniform(-10, 10), random.uniform(-10, 10), random.uniform(-10, 10));
  transform(c.surface, scale * A, offset);
  transform(c.reference, scale * A, offset);
  what << ", placed (scale " << fixed(scale) << (stretch ? ", stretched" : "") << ")";
}

std::vector<double> linspace(double a, double b, int cells)
{
  std::vector<double> x(cells + 1);
  for (int i = 0; i <= cells; ++i)
    x[i] = a + (b - a) * i / cells;
  x[cells] = b;
  return x;
}

// Cells growing geometrically so that the largest is `ratio` times the smallest; the fine end
// is at a, at b, or (both) at both ends.
std::vector<double> graded(double a, double b, int cells, double ratio, int fineEnd)
{
  std::vector<double> widths(cells);
  const double q = cells > 1 ? std::pow(ratio, 1.0 / (cells - 1)) : 1.0;
  for (int i = 0; i < cells; ++i)
    widths[i] = std::pow(q, i);
  if (fineEnd == 1)
    std::reverse(widths.begin(), widths.end());
  if (fineEnd == 2) // fine at both ends, coarse in the middle
    for (int i = 0; i < cells; ++i)
      widths[i] = std::pow(ratio, 1.0 - std::abs(2.0 * i / std::max(1, cells - 1) - 1.0));
  double total = 0;
  for (double w : widths)
    total += w;
  std::vector<double> x{ a };
  for (int i = 0; i < cells; ++i)
    x.push_back(x.back() + (b - a) * widths[i] / total);
  x.back() = b;
  return x;
}

// `shell` is oriented outward (normals away from its inside). The reference gives cavities into
// the cavity; the input gives the shell reversed from that when `wrongWay`.
void addShell(RandomCase& c, const SurfaceTriangulation& shell, bool cavity, bool wrongWay)
{
  appendShells(c.reference, shell, cavity);
  appendShells(c.surface, shell, cavity != wrongWay);
}

// ---- families ----

RandomCase perturbedIcosphere(Random& random, int index)
{
  RandomCase c;
  std::ostringstream what;
  const int level = 1 + index % 3; // 80, 320, 1280 triangles
  const SurfaceTriangulation unit = icosphere(level);
  SurfaceTriangulation s;
  if (index % 2 == 0)
  {
    const double a = random.uniform(0, 0.4);
    s = radial(unit, [&](const Eigen::Vector3d&) { return 1 + a * random.uniform(-1, 1); });
    what << "icosphere level " << level << ", radial noise " << fixed(a) << " per node";
  }
  else
  {
    // Smooth bumps: a sum of a few waves along random directions.
    struct Wave
    {
      Eigen::Vector3d direction;
      double frequency, phase, amplitude;
    };
    std::vector<Wave> waves(random.integer(1, 4));
    double total = random.uniform(0.1, 0.6);
    for (auto& w : waves)
      w = { random.unitVector(),
            random.uniform(1, 6),
            random.uniform(0, 2 * M_PI),
            total / static_cast<double>(waves.size()) };
    s = radial(unit,
               [&](const Eigen::Vector3d& d)
               {
                 double r = 1;
                 for (const auto& w : waves)
                   r += w.amplitude * std::sin(w.frequency * w.direction.dot(d) + w.phase);
                 return r;
               });
    what << "icosphere level " << level << ", " << waves.size()
         << " smooth bumps of total amplitude " << fixed(total);
  }
  addShell(c, s, false, false);
  randomPlacement(c, random, true, what);
  c.description = what.str();
  return c;
}

RandomCase perturbedTorus(Random& random, int)
{
  RandomCase c;
  std::ostringstream what;
  const double R = random.uniform(1, 3), r = R * random.uniform(0.15, 0.6);
  int nu = random.integer(8, 40), nv = random.integer(6, 20);
  while (2 * nu * nv > 1600)
    nu = std::max(8, nu - 4), nv = std::max(6, nv - 2);
  const double a = random.uniform(0, 0.25);
  const int twist = random.integer(0, 2); // the tube turns by `twist` cells once around
  SurfaceTriangulation s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * M_PI * i / nu;
      const double v = 2 * M_PI * (j + twist * static_cast<double>(i) / nu) / nv;
      const double rr = r * (1 + a * random.uniform(-1, 1));
      s.points.push_back(Eigen::Vector3d((R + rr * std::cos(v)) * std::cos(u),
                                         (R + rr * std::cos(v)) * std::sin(u),
                                         rr * std::sin(v)));
    }
  // Node j of ring i; ring nu is ring 0, whose node j + twist is where node j of ring nu-1 goes.
  auto id = [&](int i, int j)
  {
    if (i == nu)
      i = 0, j += twist;
    return i * nv + ((j % nv) + nv) % nv;
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      s.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  what << "torus R " << fixed(R) << " r " << fixed(r) << ", " << nu << "x" << nv
       << ", tube radius noise " << fixed(a) << ", twist " << fixed(twist);
  addShell(c, s, false, false);
  randomPlacement(c, random, true, what);
  c.description = what.str();
  return c;
}

std::vector<Eigen::Vector3d> randomPoints(Random& random, int kind, int n, std::ostringstream& what)
{
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d axes(1, random.logUniform(0.1, 1), random.logUniform(0.1, 1));
  for (int i = 0; i < n; ++i)
    switch (kind)
    {
      case 0:
        points.push_back(random.inBall());
        break;
      case 1:
        points.push_back(random.unitVector());
        break;
      case 2:
        points.push_back(random.unitVector().cwiseProduct(axes));
        break;
      case 3:
        points.push_back(
          Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)));
        break;
      case 4:
        points.push_back(
          Eigen::Vector3d(random.normal(), random.normal(), random.normal()).cwiseProduct(axes));
        break;
      default: // two small clusters far apart: big and small hull triangles
        points.push_back(0.1 * random.inBall() + Eigen::Vector3d(i % 2 ? 2.0 : 0.0, 0, 0));
        break;
    }
  const char* names[] = { "ball", "sphere", "ellipsoid", "cube", "gaussian", "two clusters" };
  what << "convex hull of " << n << " points in a " << names[kind];
  return points;
}

RandomCase convexPolyhedron(Random& random, int index)
{
  RandomCase c;
  std::ostringstream what;
  const int kind = index % 6;
  const int n = random.integer(8, 400);
  const SurfaceTriangulation hull = convexHull(randomPoints(random, kind, n, what));
  what << " (" << hull.points.size() << " on the hull)";
  addShell(c, hull, false, false);
  randomPlacement(c, random, true, what);
  c.description = what.str();
  return c;
}

// A shape of random kind inside the ball of radius `bound` around `centre`, and the radius of a
// ball around `centre` that it contains (for islands inside cavities).
struct Blob
{
  SurfaceTriangulation surface;
  double innerRadius;
  std::string kind;
};

Blob randomBlob(Random& random, const Eigen::Vector3d& centre, double bound)
{
  Blob b;
  const int kind = random.integer(0, 3);
  if (kind <= 1) // perturbed icosphere
  {
    const int level = random.integer(1, 2);
    const SurfaceTriangulation unit = icosphere(level);
    const double a = random.uniform(0, 0.15);
    const double radius = bound / (1 + a);
    b.surface = radial(
      unit, [&](const Eigen::Vector3d&) { return radius * (1 + a * random.uniform(-1, 1)); });
    b.innerRadius = radius * (1 - a) * icosphereInradius(unit);
    b.kind = "icosphere " + std::to_string(level);
  }
  else if (kind == 2) // convex hull
  {
    std::vector<Eigen::Vector3d> points;
    const int n = random.integer(12, 80);
    for (int i = 0; i < n; ++i)
      points.push_back(bound * random.unitVector());
    b.surface = convexHull(points);
    b.innerRadius = 0;
    b.kind = "hull";
  }
  else // torus: tube radius + centre-line radius = bound
  {
    const double r = bound * random.uniform(0.2, 0.4);
    b.surface = torus(bound - r, r, random.integer(10, 20), random.integer(6, 10));
    transform(b.surface, randomRotation(random), Eigen::Vector3d::Zero());
    b.innerRadius = 0;
    b.kind = "torus";
  }
  transform(b.surface, Eigen::Matrix3d::Identity(), centre);
  return b;
}

RandomCase nestedShells(Random& random, int index)
{
  RandomCase c;
  std::ostringstream what;
  const int level = index % 4 == 3 ? 3 : 2;
  const SurfaceTriangulation unit = icosphere(level);
  const double a = random.uniform(0, 0.08);
  const SurfaceTriangulation outer =
    radial(unit, [&](const Eigen::Vector3d&) { return 1 + a * random.uniform(-1, 1); });
  const double safe = (1 - a) * icosphereInradius(unit); // a ball inside the outer shell
  const bool inward = random.chance(0.1);                // the whole input reversed
  addShell(c, outer, false, inward);
  what << "icosphere level " << level << " (noise " << fixed(a) << ")";
  const int cavities = 1 + index % 2;
  struct Placed
  {
    Eigen::Vector3d centre;
    double bound;
  };
  std::vector<Placed> placed;
  for (int k = 0; k < cavities; ++k)
  {
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      const double bound = random.uniform(0.1, cavities == 1 ? 0.6 : 0.4) * safe;
      const double margin = random.logUniform(0.01, 0.2) * safe;
      const double room = safe - bound - margin;
      if (room <= 0)
        continue;
      const Eigen::Vector3d centre = room * random.inBall();
      bool clear = true;
      for (const auto& p : placed)
        clear = clear && (p.centre - centre).norm() > p.bound + bound + margin;
      if (!clear)
        continue;
      placed.push_back({ centre, bound });
      const Blob blob = randomBlob(random, centre, bound);
      const bool wrongWay = random.chance(0.2);
      addShell(c, blob.surface, /*cavity=*/true, wrongWay != inward);
      what << ", cavity " << blob.kind << " of size " << fixed(bound)
           << (wrongWay ? " given outward" : "");
      // An island: a solid sphere inside the cavity.
      if (blob.innerRadius > 0 && random.chance(0.3))
      {
        const double islandRadius = blob.innerRadius * random.uniform(0.3, 0.8);
        const double slack = blob.innerRadius - islandRadius;
        const SurfaceTriangulation island =
          icosphere(1, islandRadius, centre + 0.9 * slack * random.inBall());
        addShell(c, island, /*cavity=*/false, random.chance(0.2) != inward);
        what << " with an island";
      }
      break;
    }
  }
  if (random.chance(0.2)) // a second, separate solid
  {
    const SurfaceTriangulation other =
      icosphere(1, random.uniform(0.2, 0.5), Eigen::Vector3d(random.uniform(1.6, 3), 0, 0));
    addShell(c, other, false, inward);
    what << ", and a separate sphere";
  }
  if (inward)
    what << "; all shells reversed";
  randomPlacement(c, random, false, what);
  c.description = what.str();
  return c;
}

RandomCase unevenSizes(Random& random, int index)
{
  RandomCase c;
  std::ostringstream what;
  const int variant = index % 4;
  if (variant <= 1)
  {
    const int base = random.integer(1, 2), levels = random.integer(4, 6);
    const double radius0 = random.uniform(0.3, 0.8);
    const SurfaceTriangulation s =
      locallyRefinedSphere(base, random.unitVector(), levels, radius0, 3000);
    addShell(c, s, false, false);
    what << "icosphere " << base << " refined " << levels << " times around a point (cap "
         << fixed(radius0) << "), " << s.triangles.size() << " triangles";
  }
  else if (variant == 2)
  {
    std::vector<double> axes[3];
    const double ratio = random.chance(0.5) ? 50 : random.logUniform(5, 50);
    const int gradedAxes = random.integer(1, 3);
    for (int k = 0; k < 3; ++k)
    {
      const double length = random.uniform(0.5, 2);
      const int cells = random.integer(3, 10);
      axes[k] = k < gradedAxes ? graded(0, length, cells, ratio, random.integer(0, 2))
                               : linspace(0, length, cells);
    }
    const SurfaceTriangulation s = gridBox(axes[0], axes[1], axes[2], &random);
    addShell(c, s, false, false);
    what << "box graded 1:" << fixed(ratio) << " along " << gradedAxes << " axes, "
         << s.triangles.size() << " triangles";
  }
  else
  {
    // Edges of about 0.6 outside, 0.3 x radius on the cavity: 1:30 to 1:100.
    const SurfaceTriangulation outer = icosphere(1);
    const double radius = random.uniform(0.02, 0.07);
    const double room = icosphereInradius(outer) - radius - 0.05;
    const SurfaceTriangulation cavity = icosphere(2, radius, room * random.inBall());
    addShell(c, outer, false, false);
    addShell(c, cavity, true, false);
    what << "coarse icosphere 1 with a fine icosphere 2 cavity of radius " << fixed(radius);
  }
  randomPlacement(c, random, false, what);
  c.description = what.str();
  return c;
}

RandomCase nearDegenerate(Random& random, int index)
{
  RandomCase c;
  std::ostringstream what;
  bool place = true;
  switch (index % 9)
  {
    case 0:
    case 1: // flat box
    {
      const double aspect = index % 9 == 1 ? 1000 : random.logUniform(10, 1000);
      const double width = random.uniform(0.3, 1);
      const int nx = random.integer(1, 12), ny = random.integer(1, 12);
      const SurfaceTriangulation s =
        gridBox(linspace(0, 1, nx), linspace(0, width, ny), { 0.0, 1.0 / aspect }, &random);
      addShell(c, s, false, false);
      what << "flat box 1 x " << fixed(width) << " x 1/" << fixed(aspect) << ", " << nx << "x" << ny
           << " cells";
      break;
    }
    case 2: // flat convex hull
    {
      const double aspect = random.logUniform(100, 1000);
      std::vector<Eigen::Vector3d> points;
      const int n = random.integer(10, 200);
      for (int i = 0; i < n; ++i)
        points.push_back(random.unitVector().cwiseProduct(Eigen::Vector3d(1, 1, 1 / aspect)));
      const SurfaceTriangulation hull = convexHull(points);
      addShell(c, hull, false, false);
      what << "convex hull of " << n << " points on a 1:" << fixed(aspect) << " ellipsoid ("
           << hull.points.size() << " on the hull)";
      break;
    }
    case 3: // slightly non-planar quads: face nodes moved off their face plane
    {
      const int n = random.integer(2, 6);
      const double epsilon = std::pow(10.0, -random.integer(6, 12));
      SurfaceTriangulation s =
        gridBox(linspace(0, 1, n), linspace(0, 1, n), linspace(0, 1, n), &random);
      for (auto& p : s.points)
      {
        int onFace = -1, boundaryCoordinates = 0;
        for (int k = 0; k < 3; ++k)
          if (p[k] == 0 || p[k] == 1)
          {
            onFace = k;
            ++boundaryCoordinates;
          }
        if (boundaryCoordinates == 1)
          p[onFace] += epsilon * random.uniform(-1, 1);
      }
      addShell(c, s, false, false);
      what << "cube " << n << "x" << n << " with face nodes moved off the plane by up to "
           << epsilon;
      break;
    }
    case 4: // every point perturbed by 1e-9 relative
    {
      const int shape = random.integer(0, 3);
      SurfaceTriangulation s = shape == 0   ? subdividedCube(random.integer(2, 6))
                               : shape == 1 ? icosphere(2)
                               : shape == 2 ? torus(2, 0.7, 24, 12)
                                            : boxWithHoles(1);
      const char* names[] = { "subdivided cube", "icosphere 2", "torus", "box with a hole" };
      Eigen::Vector3d lo = s.points[0], hi = s.points[0];
      for (const auto& p : s.points)
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const double size = (hi - lo).norm();
      for (auto& p : s.points)
        p += 1e-9 * size * random.uniform() * random.unitVector();
      addShell(c, s, false, false);
      what << names[shape] << " with every point perturbed by up to 1e-9 relative";
      break;
    }
    case 5: // two separate boxes nearly touching face to face
    {
      const double gap = random.logUniform(1e-9, 1e-4);
      const int n1 = random.integer(1, 5), n2 = random.integer(1, 5);
      const double dy = random.uniform(-0.5, 0.5), dz = random.uniform(-0.5, 0.5);
      addShell(c,
               gridBox(linspace(0, 1, n1), linspace(0, 1, n1), linspace(0, 1, n1), &random),
               false,
               false);
      addShell(c,
               gridBox(linspace(1 + gap, 2 + gap, n2),
                       linspace(dy, 1 + dy, n2),
                       linspace(dz, 1 + dz, n2),
                       &random),
               false,
               false);
      what << "two boxes " << n1 << "^3 and " << n2 << "^3 cells " << gap << " apart";
      break;
    }
    case 6: // a cavity nearly touching the outer shell
    {
      const double gap = random.logUniform(1e-9, 1e-4);
      if (random.chance(0.5))
      {
        const int n1 = random.integer(1, 5), n2 = random.integer(1, 4);
        const double size = random.uniform(0.2, 0.6);
        const double y0 = random.uniform(0.05, 0.9 - size), z0 = random.uniform(0.05, 0.9 - size);
        addShell(c,
                 gridBox(linspace(0, 1, n1), linspace(0, 1, n1), linspace(0, 1, n1), &random),
                 false,
                 false);
        addShell(c,
                 gridBox(linspace(gap, gap + size, n2),
                         linspace(y0, y0 + size, n2),
                         linspace(z0, z0 + size, n2),
                         &random),
                 true,
                 false);
        what << "cube " << n1 << "^3 with a box cavity " << gap << " from its wall";
      }
      else
      {
        const SurfaceTriangulation outer = icosphere(2);
        const double inradius = icosphereInradius(outer);
        const double radius = random.uniform(0.1, 0.5);
        const Eigen::Vector3d centre = (inradius * (1 - gap) - radius) * random.unitVector();
        addShell(c, outer, false, false);
        addShell(c, icosphere(random.integer(1, 2), radius, centre), true, false);
        what << "icosphere 2 with a sphere cavity within " << gap << " relative of its wall";
      }
      break;
    }
    case 7: // cap triangles: face nodes moved next to the far edge of one of their triangles
    {
      const int n = random.integer(3, 7);
      SurfaceTriangulation s = gridBox(linspace(0, 1, n), linspace(0, 1, n), linspace(0, 1, n));
      std::vector<std::vector<int>> neighbours(s.points.size());
      std::vector<std::vector<int>> trianglesAt(s.points.size());
      for (std::size_t t = 0; t < s.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
        {
          trianglesAt[s.triangles[t][k]].push_back(static_cast<int>(t));
          neighbours[s.triangles[t][k]].push_back(s.triangles[t][(k + 1) % 3]);
        }
      std::vector<char> blocked(s.points.size(), 0);
      const double t = random.logUniform(1e-9, 1e-3);
      int moved = 0;
      for (std::size_t p = 0; p < s.points.size(); ++p)
      {
        int boundaryCoordinates = 0;
        for (int k = 0; k < 3; ++k)
          boundaryCoordinates += s.points[p][k] == 0 || s.points[p][k] == 1;
        if (boundaryCoordinates != 1 || blocked[p] || !random.chance(0.3))
          continue;
        // Inside the convex hexagon of its neighbours, next to the edge opposite to it.
        const auto& tri =
          s.triangles[trianglesAt[p]
                                 [random.integer(0, static_cast<int>(trianglesAt[p].size()) - 1)]];
        int a = -1, b = -1;
        for (int k = 0; k < 3; ++k)
          if (tri[k] == static_cast<int>(p))
            a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
        const Eigen::Vector3d m = 0.5 * (s.points[a] + s.points[b]);
        s.points[p] = m + t * (s.points[p] - m);
        ++moved;
        blocked[p] = 1;
        for (int q : neighbours[p])
        {
          blocked[q] = 1;
          for (int r : neighbours[q])
            blocked[r] = 1;
        }
      }
      addShell(c, s, false, false);
      what << "cube " << n << "x" << n << " with " << moved << " cap triangles of relative height "
           << t;
      break;
    }
    default: // prism with a nearly zero twist: side quads slightly non-planar, split reflex
    {
      const double twist = random.logUniform(1e-9, 1);
      const int sides = random.integer(3, 8);
      addShell(c, twistedPrism(twist, 1.0, Eigen::Vector3d::Zero(), sides), false, false);
      what << sides << "-sided prism twisted by " << twist << " degrees";
      place = random.chance(0.5);
      break;
    }
  }
  if (place)
    randomPlacement(c, random, false, what);
  c.description = what.str();
  return c;
}
} // namespace

const std::vector<RandomFamily>& randomFamilies()
{
  static const std::vector<RandomFamily> families = {
    { "icosphere", 90 }, { "torus", 70 },  { "convex", 90 },
    { "nested", 80 },    { "uneven", 80 }, { "degenerate", 90 },
  };
  return families;
}

RandomCase randomCase(const std::string& family, int index, std::uint64_t seed)
{
  std::uint64_t h = seed;
  for (char ch : family)
    h = h * 1099511628211ULL + static_cast<unsigned char>(ch);
  Random random(h ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(index + 1)));
  RandomCase c;
  if (family == "icosphere")
    c = perturbedIcosphere(random, index);
  else if (family == "torus")
    c = perturbedTorus(random, index);
  else if (family == "convex")
    c = convexPolyhedron(random, index);
  else if (family == "nested")
    c = nestedShells(random, index);
  else if (family == "uneven")
    c = unevenSizes(random, index);
  else if (family == "degenerate")
    c = nearDegenerate(random, index);
  else
    throw std::invalid_argument("unknown family " + family);
  c.family = family;
  c.index = index;
  return c;
}

} // namespace afm::testing
