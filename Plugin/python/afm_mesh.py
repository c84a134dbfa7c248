"""afm-mesh: mesh a CAD model into tetrahedra with the AdvancingFrontMesher plugin.

Run by pvpython (the build writes a `bin/afm-mesh` wrapper that does so):

    afm-mesh MODEL.igs [-o MESH.vtu] [--element-size H] [--order 1|2] [...]

Reads the model (IGES, STEP or BRep), meshes its faces (B-Rep Surface Mesh), fills every solid
with tetrahedra (Advancing Front Tetrahedralize), writes the mesh in any format ParaView writes
by extension (.vtu, .vtk, .e/.exo, ...; .inp for CalculiX/Abaqus and .msh for Gmsh, with groups
per solid and per B-Rep face) and prints the B-Rep summary and a quality report.
With --summary-only it only reads the model and prints the B-Rep summary. On failure it exits
non-zero with the message and writes nothing.
"""
import argparse
import os
import sys
import time

EXODUS_EXTENSIONS = (".e", ".exo", ".ex2", ".g", ".gen")
VTK_EXTENSIONS = (".vtu", ".vtk")
# The plugin's writers (IO/SolverFormats): CalculiX/Abaqus input and Gmsh MSH 4.1.
SOLVER_WRITERS = {".inp": "CalculiXInpWriter", ".msh": "GmshMeshWriter"}
# Not MED or Nastran: meshio 5.0 (Debian's python3-meshio 7.0.0) writes MED tets in VTK's node
# order, inverted for MED, and fails on negative coordinates in Nastran GRID cards (see README).
OUTPUT_EXTENSIONS = VTK_EXTENSIONS + EXODUS_EXTENSIONS + tuple(SOLVER_WRITERS)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="afm-mesh", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("model", help="CAD file: .igs/.iges, .stp/.step or .brep")
    p.add_argument("-o", "--output", default="",
                   help="mesh file to write; the extension picks the format (%s)"
                   % ", ".join(OUTPUT_EXTENSIONS))
    p.add_argument("--element-size", type=float, default=0.0,
                   help="target element size in the output length unit (--unit; by default the "
                   "file's); 0 = 1/20 of the bounding-box diagonal")
    p.add_argument("--face-size", action="append", default=[], metavar="ID=SIZE",
                   help="the largest edge length on face ID (the reader's FaceId); repeatable")
    p.add_argument("--min-element-size", type=float, default=0.0,
                   help="smallest size curvature refinement may ask for; 0 = element size / 100 "
                        "(in a solid smaller than that, 1/100 of its diagonal)")
    p.add_argument("--curvature-elements", type=float, default=12.0,
                   help="elements per full turn of curvature (0 = off)")
    p.add_argument("--growth-rate", type=float, default=None,
                   help="largest ratio of neighbouring triangle sizes on the surface (default: the "
                   "B-Rep Surface Mesh filter's, 1.3)")
    p.add_argument("--elements-across-thickness", type=int, default=None,
                   help="proximity sizing: elements across a thin wall (and elements as wide as a "
                   "narrow gap between a face's boundary curves), 0 = off (default: the B-Rep "
                   "Surface Mesh filter's, 2)")
    p.add_argument("--volume-growth-rate", type=float, default=None,
                   help="largest ratio of neighbouring tetrahedron sizes inside (default: the "
                   "Advancing Front Tetrahedralize filter's, 1.2)")
    p.add_argument("--order", type=int, choices=(1, 2), default=2,
                   help="1: 4-node tetrahedra, 2: 10-node tetrahedra with curved boundary mid-nodes")
    p.add_argument("--no-optimize", action="store_true",
                   help="skip the optimization (smoothing and swaps) after the advancing front")
    p.add_argument("--sewing-tolerance", type=float, default=1e-3,
                   help="largest sewing gap, relative to the bounding-box diagonal")
    p.add_argument("--unit", default="",
                   help="output length unit (MM, CM, M, IN, FT, ...); default: the file's unit")
    p.add_argument("--summary-only", action="store_true",
                   help="only read the model and print its B-Rep summary")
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

    def clear(self):
        del self.errors[:]
        del self.warnings[:]


