// Assemblies: solids that touch must share their common faces, so that the surface and volume
// meshes of neighbouring solids conform. IGES cannot say that two solids share a face, so the
// file holds the face twice; these functions restore the sharing.
#ifndef afm_AssemblyGlue_h
#define afm_AssemblyGlue_h

#include <Message_ProgressRange.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

namespace afm
{
// Splits touching solids at their contacts (OCCT's General Fuse) so that a face common to two
// solids is one face used by both. Returns one solid per input solid, in the same order: the
// glued one, or the input itself where it does not touch another solid or cannot be glued
// (then with its faces divided at their creases, see CreaseSplit.h, if it touches another).
// Gluing is tried with the fuzzy value `tolerance`, then ten and a hundred times it, up to
// `maxTolerance` (the caller makes both relative to the model's size). Solids that overlap
// others (the General Fuse splits them, or gives two of them a common piece) and solids of
// pairs that cannot be glued at all are left as they are, and a warning names them by their
// index in `solids`. A user break from `progress` stops the gluing; the solids are then
// returned unchanged, with a warning.
std::vector<TopoDS_Shape> glueTouchingSolids(
  const std::vector<TopoDS_Shape>& solids,
  double tolerance,
  double maxTolerance,
  std::vector<std::string>& warnings,
  const Message_ProgressRange& progress = Message_ProgressRange());

// Whether two of the faces lie on top of each other (same area, centre and extent within
// `tolerance`): the mark of an assembly written as loose faces.
bool hasCoincidentFaces(const std::vector<TopoDS_Shape>& faces, double tolerance);

// Builds every solid bounded by the faces (OCCT's Maker Volume), merging coincident faces
// into one face shared by the solids on both sides. Closed voids between the parts (regions
// bounded only by faces of other solids) are not solids and are left out. Returns an empty
// list if it fails (or is stopped by a user break from `progress`).
std::vector<TopoDS_Shape> solidsFromFaces(
  const std::vector<TopoDS_Shape>& faces,
  double tolerance,
  const Message_ProgressRange& progress = Message_ProgressRange());
}

#endif
