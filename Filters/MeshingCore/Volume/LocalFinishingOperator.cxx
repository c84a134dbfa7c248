#include "Operators.h"

namespace afm
{

std::optional<Move> localFinishingMove(const MeshState& state, const FrontEdge& edge)
{
  if (edge.c == edge.d)
    return std::nullopt;
  const Tet tet = cornerTet(edge);
  if (state.consumedFaceCount(tet) != 4)
    return std::nullopt;
  Move move;
  move.op = Operator::LocalFinishing;
  move.tets = { tet };
  move.quality = moveQuality(state.points, move);
  move.score = move.quality;
  return move;
}

} // namespace afm