class Progress:
    """A one-line progress display on a terminal (nothing when output is redirected)."""

    def __init__(self, proxy, label):
        from paraview.vtk.vtkCommonCore import vtkCommand
        self.label = label
        # pvpython replaces sys.stderr by a capture object that is never a terminal: write to the
        # process's own standard error.
        self.stream = sys.__stderr__ if os.isatty(2) else None
        proxy.GetClientSideObject().AddObserver(vtkCommand.ProgressEvent, self.update)

    def update(self, algorithm, event):
        if self.stream:
            self.stream.write("\r%-28s %3d%%" % (self.label, int(100 * algorithm.GetProgress())))
            self.stream.flush()

    def done(self):
        if self.stream:
            self.stream.write("\r%-28s done\n" % self.label)
            self.stream.flush()


def field(data, name):
    a = data.GetFieldData().GetAbstractArray(name)
    if a is None or a.GetNumberOfTuples() == 0:
        return None
    if a.GetNumberOfComponents() > 1:
        return [a.GetComponent(0, k) for k in range(a.GetNumberOfComponents())]
    return a.GetValue(0)


def run_stage(proxy, label, messages):
    progress = Progress(proxy, label)
    start = time.time()
    proxy.UpdatePipeline()
    progress.done()
    for text in messages.warnings:
        print("warning: " + text, file=sys.stderr)
    del messages.warnings[:]
    return time.time() - start


def fail(messages, what):
    print("afm-mesh: " + ("\n".join(messages.errors) or what), file=sys.stderr)
    return 1


def print_summary(model, fd_owner):
    unit = field(fd_owner, "LengthUnit")
    print("model        %s" % model)
    print("unit         %s (file: %s)" % (unit, field(fd_owner, "FileLengthUnit")))
    print("solids       %d" % field(fd_owner, "NumberOfSolids"))
    print("shells       %d (closed: %d)" % (field(fd_owner, "NumberOfShells"),
                                          field(fd_owner, "NumberOfClosedShells")))
    print("faces        %d" % field(fd_owner, "NumberOfFaces"))
    print("edges        %d (free: %d)" % (field(fd_owner, "NumberOfEdges"),
                                        field(fd_owner, "NumberOfFreeEdges")))
    print("volume       %.6g %s^3" % (field(fd_owner, "Volume"), unit))
    print("bounding box [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] %s"
          % tuple(field(fd_owner, "Bounds") + [unit]))
    sew = field(fd_owner, "SewingToleranceUsed")
    if sew:
        print("sewn at      %.3g %s" % (sew, unit))


def write_exodus(mesh, path):
    """The mesh as Exodus II with one element block per solid (block id SolidId + 1: Exodus ids
    are positive). ParaView 5.11's writer factory does not offer its Exodus writer for these
    extensions, and its proxy has no block-id array property: VTK's writer is used directly."""
    from paraview.vtk.vtkCommonDataModel import vtkUnstructuredGrid
    from paraview.vtk.vtkCommonCore import vtkIntArray
    from paraview.vtk.vtkIOExodus import vtkExodusIIWriter
    grid = vtkUnstructuredGrid()
    grid.ShallowCopy(mesh)
    solid = grid.GetCellData().GetArray("SolidId")
    blocks = vtkIntArray()
    blocks.SetName("ObjectId")
    blocks.SetNumberOfTuples(grid.GetNumberOfCells())
    for cell in range(grid.GetNumberOfCells()):
        blocks.SetValue(cell, int(solid.GetValue(cell)) + 1)
    grid.GetCellData().AddArray(blocks)
    writer = vtkExodusIIWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetBlockIdArrayName("ObjectId")
    writer.WriteAllTimeStepsOff()
    if not writer.Write():
        raise RuntimeError("the Exodus writer failed")


def print_statistics(mesh):
    """What made the elements: operators (of the final mesh), the advancing front's check levels,
    recoveries and fallback runs."""
    fd = mesh.GetFieldData()
    names, per_operator = fd.GetAbstractArray("OperatorNames"), fd.GetArray("ElementsPerOperator")
    levels = fd.GetArray("ElementsPerCheckLevel")
    if names is None or per_operator is None or levels is None:
        return
    total = max(1, sum(per_operator.GetValue(i) for i in range(per_operator.GetNumberOfTuples())))
    print("operators    " + ", ".join(
        "%s %.1f%%" % (names.GetValue(i), 100.0 * per_operator.GetValue(i) / total)
        for i in range(per_operator.GetNumberOfTuples()) if per_operator.GetValue(i)))
    built = max(1, sum(levels.GetValue(i) for i in range(levels.GetNumberOfTuples())))
    print("check levels " + ", ".join(
        "%d: %.1f%%" % (i, 100.0 * levels.GetValue(i) / built)
        for i in range(levels.GetNumberOfTuples())) + " of the elements the front built")
    print("recoveries   %d, fallback runs %d, %d front steps"
          % (field(mesh, "Recoveries"), field(mesh, "FallbackRuns"),
             field(mesh, "AdvancingFrontSteps")))
    if field(mesh, "ElementsInBoxes"):
        print("in boxes     %d elements built in boxes on several threads"
              % field(mesh, "ElementsInBoxes"))


