"""pvpython: the B-Rep Surface Mesh filter gives the same mesh on 1, 2 and 3 threads
(NumberOfThreads): points, connectivity, every cell array (FaceId, SolidId, ...), FailedFaces,
ElementSizeUsed and the warnings and errors, for a Data model and for corpus files of many
faces (a third-party bearing of 213 open faces, ten solids written as 41 loose shells). The
corpus part is skipped, visibly (exit 77 once the Data checks pass), when ../shared/corpus is
absent."""
import os
import sys

from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()


def surface_on(reader, threads):
    """The surface mesh of the reader's model on `threads` threads, as (mesh, warnings,
    errors)."""
    surface = BRepSurfaceMesh(Input=reader, NumberOfThreads=threads)  # noqa: F821
    msgs = T.Messages(surface)
    surface.UpdatePipeline()
    data = simple.servermanager.Fetch(surface)
    mesh = data.NewInstance()
    mesh.DeepCopy(data)
    simple.Delete(surface)
    return mesh, list(msgs.warnings), list(msgs.errors)


def arrays(mesh):
    """Everything the mesh holds, by name, as bytes (field data: FailedFaces, ElementSizeUsed)."""
    out = {
        "points": vtk_to_numpy(mesh.GetPoints().GetData()).tobytes(),
        "connectivity": vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).tobytes(),
        "offsets": vtk_to_numpy(mesh.GetCells().GetOffsetsArray()).tobytes(),
        "types": vtk_to_numpy(mesh.GetCellTypesArray()).tobytes(),
    }
    for kind, data in (("cell", mesh.GetCellData()), ("point", mesh.GetPointData())):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            out["%s %s" % (kind, a.GetName())] = vtk_to_numpy(a).tobytes()
    for name in ("FailedFaces", "ElementSizeUsed"):
        a = mesh.GetFieldData().GetArray(name)
        out["field " + name] = vtk_to_numpy(a).tobytes() if a is not None else None
    return out


def check_model(path, min_faces):
    name = os.path.basename(path)
    reader = IGESBRepReader(FileName=path, DisplayTessellation=0)  # noqa: F821
    runs = {threads: surface_on(reader, threads) for threads in (1, 2, 3)}
    simple.Delete(reader)
    mesh, warnings, errors = runs[1]
    faces = len(set(vtk_to_numpy(mesh.GetCellData().GetArray("FaceId")).tolist()))
    print("%s: %d points, %d triangles on %d faces, %d warning(s), %d error(s)"
          % (name, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells(), faces, len(warnings),
             len(errors)))
    c.check(faces >= min_faces, "%s: %d faces meshed, expected >= %d" % (name, faces, min_faces))
    c.check("cell FaceId" in arrays(mesh) and "cell SolidId" in arrays(mesh),
            "%s: FaceId or SolidId missing" % name)
    reference = arrays(mesh)
    for threads in (2, 3):
        other, other_warnings, other_errors = runs[threads]
        got = arrays(other)
        c.check(sorted(got) == sorted(reference),
                "%s: arrays on %d threads %s, on 1 %s" % (name, threads, sorted(got),
                                                         sorted(reference)))
        for key in reference:
            c.check(got.get(key) == reference[key],
                    "%s: %s on %d threads differs from 1 thread" % (name, key, threads))
        c.check(other_warnings == warnings,
                "%s: warnings on %d threads differ: %s vs %s"
                % (name, threads, other_warnings, warnings))
        c.check(other_errors == errors,
                "%s: errors on %d threads differ: %s vs %s" % (name, threads, other_errors, errors))


check_model(os.path.join(T.DATA_DIR, "cylinder_with_holes.igs"), min_faces=20)

corpus = [("occt__bearing.iges", 150), ("occt__bug33327.igs", 30)]
missing = [n for n, _ in corpus if not os.path.exists(os.path.join(T.CORPUS_DIR, n))]
for n, min_faces in corpus:
    if n not in missing:
        check_model(os.path.join(T.CORPUS_DIR, n), min_faces)
if missing and not c.failures:
    print("SKIPPED: the Data model passed, but the corpus files %s are not in %s"
          % (", ".join(missing), T.CORPUS_DIR))
    sys.exit(T.SKIP)
c.close()
