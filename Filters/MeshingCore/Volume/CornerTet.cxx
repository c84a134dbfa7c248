#include "Operators.h"

namespace afm
{

Tet cornerTet(const FrontEdge& edge)
{
  return { edge.b, edge.a, edge.c, edge.d };
}

} // namespace afm
