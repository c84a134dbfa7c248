#include "Operators.h"

namespace afm
{

std::optional<Move> wedgingMove(const MeshState& state, const FrontEdge& edge)
{
  if (state.front.hasEdge(edge.c, edge.d))
    return std::nullopt;
  return cornerTetMove(state, edge, Operator::Wedging, 2);
}

} // namespace afm
