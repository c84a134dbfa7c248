#include "EdgeSwap2D.h"

#include <algorithm>

namespace afm
{

int swapEdgesForQuality(FaceTriangulation& mesh, int maxPasses)
{
  Triangulation2D& tri = mesh.tri;
  mesh.countKeyEdges();
  // A tangled triangle (see FaceTriangulation::tangled) counts as quality 0, so swaps untangle.
  auto current = [&](int a, int b, int c)
  { return mesh.tangled(a, b, c) ? 0.0 : mesh.quality(a, b, c); };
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
        const double before = std::min(current(a, b, c), current(d, c, b));
        const double after = std::min(mesh.quality(a, b, d), mesh.quality(d, c, a));
        // A strict margin: every swap raises a bounded quantity, so the sweeps terminate.
        if (!(after > before + 1e-6))
          continue;
        mesh.updateKeyEdges(a, b, c, -1);
        mesh.updateKeyEdges(d, c, b, -1);
        mesh.updateKeyEdges(a, b, d, 1);
        mesh.updateKeyEdges(d, c, a, 1);
        if (mesh.tangled(a, b, d) || mesh.tangled(d, c, a))
        {
          mesh.updateKeyEdges(a, b, d, -1);
          mesh.updateKeyEdges(d, c, a, -1);
          mesh.updateKeyEdges(a, b, c, 1);
          mesh.updateKeyEdges(d, c, b, 1);
          continue;
        }
        tri.flip(t, i);
        ++swaps;
      }
    }
    total += swaps;
    if (swaps == 0)
      break;
  }
  return total;
}

} // namespace afm
