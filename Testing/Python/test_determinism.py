"""pvpython: the same input and options give byte-identical mesh files whatever the number of
threads (two solids meshed on 1 and on 2 threads, and again; one solid big enough to be meshed
in boxes on 1, 2 and 3 threads), and the surface mesh is identical from run to run. The wall times in field data (Seconds*) are the values left out."""
import filecmp
import os
import tempfile

from paraview import simple
from paraview.vtk.vtkIOXML import vtkXMLUnstructuredGridWriter

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
tmp = tempfile.mkdtemp()


def write(proxy, name, port=0):
    data = simple.servermanager.Fetch(proxy, idx=port) if port else simple.servermanager.Fetch(proxy)
    copy = data.NewInstance()
    copy.DeepCopy(data)
    for name in ("SecondsVolumeMeshing", "SecondsAdvancingFront", "SecondsOptimization"):
        copy.GetFieldData().RemoveArray(name)
    path = os.path.join(tmp, name + ".vtu")
    T.write_xml(vtkXMLUnstructuredGridWriter(), path, copy)
    return path, copy


for model in ("two_boxes.igs", "cylinder_with_holes.igs"):
    files = []
    for run, threads in enumerate((1, 2, 2, 1)):
        reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, model))  # noqa: F821
        surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
        tets = AdvancingFrontTetrahedralize(Input=surface, NumberOfThreads=threads)  # noqa: F821
        msgs = T.Messages(tets)
        tets.UpdatePipeline()
        c.check(not msgs.errors, "%s: errors %s" % (model, msgs.errors))
        surface_file, _ = write(surface, "%s_surface_%d" % (model, run))
        mesh_file, mesh = write(tets, "%s_mesh_%d_threads%d" % (model, run, threads))
        c.check(mesh.GetNumberOfCells() > 0, "%s: empty mesh" % model)
        files.append((surface_file, mesh_file, threads))
        for p in (tets, surface, reader):
            simple.Delete(p)
    for surface_file, mesh_file, threads in files[1:]:
        c.check(filecmp.cmp(files[0][0], surface_file, shallow=False),
                "%s: surface mesh differs between runs" % model)
        c.check(filecmp.cmp(files[0][1], mesh_file, shallow=False),
                "%s: mesh on %d thread(s) differs from the mesh on %d" % (model, threads, files[0][2]))
    print("%s: %d runs, %d bytes each" % (model, len(files), os.path.getsize(files[0][1])))
# One solid of about 250 000 tets: its front is meshed in boxes (ParallelFront) on the threads.
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, "sphere.igs"))  # noqa: F821
surface = BRepSurfaceMesh(Input=reader, Order=1, ElementSize=0.28)  # noqa: F821
files = []
for threads in (1, 2, 3):
    tets = AdvancingFrontTetrahedralize(Input=surface, NumberOfThreads=threads)  # noqa: F821
    msgs = T.Messages(tets)
    tets.UpdatePipeline()
    c.check(not msgs.errors, "sphere: errors %s" % msgs.errors)
    mesh_file, mesh = write(tets, "sphere_threads%d" % threads)
    fd = mesh.GetFieldData()
    elements = fd.GetArray("NumberOfElements").GetValue(0)
    in_boxes = fd.GetArray("ElementsInBoxes").GetValue(0)
    print("sphere on %d thread(s): %d tets, %d built in boxes" % (threads, elements, in_boxes))
    c.check(elements > 150000, "sphere: only %d tets" % elements)
    c.check(in_boxes > 0.8 * elements, "sphere: only %d of %d tets built in boxes" % (in_boxes, elements))
    files.append((mesh_file, threads))
    simple.Delete(tets)
for mesh_file, threads in files[1:]:
    c.check(filecmp.cmp(files[0][0], mesh_file, shallow=False),
            "sphere: mesh on %d threads differs from the mesh on 1" % threads)
c.close()
