#include "SolidNodeSharing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace afm
{
namespace
{
using Triangle = std::array<std::int64_t, 3>;

struct TriangleHash
{
  size_t operator()(const Triangle& t) const
  {
    const std::hash<std::int64_t> h;
    return h(t[0]) ^ (h(t[1]) * 31) ^ (h(t[2]) * 131);
  }
};

// The corners sorted, and whether (t0, t1, t2) is an even permutation of them: the side.
std::pair<Triangle, bool> sortedWithSide(const Triangle& t)
{
  const int m = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  const std::int64_t b = t[(m + 1) % 3], c = t[(m + 2) % 3];
  return { Triangle{ t[m], std::min(b, c), std::max(b, c) }, b < c };
}

double signedVolume(const std::vector<Triangle>& triangles, const std::vector<Eigen::Vector3d>& p)
{
  double v = 0;
  for (const Triangle& t : triangles)
  {
    v += p[t[0]].dot(p[t[1]].cross(p[t[2]]));
  }
  return v / 6.0;
}
}

int NodeCopies::copyOf(size_t solid, std::int64_t node) const
{
  if (this->nonZero.empty())
  {
    return 0;
  }
  const auto it = this->nonZero.find(static_cast<std::uint64_t>(node) * this->solidCount + solid);
  return it == this->nonZero.end() ? 0 : it->second;
}

NodeCopies assignNodeCopies(const std::vector<std::vector<Triangle>>& solids,
                            const std::vector<Eigen::Vector3d>& points)
{
  NodeCopies result;
  result.solidCount = solids.size();
  if (solids.size() < 2)
  {
    return result;
  }
  // The solids at each node used by more than one (in increasing order).
  std::vector<int> firstSolid(points.size(), -1);
  std::unordered_map<std::int64_t, std::vector<int>> shared;
  for (size_t s = 0; s < solids.size(); ++s)
  {
    for (const Triangle& t : solids[s])
    {
      for (const std::int64_t n : t)
      {
        const int solid = static_cast<int>(s);
        if (firstSolid[n] < 0)
        {
          firstSolid[n] = solid;
        }
        else if (firstSolid[n] != solid)
        {
          auto& list = shared[n];
          if (list.empty())
          {
            list.push_back(firstSolid[n]);
          }
          if (list.back() != solid)
          {
            list.push_back(solid);
          }
        }
      }
    }
  }
  if (shared.empty())
  {
    return result;
  }

  // Triangles of several solids: from opposite sides they join the solids at their corners;
  // from the same side the solids overlap.
  std::unordered_map<Triangle, std::vector<std::pair<int, bool>>, TriangleHash> uses;
  for (size_t s = 0; s < solids.size(); ++s)
  {
    const bool inward = signedVolume(solids[s], points) < 0;
    for (const Triangle& t : solids[s])
    {
      if (shared.count(t[0]) && shared.count(t[1]) && shared.count(t[2]))
      {
        const auto [key, side] = sortedWithSide(t);
        uses[key].emplace_back(static_cast<int>(s), side != inward);
      }
    }
  }
  // The later solid of an overlapping pair is joined to none: a face glued to both of the pair
  // would otherwise have tets of the two on its same side.
  std::map<std::pair<int, int>, SolidContact> contacts;
  std::vector<bool> overlapsEarlier(solids.size(), false);
  auto forEachPair = [&uses](const auto& visit)
  {
    for (const auto& [key, users] : uses)
    {
      for (size_t i = 0; i < users.size(); ++i)
      {
        for (size_t j = i + 1; j < users.size(); ++j)
        {
          const int a = std::min(users[i].first, users[j].first);
          const int b = std::max(users[i].first, users[j].first);
          if (a != b)
          {
            visit(key, a, b, users[i].second == users[j].second);
          }
        }
      }
    }
  };
  forEachPair(
    [&](const Triangle&, int a, int b, bool sameSide)
    {
      if (sameSide)
      {
        ++contacts[{ a, b }].sameSideTriangles;
        overlapsEarlier[b] = true;
      }
    });
  std::unordered_map<std::int64_t, std::vector<std::pair<int, int>>> joins;
  forEachPair(
    [&](const Triangle& key, int a, int b, bool sameSide)
    {
      if (!sameSide && !overlapsEarlier[a] && !overlapsEarlier[b])
      {
        for (const std::int64_t n : key)
        {
          joins[n].emplace_back(a, b);
        }
      }
    });

  // At each shared node: groups of solids joined by faces through it; one copy per group.
  for (const auto& [node, list] : shared)
  {
    std::vector<size_t> parent(list.size());
    std::iota(parent.begin(), parent.end(), size_t{ 0 });
    auto root = [&parent](size_t i)
    {
      while (parent[i] != i)
      {
        i = parent[i] = parent[parent[i]];
      }
      return i;
    };
    auto index = [&list](int solid)
    { return static_cast<size_t>(std::find(list.begin(), list.end(), solid) - list.begin()); };
    const auto joined = joins.find(node);
    if (joined != joins.end())
    {
      for (const auto& [a, b] : joined->second)
      {
        parent[root(index(a))] = root(index(b));
      }
    }
    std::vector<int> copyOfRoot(list.size(), -1);
    int copies = 0;
    std::vector<int> copy(list.size());
    for (size_t i = 0; i < list.size(); ++i)
    {
      int& c = copyOfRoot[root(i)];
      if (c < 0)
      {
        c = copies++;
      }
      copy[i] = c;
      if (c > 0)
      {
        result.nonZero[static_cast<std::uint64_t>(node) * result.solidCount +
                       static_cast<std::uint64_t>(list[i])] = c;
      }
    }
    for (size_t i = 0; i < list.size(); ++i)
    {
      for (size_t j = i + 1; j < list.size(); ++j)
      {
        if (copy[i] != copy[j])
        {
          ++contacts[{ list[i], list[j] }].splitNodes;
        }
      }
    }
  }
  for (auto& [pair, contact] : contacts)
  {
    contact.solidA = pair.first;
    contact.solidB = pair.second;
    result.contacts.push_back(contact);
  }
  return result;
}

} // namespace afm
