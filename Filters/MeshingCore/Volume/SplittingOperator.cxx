#include "Operators.h"

namespace afm
{

std::optional<Move> splittingMove(const MeshState& state, const FrontEdge& edge)
{
  // The wedging geometry, but (c,d) is already a front edge: after the cut, four front faces
  // meet at (c,d) and the region is pinched there, which later separates it into domains.
  if (!state.front.hasEdge(edge.c, edge.d))
    return std::nullopt;
  return cornerTetMove(state, edge, Operator::Splitting, 2);
}

} // namespace afm
