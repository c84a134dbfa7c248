// Writing models as IGES (both forms the reader must handle) and STEP.
#pragma once

#include <TopoDS_Shape.hxx>

#include <filesystem>

namespace afm::data
{
// Removes OCCT's console printers so its per-file chatter does not bury the program's own output.
void SilenceOcctMessages();

// Manifold Solid B-Rep Object form: the shape converted to NURBS, written in IGES B-Rep mode
// (entities 186/514/510/508/504/502 over 128/126).
void WriteIgesBRep(const TopoDS_Shape& shape, const std::filesystem::path& file);

// Trimmed-surface form: each face as entity 144 over its original (analytic where possible)
// surface, the way most CAD exporters write; the reader must sew these into solids.
void WriteIgesTrimmed(const TopoDS_Shape& shape, const std::filesystem::path& file);

// STEP AP214 copy of the original shape, for running peer meshers on the same models.
void WriteStep(const TopoDS_Shape& shape, const std::filesystem::path& file);
} // namespace afm::data
