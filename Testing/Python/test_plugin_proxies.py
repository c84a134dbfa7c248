"""The plugin's three proxies as the GUI sees them: each proxy and each of its properties has a
Documentation element, every property's panel visibility is one ParaView knows, and the input
domains offer the filters only on suitable inputs (B-Rep Surface Mesh on the reader's output,
Advancing Front Tetrahedralize on triangle surfaces, neither on an image)."""
import os

from paraview import simple

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, "cube.igs"))  # noqa: F821
surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821

for proxy in (reader, surface, tets):
    label = proxy.SMProxy.GetXMLLabel()
    doc = proxy.SMProxy.GetDocumentation()
    c.check(doc is not None and (doc.GetDescription() or "").strip() != "",
            "%s has no Documentation" % label)
    names = proxy.ListProperties()
    print("%s: %d properties" % (label, len(names)))
    c.check(len(names) > 0, "%s lists no properties" % label)
    for name in names:
        prop = proxy.GetProperty(name).SMProperty
        doc = prop.GetDocumentation()
        c.check(doc is not None and (doc.GetDescription() or "").strip() != "",
                "%s.%s has no Documentation" % (label, name))
        c.check(prop.GetPanelVisibility() in ("default", "advanced", "never"),
                "%s.%s panel visibility %r" % (label, name, prop.GetPanelVisibility()))
for proxy in (surface, tets):
    c.check(proxy.GetProperty("NumberOfThreads").SMProperty.GetPanelVisibility() == "advanced",
            "%s: NumberOfThreads is not behind the gear" % proxy.SMProxy.GetXMLLabel())


def accepts(filter_proxy, source):
    """What the GUI asks before it enables a filter for the selected source."""
    prop = filter_proxy.GetProperty("Input").SMProperty
    prop.RemoveAllUncheckedProxies()
    prop.AddUncheckedInputConnection(source.SMProxy, 0)
    ok = bool(prop.IsInDomains())
    prop.RemoveAllUncheckedProxies()
    return ok


wavelet = simple.Wavelet()
sphere = simple.Sphere()
expected = {
    (surface, reader): True, (surface, wavelet): False, (surface, sphere): False,
    (surface, tets): False,
    (tets, surface): True, (tets, sphere): True, (tets, reader): False, (tets, wavelet): False,
}
for (filter_proxy, source), want in expected.items():
    got = accepts(filter_proxy, source)
    c.check(got == want, "%s offered on %s: %s, expected %s" % (
        filter_proxy.SMProxy.GetXMLLabel(), source.SMProxy.GetXMLLabel(), got, want))
c.close()
