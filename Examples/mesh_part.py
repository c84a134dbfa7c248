"""Example pvpython script: mesh a CAD part into 10-node tetrahedra and look at their quality.

    pvpython Examples/mesh_part.py Data/connecting_rod.igs rod.vtu [element size]

The plugin is found from $AFM_PLUGIN or the build tree next to this file (build/lib/...)."""
import glob
import os
import sys

from paraview.simple import LoadPlugin, OutputPort, SaveData, servermanager

here = os.path.dirname(os.path.abspath(__file__))
plugin = os.environ.get("AFM_PLUGIN") or next(iter(glob.glob(os.path.join(
    here, "..", "build", "lib", "paraview-*", "plugins", "AdvancingFrontMesher",
    "AdvancingFrontMesher.so"))), None)
if len(sys.argv) < 3 or not plugin:
    sys.exit(__doc__ if len(sys.argv) < 3 else "AdvancingFrontMesher.so not found: set AFM_PLUGIN")
LoadPlugin(plugin, ns=globals())  # defines IGESBRepReader, BRepSurfaceMesh, ...

part = IGESBRepReader(FileName=sys.argv[1])  # noqa: F821
# 6-node triangles with mid-nodes on the geometry
surface = BRepSurfaceMesh(Input=part, Order=2)  # noqa: F821
if len(sys.argv) > 3:
    surface.ElementSize = float(sys.argv[3])
mesh = AdvancingFrontTetrahedralize(Input=surface, Optimize=1)  # noqa: F821
mesh.UpdatePipeline()

brep = servermanager.Fetch(part).GetFieldData()
print("solids %d, faces %d, volume %.6g" % (brep.GetArray("NumberOfSolids").GetValue(0),
                                            brep.GetArray("NumberOfFaces").GetValue(0),
                                            brep.GetArray("Volume").GetValue(0)))
summary = servermanager.Fetch(mesh).GetFieldData()
for name in ("NumberOfElements", "MinNormalizedRadiusRatio", "MeanNormalizedRadiusRatio",
             "FractionNormalizedRadiusRatioAtLeast0.8", "SmallestDihedralAngle"):
    print("%-40s %.4g" % (name, summary.GetArray(name).GetValue(0)))
histogram = servermanager.Fetch(mesh, idx=1)
for row in range(histogram.GetNumberOfRows()):
    print("S %.1f-%.1f %8d" % (histogram.GetValueByName(row, "BinStart").ToDouble(),
                               histogram.GetValueByName(row, "BinEnd").ToDouble(),
                               histogram.GetValueByName(row, "Count").ToInt()))
# DataMode Binary: inline base64, which every VTK reader of this ParaView can read back.
SaveData(sys.argv[2], proxy=OutputPort(mesh, 0), DataMode="Binary")
print("wrote " + sys.argv[2])
