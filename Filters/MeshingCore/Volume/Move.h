// A candidate step of the advancing front: the tetrahedra one operator would add, possibly
// around one new node, and their quality. executeMove() runs the checks and applies it.
#pragma once

#include "CheckTolerances.h"
#include "MeshState.h"
#include "MoveTets.h"

#include <vector>

namespace afm
{

/// Stands for the move's new node in Move::tets until the node gets its id.
constexpr int newNodePlaceholder = -2;

struct Move
{
  Operator op = Operator::Wedging;
  MoveTets tets;
  bool hasNewNode = false;
  Eigen::Vector3d newNode = Eigen::Vector3d::Zero();
  double quality = 0; // smallest S over the tets
  double score = 0;   // for ranking candidates: quality weighted by how well the move follows
                      // the size field and whether it closes the front
};

/// Indices of `moves` by decreasing key(move), equal keys in their order: the order
/// std::stable_sort would give, without its buffer and without moving the moves around.
template<class Key>
void rankMoves(const std::vector<Move>& moves, Key key, std::vector<int>& order)
{
  order.clear();
  for (int i = 0; i < static_cast<int>(moves.size()); ++i)
  {
    const double k = key(moves[i]);
    int j = static_cast<int>(order.size());
    order.push_back(i);
    for (; j > 0 && key(moves[order[j - 1]]) < k; --j)
      order[j] = order[j - 1];
    order[j] = i;
  }
}

/// Smallest S = 3r/R over the move's tetrahedra (0 if any is inverted or flat).
double moveQuality(const std::vector<Eigen::Vector3d>& points, const Move& move);

/// Checks the move against the front with the given tolerances (positive orientation and
/// overlap exactly; quality, node-face and edge distances relative to `localSize`) and applies
/// it when everything passes. On failure the state is left unchanged.
bool executeMove(MeshState& state,
                 const Move& move,
                 const CheckTolerances& tolerances,
                 double localSize);

} // namespace afm
