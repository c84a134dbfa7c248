#include "Intersections.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace afm
{
namespace
{
Eigen::Vector2d project(const Eigen::Vector3d& p, int dropAxis)
{
  return Eigen::Vector2d(p[(dropAxis + 1) % 3], p[(dropAxis + 2) % 3]);
}

// Is c (known collinear with a,b) within the bounding box of segment ab?
bool onSegmentCollinear(const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c)
{
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

bool segmentsIntersect2d(const Eigen::Vector2d& p1,
                         const Eigen::Vector2d& p2,
                         const Eigen::Vector2d& q1,
                         const Eigen::Vector2d& q2)
{
  const int o1 = orient2d(p1, p2, q1), o2 = orient2d(p1, p2, q2);
  const int o3 = orient2d(q1, q2, p1), o4 = orient2d(q1, q2, p2);
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return true; // proper crossing; touching cases follow
  if (o1 == 0 && onSegmentCollinear(p1, p2, q1))
    return true;
  if (o2 == 0 && onSegmentCollinear(p1, p2, q2))
    return true;
  if (o3 == 0 && onSegmentCollinear(q1, q2, p1))
    return true;
  if (o4 == 0 && onSegmentCollinear(q1, q2, p2))
    return true;
  return false;
}

bool pointInTriangle2d(const Eigen::Vector2d& p,
                       const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c)
{
  const int s1 = orient2d(a, b, p), s2 = orient2d(b, c, p), s3 = orient2d(c, a, p);
  const bool hasNegative = s1 < 0 || s2 < 0 || s3 < 0;
  const bool hasPositive = s1 > 0 || s2 > 0 || s3 > 0;
  return !(hasNegative && hasPositive);
}

// Coplanar case: segment and triangle in one plane, tested in the projection that keeps it flat.
bool coplanarSegmentIntersectsTriangle(const Eigen::Vector3d& p,
                                       const Eigen::Vector3d& q,
                                       const Triangle& t)
{
  const int axis = dominantAxis(t);
  const Eigen::Vector2d p2 = project(p, axis), q2 = project(q, axis);
  const Eigen::Vector2d a = project(t[0], axis), b = project(t[1], axis), c = project(t[2], axis);
  if (pointInTriangle2d(p2, a, b, c) || pointInTriangle2d(q2, a, b, c))
    return true;
  return segmentsIntersect2d(p2, q2, a, b) || segmentsIntersect2d(p2, q2, b, c) ||
         segmentsIntersect2d(p2, q2, c, a);
}

// A cheap proof, with exact 2D orientations, that two triangles meet at most in the simplex of
// their shared vertices: their projections along the dominant axis of t1's normal are kept apart
// by a line (a triangle of the other face across a wall, or a neighbour in the same smooth
// surface: nearly coplanar pairs, whose 3D orientations would all need the exact fallback).
// False proves nothing. Sound because the projection is one-to-one on t1 when t1's projection
// has area, and the projection of their intersection lies in both projections.
bool projectionsSeparated(const Triangle& t1,
                          const Triangle& t2,
                          int shared,
                          const int* shared1,
                          const int* shared2)
{
  const int axis = dominantAxis(t1);
  const Eigen::Vector2d p1[3] = { project(t1[0], axis),
                                  project(t1[1], axis),
                                  project(t1[2], axis) };
  const Eigen::Vector2d p2[3] = { project(t2[0], axis),
                                  project(t2[1], axis),
                                  project(t2[2], axis) };
  if (orient2d(p1[0], p1[1], p1[2]) == 0)
    return false;
  // Are the points of `near` on one side of line ab or on it (not all on it), and every point
  // of `far` strictly on the other side?
  auto apart = [](const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b,
                  std::initializer_list<const Eigen::Vector2d*> near,
                  std::initializer_list<const Eigen::Vector2d*> far)
  {
    // A point that is a or b is on the line: no arithmetic (the filter cannot certify a zero,
    // and the exact fallback cost more than the rest of the test).
    auto orientation = [&](const Eigen::Vector2d& q)
    { return q == a || q == b ? 0 : orient2d(a, b, q); };
    int side = 0;
    for (const Eigen::Vector2d* q : near)
    {
      const int o = orientation(*q);
      if (o != 0 && side != 0 && o != side)
        return false;
      if (o != 0)
        side = o;
    }
    if (side == 0)
      return false;
    for (const Eigen::Vector2d* q : far)
      if (orientation(*q) != -side)
        return false;
    return true;
  };
  if (shared == 2)
  {
    // Edge (u, v) shared: the apexes on opposite sides of it.
    const int apex1 = 3 - shared1[0] - shared1[1], apex2 = 3 - shared2[0] - shared2[1];
    return apart(p1[shared1[0]], p1[shared1[1]], { &p1[apex1] }, { &p2[apex2] });
  }
  if (shared == 1)
  {
    // Vertex v shared: a line through v and another corner with one triangle's other corners on
    // one side (or on the line) and the other's strictly on the other side.
    const int i = shared1[0], j = shared2[0];
    const Eigen::Vector2d &a1 = p1[(i + 1) % 3], &b1 = p1[(i + 2) % 3];
    const Eigen::Vector2d &a2 = p2[(j + 1) % 3], &b2 = p2[(j + 2) % 3];
    const Eigen::Vector2d& v = p1[i];
    for (const Eigen::Vector2d* x : { &a1, &b1, &a2, &b2 })
      if (apart(v, *x, { &a1, &b1 }, { &a2, &b2 }) || apart(v, *x, { &a2, &b2 }, { &a1, &b1 }))
        return true;
    return false;
  }
  // Nothing shared: a line through an edge of one with the other strictly on its far side.
  for (int k = 0; k < 3; ++k)
  {
    const int l = (k + 1) % 3, m = (k + 2) % 3;
    if (apart(p1[k], p1[l], { &p1[m] }, { &p2[0], &p2[1], &p2[2] }) ||
        apart(p2[k], p2[l], { &p2[m] }, { &p1[0], &p1[1], &p1[2] }))
      return true;
  }
  return false;
}
} // namespace

int dominantAxis(const Triangle& t)
{
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[axis]))
      axis = k;
  return axis;
}

