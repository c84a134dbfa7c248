// The paper's six operators (section 4.1). Each looks at a front edge IE = (a,b) with faces
// LF = (a,b,c) and RF = (b,a,d) and proposes the tetrahedra it would build; whether they are
// built is decided by executeMove() and its checks. One operator per source file.
#pragma once

#include "Move.h"

#include <optional>
#include <vector>

namespace afm
{

/// The corner tetrahedron on IE, (b,a,c,d): it consumes LF and RF (and any other of its faces
/// already on the front). Trimming, wedging, splitting and local finishing all build it.
Tet cornerTet(const FrontEdge& edge);

/// The move that builds the corner tetrahedron with `op` when it consumes exactly
/// `consumedFaces` front faces (none when LF and RF share their far node, c = d).
std::optional<Move> cornerTetMove(const MeshState& state,
                                  const FrontEdge& edge,
                                  Operator op,
                                  int consumedFaces);

/// Trimming: the corner tetrahedron also consumes a third front face (LF, RF and a surrounding
/// face coincide on the node where only three edges meet). E -3, F -2, V -1.
std::optional<Move> trimmingMove(const MeshState& state, const FrontEdge& edge);

/// Wedging: all surrounding faces differ and edge (c,d) is new. E 0, F 0, V 0.
std::optional<Move> wedgingMove(const MeshState& state, const FrontEdge& edge);

/// Splitting: as wedging, but the new edge (c,d) already is a front edge, so the tetrahedron
/// pinches the region and can separate it into several domains. E 0, F 0, V 0.
std::optional<Move> splittingMove(const MeshState& state, const FrontEdge& edge);

/// Local finishing: the four faces of the corner tetrahedron are all front faces (a domain of
/// four faces and six edges); the tetrahedron closes it.
std::optional<Move> localFinishingMove(const MeshState& state, const FrontEdge& edge);

/// Digging: two tetrahedra (b,a,c,k) and (a,b,d,k) around a key node k placed from the size field
/// along the inward bisector of the edge angle (E +3, F +2, V +1). Candidates with several
/// placements are appended to `out` best first; when an existing front node lies where the key
/// node would go, it is offered as the key node too (merging instead of crowding the front).
void diggingMoves(const MeshState& state,
                  const FrontEdge& edge,
                  double targetSize,
                  std::vector<Move>& out);

/// Octahedral: the front component around IE is an octahedron in the pathological topology
/// (8 faces, 6 nodes, every node on four edges; e.g. a Schonhardt prism). One interior node and
/// eight tetrahedra.
std::optional<Move> octahedralMove(const MeshState& state, const FrontEdge& edge);

} // namespace afm
