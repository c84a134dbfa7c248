#include "TetAdjacency.h"

#include "ParallelFor.h"
#include "Quality.h"

namespace afm
{

NodeTets buildNodeTets(int numNodes, const std::vector<std::array<int, 4>>& tets)
{
  NodeTets a;
  a.offsets.assign(static_cast<std::size_t>(numNodes) + 1, 0);
  for (const auto& t : tets)
    for (int v : t)
      ++a.offsets[static_cast<std::size_t>(v) + 1];
  for (std::size_t i = 1; i < a.offsets.size(); ++i)
    a.offsets[i] += a.offsets[i - 1];
  a.ids.resize(static_cast<std::size_t>(a.offsets.back()));
  std::vector<int> fill(a.offsets.begin(), a.offsets.end() - 1);
  // Tets visited in index order, so each node's list comes out ascending.
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int v : tets[t])
      a.ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(t);
  return a;
}

std::vector<double> tetRadiusRatios(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::array<int, 4>>& tets,
                                    int threads)
{
  std::vector<double> s(tets.size());
  parallelFor(tets.size(),
              threads,
              4096,
              [&](std::size_t first, std::size_t last)
              {
                for (std::size_t i = first; i < last; ++i)
                  s[i] = tetRadiusRatio(points[static_cast<std::size_t>(tets[i][0])],
                                        points[static_cast<std::size_t>(tets[i][1])],
                                        points[static_cast<std::size_t>(tets[i][2])],
                                        points[static_cast<std::size_t>(tets[i][3])]);
              });
  return s;
}

void replaceTouchedTets(std::vector<std::array<int, 4>>& tets,
                        std::vector<int>& origin,
                        const std::vector<char>& touched,
                        const std::vector<std::array<int, 4>>& created)
{
  std::vector<std::array<int, 4>> outTets;
  std::vector<int> outOrigin;
  outTets.reserve(tets.size() + created.size());
  outOrigin.reserve(tets.size() + created.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (!touched[t])
    {
      outTets.push_back(tets[t]);
      outOrigin.push_back(origin[t]);
    }
  for (const auto& t : created)
  {
    outTets.push_back(t);
    outOrigin.push_back(-1);
  }
  tets.swap(outTets);
  origin.swap(outOrigin);
}

} // namespace afm