bool segmentIntersectsTriangle(const Eigen::Vector3d& p,
                               const Eigen::Vector3d& q,
                               const Triangle& t)
{
  return segmentIntersectsTriangle(
    p, q, orient3d(t[0], t[1], t[2], p), orient3d(t[0], t[1], t[2], q), t);
}

bool segmentIntersectsTriangle(const Eigen::Vector3d& p,
                               const Eigen::Vector3d& q,
                               int op,
                               int oq,
                               const Triangle& t)
{
  if (op * oq > 0)
    return false;
  if (op == 0 && oq == 0)
    return coplanarSegmentIntersectsTriangle(p, q, t);
  // The segment reaches the plane, off it at one end at least (so t is not degenerate): it meets
  // t exactly when its point in the plane is in t, and that point lies in both boxes. Disjoint
  // boxes decide it without the three orientations below.
  const Eigen::Vector3d lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  for (int k = 0; k < 3; ++k)
    if (hi[k] < std::min({ t[0][k], t[1][k], t[2][k] }) ||
        lo[k] > std::max({ t[0][k], t[1][k], t[2][k] }))
      return false;
  // Does the segment's line pass through the closed triangle?
  const int s1 = orient3d(p, q, t[0], t[1]);
  const int s2 = orient3d(p, q, t[1], t[2]);
  const int s3 = orient3d(p, q, t[2], t[0]);
  const bool hasNegative = s1 < 0 || s2 < 0 || s3 < 0;
  const bool hasPositive = s1 > 0 || s2 > 0 || s3 > 0;
  return !(hasNegative && hasPositive);
}

bool trianglesIntersect(const Triangle& t1, const Triangle& t2)
{
  // Two closed triangles meet iff an edge of one meets the other (the intersection of two
  // non-coplanar triangles is a segment whose ends lie on edges; coplanar containment puts the
  // inner triangle's edges inside the outer one). Each vertex's side of the other triangle's
  // plane is shared by its two edges.
  int side1[3], side2[3];
  for (int i = 0; i < 3; ++i)
  {
    side1[i] = orient3d(t2[0], t2[1], t2[2], t1[i]);
    side2[i] = orient3d(t1[0], t1[1], t1[2], t2[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (segmentIntersectsTriangle(t1[i], t1[j], side1[i], side1[j], t2))
      return true;
    if (segmentIntersectsTriangle(t2[i], t2[j], side2[i], side2[j], t1))
      return true;
  }
  return false;
}

bool trianglesConflict(const Triangle& t1,
                       const std::array<int, 3>& ids1,
                       const Triangle& t2,
                       const std::array<int, 3>& ids2)
{
  int shared = 0;
  int shared1[3], shared2[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ids1[i] == ids2[j])
      {
        shared1[shared] = i;
        shared2[shared] = j;
        ++shared;
      }
  if (shared == 3)
    return true;
  // Coplanar pairs up to rounding (normals within 1e-8 rad in floating point: only the choice
  // of path, both exact) go to the projection first: their 3D orientations would all need the
  // exact fallback, where the others' are decided by the floating-point filter.
  const Eigen::Vector3d n1 = (t1[1] - t1[0]).cross(t1[2] - t1[0]);
  const Eigen::Vector3d n2 = (t2[1] - t2[0]).cross(t2[2] - t2[0]);
  if (n1.cross(n2).squaredNorm() <= 1e-16 * n1.squaredNorm() * n2.squaredNorm() &&
      projectionsSeparated(t1, t2, shared, shared1, shared2))
    return false;
  if (shared == 0)
    return trianglesIntersect(t1, t2);
  if (shared == 1)
  {
    // Sharing vertex v: the intersection is more than v iff the edge opposite v in one triangle
    // meets the other triangle (the intersection is a segment from v ending on such an edge).
    const int i = shared1[0], j = shared2[0];
    return segmentIntersectsTriangle(t1[(i + 1) % 3], t1[(i + 2) % 3], t2) ||
           segmentIntersectsTriangle(t2[(j + 1) % 3], t2[(j + 2) % 3], t1);
  }
  // Sharing edge (u,v): only coplanar triangles folded onto the same side overlap.
  const int apex1 = 3 - shared1[0] - shared1[1];
  const int apex2 = 3 - shared2[0] - shared2[1];
  const Eigen::Vector3d& u = t1[shared1[0]];
  const Eigen::Vector3d& v = t1[shared1[1]];
  if (orient3d(u, v, t1[apex1], t2[apex2]) != 0)
    return false;
  const int axis = dominantAxis(t1);
  const int side1 = orient2dProjected(u, v, t1[apex1], axis);
  const int side2 = orient2dProjected(u, v, t2[apex2], axis);
  return side1 * side2 >= 0;
}

bool pointInTetrahedron(const Eigen::Vector3d& q,
                        const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d)
{
  // Outward faces of a positive tetrahedron (a,b,c,d): (b,c,d), (a,d,c), (a,b,d), (a,c,b);
  // the inside is on their negative side.
  return orient3d(b, c, d, q) <= 0 && orient3d(a, d, c, q) <= 0 && orient3d(a, b, d, q) <= 0 &&
         orient3d(a, c, b, q) <= 0;
}

} // namespace afm