def print_quality(mesh, histogram, surface, seconds):
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    n = int(field(mesh, "NumberOfElements"))
    print("surface      %d triangles (element size %.4g), %.2f s"
          % (surface.GetNumberOfCells(), field(surface, "ElementSizeUsed"), seconds[0]))
    order = 10 if mesh.GetNumberOfCells() and mesh.GetCellType(0) == 24 else 4
    print("volume mesh  %d tetrahedra (%d-node), %d nodes, %.2f s"
          % (n, order, mesh.GetNumberOfPoints(), seconds[1]))
    print("quality S=3r/R  min %.3f  mean %.3f  S>=0.8 %.1f%%"
          % (field(mesh, "MinNormalizedRadiusRatio"), field(mesh, "MeanNormalizedRadiusRatio"),
             100 * field(mesh, "FractionNormalizedRadiusRatioAtLeast0.8")))
    print("dihedral angles  min %.2f deg" % field(mesh, "SmallestDihedralAngle"))
    sj = mesh.GetCellData().GetArray("ScaledJacobian")
    if sj is not None and n:
        values = vtk_to_numpy(sj)
        print("scaled Jacobian  min %.3f  (%d elements <= 0)" % (values.min(), int((values <= 0).sum())))
    print_statistics(mesh)
    counts = [histogram.GetColumnByName("Count").GetValue(i) for i in range(10)]
    print("histogram of S:")
    for i, count in enumerate(counts):
        bar = "#" * int(round(50.0 * count / max(1, max(counts))))
        print("  %.1f-%.1f %8d %s" % (0.1 * i, 0.1 * (i + 1), count, bar))


def write_solver_format(simple, tets, path, writer_name):
    """Writes port 0 of `tets` with one of the plugin's writers; returns its error text, if any."""
    writer = simple.CreateWriter(path, simple.OutputPort(tets, 0))
    if writer.GetXMLName() != writer_name:
        simple.Delete(writer)
        return "ParaView picked %s for %s, not %s" % (writer.GetXMLName(), path, writer_name)
    messages = MessageCollector(writer)
    writer.UpdatePipeline()
    simple.Delete(writer)
    return "\n".join(messages.errors)


