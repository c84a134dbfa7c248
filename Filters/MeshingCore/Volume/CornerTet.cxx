#include "Operators.h"

namespace afm
{

Tet cornerTet(const FrontEdge& edge)
{
  return { edge.b, edge.a, edge.c, edge.d };
}

std::optional<Move> cornerTetMove(const MeshState& state,
                                  const FrontEdge& edge,
                                  Operator op,
                                  int consumedFaces)
{
  if (edge.c == edge.d)
    return std::nullopt;
  const Tet tet = cornerTet(edge);
  if (state.consumedFaceCount(tet) != consumedFaces)
    return std::nullopt;
  Move move;
  move.op = op;
  move.tets = { tet };
  move.quality = moveQuality(state.points, move);
  move.score = move.quality;
  return move;
}

} // namespace afm
