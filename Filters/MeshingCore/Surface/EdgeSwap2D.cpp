#include "EdgeSwap2D.h"

#include <algorithm>

namespace afm
{

int swapEdgesForQuality(FaceTriangulation& mesh, int maxPasses)
{
  Triangulation2D& tri = mesh.tri;
  int total = 0;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    int swaps = 0;
    for (int t = 0; t < tri.triangleCount(); ++t)
    {
      if (!tri.triangle(t).alive || mesh.collapsed(t))
        continue;
      for (int i = 0; i < 3; ++i)
      {
        const Triangulation2D::Triangle& tr = tri.triangle(t);
        const auto ui = static_cast<std::size_t>(i);
        const int s = tr.nb[ui];
        if (s < 0 || tr.constrained[ui] || mesh.collapsed(s) || !tri.canFlip(t, i))
          continue;
        const int a = tr.v[ui];
        const int b = tr.v[static_cast<std::size_t>(Triangulation2D::next(i))];
        const int c = tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))];
        const int d = tri.triangle(s).v[static_cast<std::size_t>(tri.mirrorEdge(t, i))];
        if (mesh.repeatsNode(a, b, d) || mesh.repeatsNode(d, c, a))
          continue;
        const double before = std::min(mesh.quality(a, b, c), mesh.quality(d, c, b));
        const double after = std::min(mesh.quality(a, b, d), mesh.quality(d, c, a));
        // A strict margin: every swap raises a bounded quantity, so the sweeps terminate.
        if (after > before + 1e-6)
        {
          tri.flip(t, i);
          ++swaps;
        }
      }
    }
    total += swaps;
    if (swaps == 0)
      break;
  }
  return total;
}

} // namespace afm
