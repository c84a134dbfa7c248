"""Netgen (Debian's python3-netgen, 6.2) as a peer: one mesh per process, printed as one JSON line.

    /usr/bin/python3 netgen_mesh.py step MODEL.step --maxh H --out MESH.vtk
        Netgen's whole pipeline on the STEP file (its IGES loading is broken in this version).
        This module's GenerateMesh keeps the same surface mesh whatever maxh is.
    /usr/bin/python3 netgen_mesh.py surface SURFACE.vtu --maxh H --out MESH.vtk
        Netgen's volume mesher (advancing front + optimization) on a given closed triangle
        surface (ours), so its count can be matched to ours through maxh.
Seconds: GenerateMesh / GenerateVolumeMesh only (loading excluded). The mesh is written as
legacy VTK with positively oriented tetrahedra for meshcheck.py.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402


def mesh_arrays(mesh):
    """Points and 0-based tets of a Netgen mesh, tets turned to positive orientation."""
    points = np.array([[p[0], p[1], p[2]] for p in mesh.Points()], dtype=np.float64)
    tets = np.array([[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()], dtype=np.int64)
    a, b, c = (points[tets[:, k]] - points[tets[:, 0]] for k in (1, 2, 3))
    negative = np.einsum("ij,ij->i", a, np.cross(b, c)) < 0
    tets[negative] = tets[negative][:, [0, 2, 1, 3]]
    return points, tets, len(mesh.Elements2D())


def from_step(path, maxh):
    from netgen.NgOCC import LoadOCCGeometry, GenerateMesh
    import netgen.meshing as ngm
    geometry = LoadOCCGeometry(path)
    start = time.time()
    mesh = GenerateMesh(geometry, ngm.MeshingParameters(maxh=maxh))
    return mesh, time.time() - start


def from_surface(path, maxh):
    import netgen.meshing as ngm
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    offsets = vtk_to_numpy(data.GetCells().GetOffsetsArray())
    triangles = vtk_to_numpy(data.GetCells().GetConnectivityArray())[offsets[:-1, None] + [0, 1, 2]]
    mesh = ngm.Mesh(dim=3)
    ids = [mesh.Add(ngm.MeshPoint(ngm.Pnt(*p))) for p in points]
    face = mesh.Add(ngm.FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
    for t in triangles:
        mesh.Add(ngm.Element2D(face, [ids[i] for i in t]))
    start = time.time()
    mesh.GenerateVolumeMesh(ngm.MeshingParameters(maxh=maxh))
    return mesh, time.time() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mode", choices=("step", "surface"))
    parser.add_argument("input")
    parser.add_argument("--maxh", type=float, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    import netgen.meshing as ngm
    ngm.SetMessageImportance(0)
    mesh, seconds = (from_step if args.mode == "step" else from_surface)(args.input, args.maxh)
    points, tets, triangles = mesh_arrays(mesh)
    result = {"tets": len(tets), "triangles": triangles, "seconds": seconds}
    if len(tets):
        bl.write_legacy_vtk(args.out, points, tets)
    print("NETGEN_RESULT " + json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
