#include "Operators.h"

namespace afm
{

std::optional<Move> splittingMove(const MeshState& state, const FrontEdge& edge)
{
  // The wedging geometry, but (c,d) is already a front edge: after the cut, four front faces
  // meet at (c,d) and the region is pinched there, which later separates it into domains.
  if (edge.c == edge.d || !state.front.hasEdge(edge.c, edge.d))
    return std::nullopt;
  const Tet tet = cornerTet(edge);
  if (state.consumedFaceCount(tet) != 2)
    return std::nullopt;
  Move move;
  move.op = Operator::Splitting;
  move.tets = { tet };
  move.quality = moveQuality(state.points, move);
  move.score = move.quality;
  return move;
}

} // namespace afm