def main(argv):
    args = parse_args(argv)
    if args.output and os.path.splitext(args.output)[1].lower() not in OUTPUT_EXTENSIONS:
        print("afm-mesh: cannot write %s: '%s' is not an output format afm-mesh writes; use one of %s"
              % (args.output, os.path.splitext(args.output)[1] or "(no extension)",
                 ", ".join(OUTPUT_EXTENSIONS)), file=sys.stderr)
        return 2
    for option, value, least in (("--element-size", args.element_size, 0.0),
                                 ("--min-element-size", args.min_element_size, 0.0),
                                 ("--curvature-elements", args.curvature_elements, 0.0),
                                 ("--sewing-tolerance", args.sewing_tolerance, 1e-9)):
        if not value >= least:  # also NaN
            print("afm-mesh: %s must be at least %g (got %g)" % (option, least, value),
                  file=sys.stderr)
            return 2
    if args.elements_across_thickness is not None and not 0 <= args.elements_across_thickness <= 20:
        print("afm-mesh: --elements-across-thickness must be between 0 and 20 (got %d)"
              % args.elements_across_thickness, file=sys.stderr)
        return 2
    for option, value in (("--growth-rate", args.growth_rate),
                          ("--volume-growth-rate", args.volume_growth_rate)):
        if value is not None and not value > 1.0:
            print("afm-mesh: %s must be greater than 1 (got %g)" % (option, value),
                  file=sys.stderr)
            return 2
    face_sizes = []
    for text in args.face_size:
        face, _, size = text.partition("=")
        try:
            face_sizes += [int(face), float(size)]
        except ValueError:
            face_sizes = None
        if face_sizes is None or not int(face) >= 0 or not float(size) > 0:
            print("afm-mesh: --face-size %s: expected ID=SIZE with a FaceId >= 0 and a size > 0"
                  % text, file=sys.stderr)
            return 2
    if not os.path.isfile(args.model):
        print("afm-mesh: %s: the file does not exist or is not a file" % args.model, file=sys.stderr)
        return 2
    from paraview import simple
    if not args.plugin or not os.path.exists(args.plugin):
        print("afm-mesh: plugin not found (give --plugin or set AFM_PLUGIN)", file=sys.stderr)
        return 2
    simple.LoadPlugin(args.plugin, ns=globals())
    # Nothing is drawn here: no display tessellation (the meshers use the exact shape).
    reader = IGESBRepReader(FileName=os.path.abspath(args.model),  # noqa: F821 (from the plugin)
                            SewingTolerance=args.sewing_tolerance, OutputUnit=args.unit,
                            DisplayTessellation=0)
    messages = MessageCollector(reader)
    run_stage(reader, "reading", messages)
    data = simple.servermanager.Fetch(reader)
    if messages.errors or data is None or field(data, "BRep") is None:
        return fail(messages, "reading failed")
    print_summary(args.model, data)
    if args.summary_only:
        return 0
    if field(data, "NumberOfSolids") == 0:
        print("afm-mesh: %s has no closed solid to fill with tetrahedra (%d free edges)"
              % (args.model, field(data, "NumberOfFreeEdges")), file=sys.stderr)
        return 1

    surface = BRepSurfaceMesh(Input=reader, Order=args.order,  # noqa: F821
                              ElementSize=args.element_size,
                              MinElementSize=args.min_element_size,
                              CurvatureElements=args.curvature_elements)
    if args.growth_rate is not None:
        surface.GrowthRate = args.growth_rate
    if args.elements_across_thickness is not None:
        surface.ElementsAcrossThickness = args.elements_across_thickness
    surface.FaceSizes = face_sizes
    surface_messages = MessageCollector(surface)
    t_surface = run_stage(surface, "surface mesh", surface_messages)
    if surface_messages.errors:
        return fail(surface_messages, "surface meshing failed")
    tets = AdvancingFrontTetrahedralize(Input=surface,  # noqa: F821
                                        Optimize=0 if args.no_optimize else 1)
    if args.volume_growth_rate is not None:
        tets.GrowthRate = args.volume_growth_rate
    tet_messages = MessageCollector(tets)
    t_volume = run_stage(tets, "volume mesh", tet_messages)
    if tet_messages.errors:
        return fail(tet_messages, "tetrahedralization failed")
    mesh = simple.servermanager.Fetch(tets)
    histogram = simple.servermanager.Fetch(tets, idx=1)
    print_quality(mesh, histogram, simple.servermanager.Fetch(surface), (t_surface, t_volume))

    if args.output:
        # Write next to the target, then rename: a failed write leaves no half-written mesh.
        out = os.path.abspath(args.output)
        base, ext = os.path.splitext(out)
        partial = base + ".partial" + ext
        # VTK XML files get inline base64 data: VTK 9.2 cannot read raw appended data back with
        # the expat of an up-to-date bookworm (2.5.0-1+deb12u5).
        options = {"DataMode": "Binary"} if ext.lower() == ".vtu" else {}
        try:
            if ext.lower() in SOLVER_WRITERS:
                error = write_solver_format(simple, tets, partial, SOLVER_WRITERS[ext.lower()])
                if error:
                    raise RuntimeError(error)
            elif ext.lower() in EXODUS_EXTENSIONS:
                write_exodus(mesh, partial)
            else:
                simple.SaveData(partial, proxy=simple.OutputPort(tets, 0), **options)
        except Exception as error:  # noqa: BLE001 (report whatever the writer raised)
            if os.path.exists(partial):
                os.remove(partial)
            print("afm-mesh: cannot write %s: %s" % (out, error), file=sys.stderr)
            return 1
        if not os.path.exists(partial):
            print("afm-mesh: cannot write %s (no writer for '%s'?)" % (out, ext), file=sys.stderr)
            return 1
        os.replace(partial, out)
        print("wrote        %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
