#include "Operators.h"

namespace afm
{

std::optional<Move> trimmingMove(const MeshState& state, const FrontEdge& edge)
{
  return cornerTetMove(state, edge, Operator::Trimming, 3);
}

} // namespace afm
