// One solid on several threads, after Loehner's parallel advancing front: the front advances in
// disjoint boxes at once. Each box is meshed alone, on a copy of the front near it, confined to
// the box's inside (shrunk by half an element, so that fronts of neighbouring boxes stay apart)
// and to the strictest checks; the boxes' elements and fronts are then merged. A second pass
// with the boxes shifted by half a box meshes most of the layers the first boxes' walls left, a
// third shifted by a quarter most of what the two left where their walls cross; the ordinary
// driver meshes the rest. The boxes follow from the geometry and the sizes alone
// and each box starts from the same state, so the mesh is the same for any number of threads.
#pragma once

#include "MeshState.h"
#include "Tetrahedralizer.h"
#include "VolumeSizeField.h"

namespace afm
{

struct ParallelFrontReport
{
  int boxes = 0;      // boxes meshed over the three passes (0: the solid is too small to split)
  long long tets = 0; // elements built in the boxes
  AdvancingFrontStatistics statistics; // of the boxes' runs, summed
  bool aborted = false;
};

/// Advances the front of `state` in boxes of about options.tetsPerBox elements on
/// options.threads threads; does nothing for a solid of fewer than two boxes' worth.
ParallelFrontReport advanceInBoxes(MeshState& state,
                                   const VolumeSizeField& sizes,
                                   const TetrahedralizeOptions& options,
                                   double enclosedVolume);

} // namespace afm
