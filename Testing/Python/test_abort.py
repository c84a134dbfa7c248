"""pvpython: each filter aborted midway (SetAbortExecuteAndUpdateTime from a progress observer, as
VTK's abort protocol has it) leaves an empty output (nothing stale, nothing half made) and no error, and
the next update gives exactly the uninterrupted result."""
import os

from paraview import simple

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
model = os.path.join(T.DATA_DIR, "cylinder_with_holes.igs")


def output(proxy):
    # The algorithm's own output object: the proxy's data information is not refreshed when the
    # test changes the VTK object behind the proxy's back.
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def digest(proxy):
    """Counts and a coordinate checksum of the proxy's output (a dataset or a multiblock)."""
    from paraview.vtk.vtkCommonDataModel import vtkDataObjectTreeIterator, vtkDataSet
    data = output(proxy)
    blocks = [data]
    if not data.IsA("vtkDataSet"):
        it = data.NewTreeIterator()
        it.InitTraversal()
        blocks = []
        while not it.IsDoneWithTraversal():
            blocks.append(it.GetCurrentDataObject())
            it.GoToNextItem()
    points = cells = 0
    total = 0.0
    for block in blocks:
        points += block.GetNumberOfPoints()
        cells += block.GetNumberOfCells()
        for i in range(0, block.GetNumberOfPoints(), 7):
            p = block.GetPoint(i)
            total += p[0] + 2 * p[1] + 3 * p[2]
    return (points, cells, round(total, 9))


class AbortAt:
    """Sets AbortExecute on the algorithm once its progress reaches `fraction`."""

    def __init__(self, proxy, fraction):
        self.algorithm = proxy.GetClientSideObject()
        self.fraction = fraction
        self.fired = False
        self.tag = self.algorithm.AddObserver("ProgressEvent", self)

    def __call__(self, algorithm, event):
        if not self.fired and algorithm.GetProgress() >= self.fraction:
            self.fired = True
            algorithm.SetAbortExecuteAndUpdateTime()

    def remove(self):
        self.algorithm.RemoveObserver(self.tag)
        self.algorithm.SetAbortExecute(0)  # what VTK expects before the next update


def pipeline():
    reader = IGESBRepReader(FileName=model)  # noqa: F821
    surface = BRepSurfaceMesh(Input=reader, ElementSize=2.0)  # noqa: F821
    tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
    return reader, surface, tets


reference = []
for p in pipeline():
    p.UpdatePipeline()
    reference.append(digest(p))
print("uninterrupted:", reference)
for stage, name, fractions in ((0, "reader", (0.1, 0.8)), (1, "surface mesh", (0.1, 0.5)),
                               (2, "tetrahedralize", (0.1, 0.5))):
    for fraction in fractions:
        proxies = pipeline()
        for p in proxies[:stage]:
            p.UpdatePipeline()
        target = proxies[stage]
        msgs = T.Messages(target)
        abort = AbortAt(target, fraction)
        target.UpdatePipeline()
        c.check(abort.fired, "%s: progress never reached %.1f" % (name, fraction))
        cells = output(target).GetNumberOfCells()
        c.check(cells == 0, "%s aborted at %.1f: %d cells left in the output" % (name, fraction, cells))
        c.check(not msgs.errors, "%s aborted: errors %s" % (name, msgs.errors))
        abort.remove()
        # An abort changes no property, so the proxy must be told to run again (as any change
        # in the GUI would); the filter itself keeps no state from the aborted run.
        target.MarkModified(target)
        target.UpdatePipeline()
        again = digest(target)
        c.check(again == reference[stage], "%s: after abort at %.1f the rerun gives %s, uninterrupted %s"
                % (name, fraction, again, reference[stage]))
        print("%s: aborted at %.1f, rerun %s" % (name, fraction, again))
        for p in reversed(proxies):
            simple.Delete(p)
c.close()
