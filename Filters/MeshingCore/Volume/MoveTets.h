// The tetrahedra of one candidate move. The advancing front proposes some 30 moves per step, so
// they are stored in place: every operator's move fits (octahedral makes 8). Only a recovery
// move closing a larger front component from one point spills to the heap.
#pragma once

#include "MeshState.h"

#include <array>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace afm
{

class MoveTets
{
public:
  static constexpr std::size_t inlineCapacity = 8;

  MoveTets() = default;
  MoveTets(std::initializer_list<Tet> tets)
  {
    for (const Tet& t : tets)
      push_back(t);
  }

  void push_back(const Tet& t)
  {
    if (Heap.empty() && Count < inlineCapacity)
    {
      Inline[Count++] = t;
      return;
    }
    if (Heap.empty())
      Heap.assign(Inline.begin(), Inline.end());
    Heap.push_back(t);
    ++Count;
  }
  std::size_t size() const { return Count; }
  bool empty() const { return Count == 0; }

  Tet* begin() { return Heap.empty() ? Inline.data() : Heap.data(); }
  Tet* end() { return begin() + Count; }
  const Tet* begin() const { return Heap.empty() ? Inline.data() : Heap.data(); }
  const Tet* end() const { return begin() + Count; }
  const Tet& operator[](std::size_t i) const { return begin()[i]; }

private:
  std::array<Tet, inlineCapacity> Inline{};
  std::vector<Tet> Heap; // all the tetrahedra once there are more than inlineCapacity
  std::size_t Count = 0;
};

} // namespace afm
