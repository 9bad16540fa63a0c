"""Loads Examples/ParaView/solt-kitten.pvsm as a user would (plugin loaded first) and checks
that the whole pipeline updates: once from the repository root with the file names of the
state (they are relative to it), once from elsewhere with LoadState's data_directory
(the GUI's "Search files under specified directory").

    xvfb-run pvpython TestStateFile.py PLUGIN.so SOURCE_DIR root|relocated
"""
import os
import sys

from paraview import servermanager, simple

plugin, source, how = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
state = os.path.join(source, "Examples", "ParaView", "solt-kitten.pvsm")
data = os.path.join(source, "Testing", "Data")
simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

text = open(state).read()
check(os.path.abspath(source) not in text and "/home/" not in text and "/tmp/" not in text,
      "the state holds no absolute path of this machine")
if how == "root":
    os.chdir(source)
    simple.LoadState(state)
else:
    os.chdir(os.path.join(source, "Examples"))  # Testing/Data/kitten.ply is not here
    simple.LoadState(state, data_directory=data)

names = ("kitten.ply", "SOLT Surface", "Blue Noise Resampler", "Resampling Metrics")
proxies = {name: simple.FindSource(name) for name in names}
check(all(proxies.values()), "the state defines %s" % ", ".join(names))
if all(proxies.values()):
    reader = proxies["kitten.ply"]
    check(os.path.isfile(reader.FileNames[0]), "the reader found its cloud (%s)" % reader.FileNames[0])
    points = proxies["Blue Noise Resampler"]
    points.UpdatePipeline()
    check(points.GetDataInformation().GetNumberOfPoints() == 5000, "5000 resampled points")
    surface = proxies["SOLT Surface"]
    check(surface.GetDataInformation().GetNumberOfCells() > 9000,
          "SOLT Surface: %d triangles" % surface.GetDataInformation().GetNumberOfCells())
    table = servermanager.Fetch(proxies["Resampling Metrics"])
    check(table.GetNumberOfRows() == 1 and table.GetColumnByName("Uniformity").GetValue(0) > 85.0,
          "metrics table: uniformity %.1f%%" % table.GetColumnByName("Uniformity").GetValue(0))
    views = [v.GetXMLName() for v in simple.GetViews()]
    check("RenderView" in views and "SpreadSheetView" in views, "render and spreadsheet views %s" % views)

finish()
