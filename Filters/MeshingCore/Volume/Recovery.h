// What the driver does when no operator passes the checks anywhere on the front, even at the
// most relaxed level, in this order:
//  1. close each small front component from one Steiner point that sees all of its faces;
//  2. remove the elements around the smallest stuck component ring by ring until the enlarged
//     cavity has such a Steiner point, and fill it from there;
//  3. join every front face it can to a nearby front node the exact checks allow (one tet each);
//  4. remove the elements near the stuck place so the front re-advances there.
// Every step keeps the mesh valid: elements are only added through the exact checks.
#pragma once

#include <functional>
#include <string>

#include "MeshState.h"
#include "VolumeSizeField.h"

namespace afm
{

class Recovery
{
public:
  /// `trace`, when set, is told every recovery step.
  Recovery(MeshState& state,
           const VolumeSizeField& sizes,
           std::function<void(const std::string&)> trace = {});

  /// Runs the steps above until one changes the mesh; false when none could. `stalled`: the
  /// front got stuck again without getting smaller than before; then step 3 (joining faces to
  /// nearby nodes, every face that can be joined) comes before the removals of steps 2 and 4,
  /// which would otherwise replay the same stuck state.
  bool recover(bool stalled = false);
  /// Where the front is stuck (a node of the smallest remaining component).
  int stuckNode() const;

  bool closeSmallComponents();
  bool rebuildAroundSmallestComponent();
  bool connectFacesToNearbyNodes();
  bool removeElementsNearStuckPlace();

private:
  MeshState& State;
  const VolumeSizeField& Sizes;
  std::function<void(const std::string&)> Trace;
  double RemovalRadius = 1.5; // in local sizes; grows with every removal
};

} // namespace afm
