"""Regenerates solt-kitten.pvsm, the ParaView state of the whole SOLT pipeline on the
bundled kitten (see README, "ParaView GUI"):

    xvfb-run -a pvpython Examples/ParaView/make_state.py build/paraview/lib/paraview-5.11/plugins/SOLTPlugin/SOLTPlugin.so

PLY reader (Testing/Data/kitten.ply) -> SOLT Surface -> Blue Noise Resampler (5,000
blue-noise points, 5 relaxation iterations, seed 1) -> Resampling Metrics (against the
input cloud), shown in a render view (surface and points) beside a spreadsheet of the
metrics. ParaView stores absolute file names; this script rewrites the reader's to
`Testing/Data/kitten.ply`, relative to the repository root, so the state opens from the
repository root as is, and from anywhere with "Search files under specified directory".
"""
import os
import sys

from paraview import simple

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
cloud = os.path.join(root, "Testing", "Data", "kitten.ply")
state = os.path.join(here, "solt-kitten.pvsm")
simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))

reader = simple.PLYReader(registrationName="kitten.ply", FileNames=[cloud])
surface = simple.SOLTSurface(registrationName="SOLT Surface", Input=reader)
points = simple.BlueNoiseResampler(registrationName="Blue Noise Resampler", Input=surface,
                                   SamplingMode="Blue Noise (Target Count)",
                                   TargetNumberOfPoints=5000, RelaxationIterations=5, Seed=1)
metrics = simple.ResamplingMetrics(registrationName="Resampling Metrics", Reference=reader,
                                   Result=points)

layout = simple.CreateLayout("SOLT")
view = simple.CreateView("RenderView")
simple.AssignViewToLayout(view=view, layout=layout, hint=0)
shown = simple.Show(surface, view)
shown.Representation = "Surface"
shown.ColorArrayName = ["POINTS", ""]
shown.DiffuseColor = [0.80, 0.80, 0.85]
dots = simple.Show(points, view)
dots.Representation = "Points"
dots.PointSize = 3.0
dots.ColorArrayName = ["POINTS", ""]
dots.DiffuseColor = [0.85, 0.20, 0.10]
simple.ResetCamera(view)
layout.SplitHorizontal(0, 0.65)
sheet = simple.CreateView("SpreadSheetView")
simple.AssignViewToLayout(view=sheet, layout=layout, hint=2)
simple.Show(metrics, sheet)
simple.SetActiveView(view)
simple.SetActiveSource(points)
simple.SaveState(state)

# Absolute -> repository-relative file name (the only machine-specific string in it).
text = open(state).read()
if cloud not in text:
    sys.exit("error: the reader's file name is not in the saved state")
open(state, "w").write(text.replace(cloud, "Testing/Data/kitten.ply"))
print("wrote", state)
