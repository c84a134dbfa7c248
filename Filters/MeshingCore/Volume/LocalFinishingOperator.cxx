#include "Operators.h"

namespace afm
{

std::optional<Move> localFinishingMove(const MeshState& state, const FrontEdge& edge)
{
  return cornerTetMove(state, edge, Operator::LocalFinishing, 4);
}

} // namespace afm
