"""afm-mesh: read a CAD model with the AdvancingFrontMesher plugin and report on it.

Run by pvpython (the build writes a `bin/afm-mesh` wrapper that does so):

    afm-mesh MODEL.igs [--sewing-tolerance T] [--unit MM] [--plugin PATH]

Prints the B-Rep summary (solids, shells, faces, edges, free edges, volume, bounding box,
length unit) and exits non-zero with the reader's message when the file cannot be read.
"""
import argparse
import os
import sys


def parse_args(argv):
    p = argparse.ArgumentParser(prog="afm-mesh", description=__doc__.split("\n\n")[0])
    p.add_argument("model", help="CAD file: .igs/.iges, .stp/.step or .brep")
    p.add_argument("--sewing-tolerance", type=float, default=1e-3,
                   help="largest sewing gap, relative to the bounding-box diagonal (default 1e-3)")
    p.add_argument("--unit", default="",
                   help="output length unit (MM, CM, M, IN, FT, ...); default: the file's unit")
    p.add_argument("--plugin", default=os.environ.get("AFM_PLUGIN", ""),
                   help="path of AdvancingFrontMesher.so (default: $AFM_PLUGIN)")
    return p.parse_args(argv)


class MessageCollector:
    """Keeps the errors and warnings an algorithm reports (builtin session only)."""

    def __init__(self, proxy):
        from paraview.vtk.vtkCommonCore import vtkCommand, VTK_STRING
        from paraview.vtk.util.misc import calldata_type
        self.errors, self.warnings = [], []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, text):
            self.errors.append(text.split("): ", 1)[-1].strip())

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, text):
            self.warnings.append(text.split("): ", 1)[-1].strip())

        algorithm = proxy.GetClientSideObject()
        algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)


def field(fd, name):
    a = fd.GetAbstractArray(name)
    if a is None or a.GetNumberOfTuples() == 0:
        return None
    if a.GetNumberOfComponents() > 1:
        return [a.GetComponent(0, k) for k in range(a.GetNumberOfComponents())]
    return a.GetValue(0)


def main(argv):
    args = parse_args(argv)
    from paraview import simple
    if not args.plugin or not os.path.exists(args.plugin):
        print("afm-mesh: plugin not found (give --plugin or set AFM_PLUGIN)", file=sys.stderr)
        return 2
    simple.LoadPlugin(args.plugin, ns=globals())
    reader = IGESBRepReader(FileName=os.path.abspath(args.model),  # noqa: F821 (from the plugin)
                            SewingTolerance=args.sewing_tolerance, OutputUnit=args.unit)
    messages = MessageCollector(reader)
    reader.UpdatePipeline()
    data = simple.servermanager.Fetch(reader)
    fd = data.GetFieldData() if data is not None else None
    for text in messages.warnings:
        print("warning: " + text, file=sys.stderr)
    if messages.errors or fd is None or fd.GetAbstractArray("BRep") is None:
        print("afm-mesh: " + ("\n".join(messages.errors) or "reading failed"), file=sys.stderr)
        return 1
    b = field(fd, "Bounds")
    unit = field(fd, "LengthUnit")
    print("model        %s" % args.model)
    print("unit         %s (file: %s)" % (unit, field(fd, "FileLengthUnit")))
    print("solids       %d" % field(fd, "NumberOfSolids"))
    print("shells       %d (closed: %d)" % (field(fd, "NumberOfShells"),
                                          field(fd, "NumberOfClosedShells")))
    print("faces        %d" % field(fd, "NumberOfFaces"))
    print("edges        %d (free: %d)" % (field(fd, "NumberOfEdges"),
                                        field(fd, "NumberOfFreeEdges")))
    print("volume       %.6g %s^3" % (field(fd, "Volume"), unit))
    print("bounding box [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] %s" % tuple(b + [unit]))
    sew = field(fd, "SewingToleranceUsed")
    if sew:
        print("sewn at      %.3g %s" % (sew, unit))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
