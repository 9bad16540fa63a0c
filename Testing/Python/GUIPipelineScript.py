"""Runs inside the ParaView GUI (`paraview --script=GUIPipelineScript.py --exit`), driven by
TestGUIPipeline.py: the SOLT plugin must already be loaded (PV_PLUGIN_PATH, as a user's
startup would load it); builds PLY reader -> SOLT Surface -> Blue Noise Resampler on the
bundled kitten, renders at a fixed size and saves a screenshot. What it saw goes to a JSON
status file, since the GUI's exit status does not report script errors.

Environment: SOLT_DATA_DIR (Testing/Data), SOLT_GUI_OUTPUT (screenshot .png; the status
is written next to it as .json).
"""
import json
import os
import traceback

shot = os.environ["SOLT_GUI_OUTPUT"]
status = {"plugin_loaded": False, "screenshot": False}
try:
    import paraview.simple as simple
    from paraview import servermanager

    pxm = servermanager.ProxyManager()
    status["plugin_loaded"] = all(pxm.GetPrototypeProxy("filters", name) is not None
                                  for name in ("SOLTSurface", "BlueNoiseResampler",
                                               "ResamplingMetrics"))

    status["simple_functions"] = all(hasattr(simple, name) for name in
                                     ("SOLTSurface", "BlueNoiseResampler", "ResamplingMetrics"))
    reader = simple.PLYReader(FileNames=[os.path.join(os.environ["SOLT_DATA_DIR"], "kitten.ply")])
    surface = simple.SOLTSurface(Input=reader)
    points = simple.BlueNoiseResampler(Input=surface, TargetNumberOfPoints=4000,
                                       RelaxationIterations=5, Seed=1)
    points.UpdatePipeline()
    status["surface_triangles"] = surface.GetDataInformation().GetNumberOfCells()
    status["points"] = points.GetDataInformation().GetNumberOfPoints()

    view = simple.GetActiveViewOrCreate("RenderView")
    view.ViewSize = [480, 400]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    shown = simple.Show(surface, view)
    shown.Representation = "Surface"
    shown.ColorArrayName = ["POINTS", ""]
    shown.DiffuseColor = [0.80, 0.80, 0.85]
    shown.AmbientColor = [0.80, 0.80, 0.85]
    dots = simple.Show(points, view)
    dots.Representation = "Points"
    dots.PointSize = 2.0
    dots.ColorArrayName = ["POINTS", ""]
    dots.DiffuseColor = [0.85, 0.20, 0.10]
    dots.AmbientColor = [0.85, 0.20, 0.10]
    # A fixed camera (not ResetCamera's, which follows the view's aspect) on the kitten.
    bounds = reader.GetDataInformation().GetBounds()
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    size = max(bounds[2 * i + 1] - bounds[2 * i] for i in range(3))
    view.CameraFocalPoint = center
    view.CameraPosition = [center[0] - 1.2 * size, center[1] + 0.6 * size, center[2] + 1.6 * size]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    simple.Render(view)
    simple.SaveScreenshot(shot, view, ImageResolution=[480, 400], TransparentBackground=0)
    status["screenshot"] = os.path.isfile(shot)
except Exception:  # reported through the status file
    status["error"] = traceback.format_exc()
with open(os.path.splitext(shot)[0] + ".json", "w") as out:
    json.dump(status, out, indent=1)
