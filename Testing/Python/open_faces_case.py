"""pvpython: a corpus file of open faces (expect `open`) through IGES B-Rep Reader -> B-Rep
Surface Mesh -> Advancing Front Tetrahedralize. The surface mesher must mesh every face, closed or
not; the tetrahedralizer must mesh the closed solids the file has, and with none stop with an error
that says so and where the faces are open.

    open_faces_case.py FILE [--corpus DIR]
FILE is a name in the corpus folder DIR (default ../shared/corpus; skipped when it is absent). A
file listed as `surface FILE` in corpus_known_defects.txt reports a skip while it fails; a crash
or a hang still fails it, and so does a pass (then the list is out of date)."""
import argparse

from paraview import simple

import afm_testing as T

parser = argparse.ArgumentParser()
args, path = T.corpus_file(parser)

T.load_plugin(globals())
c = T.Checker()
reader = IGESBRepReader(FileName=path, DisplayTessellation=0)  # noqa: F821
reader.UpdatePipeline()
solids = T.field(simple.servermanager.Fetch(reader), "NumberOfSolids")
surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
surface_messages = T.Messages(surface)
surface.UpdatePipeline()
surf = simple.servermanager.Fetch(surface)
print("%s: %d solids, %d surface triangles" % (args.name, solids, surf.GetNumberOfCells()))
c.check(not surface_messages.errors, "surface mesh errors: %s" % surface_messages.errors)
failed = surf.GetFieldData().GetArray("FailedFaces")
c.check(failed is None or failed.GetNumberOfTuples() == 0, "faces not meshed: %s"
        % ([int(failed.GetValue(k)) for k in range(failed.GetNumberOfTuples())] if failed else []))
c.check(surf.GetNumberOfCells() > 0, "no surface triangles")

tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
tet_messages = T.Messages(tets)
tets.UpdatePipeline()
cells = simple.servermanager.Fetch(tets).GetNumberOfCells()
if solids == 0:
    c.check(len(tet_messages.errors) == 1 and "no closed solid" in tet_messages.errors[0]
            and "open along" in tet_messages.errors[0],
            "no error saying that there is no solid and where the faces are open: %s"
            % tet_messages.errors)
    c.check(cells == 0, "%d tetrahedra without a solid" % cells)
else:
    c.check(not tet_messages.errors, "tetrahedralization errors: %s" % tet_messages.errors)
    c.check(cells > 0, "no tetrahedra of the %d closed solids" % solids)
for m in surface_messages.errors + tet_messages.errors:
    print("message: " + m.strip().splitlines()[-1][:400])
c.close(known_defect=T.known_corpus_defect("surface", args.name))
