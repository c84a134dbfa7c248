#include "EdgeSwap2D.h"

#include <algorithm>
#include <deque>

namespace afm
{

int swapEdgesForQuality(FaceTriangulation& mesh)
{
  Triangulation2D& tri = mesh.tri;
  mesh.countKeyEdges();
  // Cached quality per triangle (-1: not computed). A tangled triangle (see
  // FaceTriangulation::tangled) counts as quality 0, so swaps untangle.
  std::vector<double> cached(static_cast<std::size_t>(tri.triangleCount()), -1.0);
  auto quality = [&](int t)
  {
    double& q = cached[static_cast<std::size_t>(t)];
    if (q < 0)
    {
      const Triangulation2D::Triangle& tr = tri.triangle(t);
      q = mesh.tangled(tr.v[0], tr.v[1], tr.v[2]) ? 0.0 : mesh.quality(t);
    }
    return q;
  };

  // Work list: every triangle once, then the two triangles of each swap again.
  std::deque<int> work;
  std::vector<char> queued(static_cast<std::size_t>(tri.triangleCount()), 0);
  for (int t = 0; t < tri.triangleCount(); ++t)
    if (tri.triangle(t).alive)
    {
      work.push_back(t);
      queued[static_cast<std::size_t>(t)] = 1;
    }
  // Each swap raises the smaller quality of its pair by a margin, so the sorted quality vector
  // increases and the loop ends; the cap only guards against the unforeseen.
  const long long maxSwaps = 20LL * tri.triangleCount() + 100;
  int swaps = 0;
  while (!work.empty() && swaps < maxSwaps)
  {
    const int t = work.front();
    work.pop_front();
    queued[static_cast<std::size_t>(t)] = 0;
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
      const double before = std::min(quality(t), quality(s));
      // Most candidates fail on the radius ratios, which bound the qualities from above, before
      // the surface normals the qualities evaluate.
      if (!(std::min(mesh.radiusRatio(a, b, d), mesh.radiusRatio(d, c, a)) > before + 1e-6))
        continue;
      const double after = std::min(mesh.quality(a, b, d), mesh.quality(d, c, a));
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
      for (int changed : { t, s })
      {
        cached[static_cast<std::size_t>(changed)] = -1.0;
        if (!queued[static_cast<std::size_t>(changed)])
        {
          work.push_back(changed);
          queued[static_cast<std::size_t>(changed)] = 1;
        }
      }
      break; // t changed: its edges are revisited from the work list
    }
  }
  return swaps;
}

} // namespace afm
