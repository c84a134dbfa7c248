// Exact intersection tests between segments, triangles and tetrahedra, built on orient3d/orient2d.
// All tests treat the simplices as closed sets (touching counts as intersecting) unless stated.
#pragma once

#include <Eigen/Dense>

#include <array>

namespace afm
{

using Triangle = std::array<Eigen::Vector3d, 3>;

/// Does the closed segment pq meet the closed, non-degenerate triangle t?
bool segmentIntersectsTriangle(const Eigen::Vector3d& p,
                               const Eigen::Vector3d& q,
                               const Triangle& t);

/// The same with the sides of p and q already known: op = orient3d(t[0], t[1], t[2], p), oq the
/// same for q.
bool segmentIntersectsTriangle(const Eigen::Vector3d& p,
                               const Eigen::Vector3d& q,
                               int op,
                               int oq,
                               const Triangle& t);

/// Do two closed, non-degenerate triangles meet?
bool trianglesIntersect(const Triangle& t1, const Triangle& t2);

/// Two triangles of a conforming surface may share vertices (given by index); they conflict when
/// they meet anywhere other than in the simplex spanned by their shared vertices. Triangles with
/// the same three vertices always conflict. `ids1`/`ids2` identify vertices (equal id <=> same
/// point); the geometry must be consistent with them.
bool trianglesConflict(const Triangle& t1,
                       const std::array<int, 3>& ids1,
                       const Triangle& t2,
                       const std::array<int, 3>& ids2);

/// Is q in the closed positively oriented tetrahedron (a,b,c,d)?
bool pointInTetrahedron(const Eigen::Vector3d& q,
                        const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d);

/// The coordinate axis along which the triangle's normal is largest (projection axis for 2D tests).
int dominantAxis(const Triangle& t);

} // namespace afm
