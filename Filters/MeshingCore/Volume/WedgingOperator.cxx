#include "Operators.h"

namespace afm
{

std::optional<Move> wedgingMove(const MeshState& state, const FrontEdge& edge)
{
  if (edge.c == edge.d || state.front.hasEdge(edge.c, edge.d))
    return std::nullopt;
  const Tet tet = cornerTet(edge);
  if (state.consumedFaceCount(tet) != 2)
    return std::nullopt;
  Move move;
  move.op = Operator::Wedging;
  move.tets = { tet };
  move.quality = moveQuality(state.points, move);
  move.score = move.quality;
  return move;
}

} // namespace afm
