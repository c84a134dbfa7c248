// Spreads the solids of a surface over MPI ranks and combines the quality summary again. The
// surface mesher produces every solid on rank 0; without redistribution the other ranks would
// sit idle while rank 0 fills all solids with tetrahedra.
#ifndef afm_SolidDistribution_h
#define afm_SolidDistribution_h

#include "MeshQualitySummary.h"

#include "vtkSmartPointer.h"

#include <vector>

class vtkDataSet;
class vtkMultiProcessController;

namespace afm
{
// Which rank meshes each solid: largest first (by triangle count) to the least loaded rank,
// ties to the lowest rank. `triangles[i]` is the size of solid i. Deterministic.
std::vector<int> assignSolidsToRanks(const std::vector<long long>& triangles, int ranks);

// The part of `input` this rank meshes. When only rank 0 holds cells (the surface mesher's
// output), rank 0 sends each rank the triangles of its solids (by the cell array SolidId) and
// keeps its own share; when other ranks hold data too, every rank keeps its input. Every rank
// must call this (it communicates). Without a controller or with one process: `input`.
vtkSmartPointer<vtkDataSet> distributeSolids(vtkMultiProcessController* controller,
                                             vtkDataSet* input);

// Combines the per-rank summaries so that every rank holds the whole mesh's (collective).
void combineSummary(vtkMultiProcessController* controller, MeshQualitySummary& summary);
}

#endif
