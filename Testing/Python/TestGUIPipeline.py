"""GUI test: the ParaView application under Xvfb loads the SOLT plugin from PV_PLUGIN_PATH,
runs GUIPipelineScript.py (PLY reader -> SOLT Surface -> Blue Noise Resampler on the
bundled kitten, rendered at 480x400), and its screenshot is compared with
Data/Baseline/<name>.png by vtkTesting (threshold 0.15, as the C++ image tests). On failure
the screenshot and the difference image stay in OUTPUT_DIR (<name>.png, <name>.diff.png).
SOLT_UPDATE_BASELINES=1 rewrites the baseline; a missing baseline is written and fails.

    pvpython TestGUIPipeline.py PARAVIEW XVFB_RUN PLUGIN_DIR DATA_DIR OUTPUT_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import time

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

paraview, xvfb_run, plugin_dir, data, output = sys.argv[1:6]
data, output = os.path.abspath(data), os.path.abspath(output)  # vtkTesting needs absolute paths
name = "TestGUIPipelineKitten"
here = os.path.dirname(os.path.abspath(__file__))
baseline = os.path.join(data, "Baseline", name + ".png")
os.makedirs(output, exist_ok=True)
shot = os.path.join(output, "gui-" + name + ".png")
for stale in (shot, os.path.splitext(shot)[0] + ".json"):
    if os.path.exists(stale):
        os.remove(stale)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir, SOLT_DATA_DIR=data, SOLT_GUI_OUTPUT=shot)
# pvpython's MPI singleton variables must not reach the GUI (it would join this job).
env = {k: v for k, v in env.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
# Tried up to three times, from displays :70, :75, :80 after pauses of 0, 5 and 15 s, when
# the X connection itself failed (as Scripts/xvfb_retry.sh does for the other X tests).
for attempt, pause in enumerate((0, 5, 15)):
    time.sleep(pause)
    command = [xvfb_run, "-a", "-n", str(70 + 5 * attempt), "-s", "-screen 0 1280x1024x24",
               paraview, "--dr", "--script=" + os.path.join(here, "GUIPipelineScript.py"),
               "--exit"]
    print(" ".join(command), flush=True)
    run = subprocess.run(command, env=env, capture_output=True, text=True, timeout=240)
    if run.returncode == 0 or not any(
            sign in run.stdout + run.stderr
            for sign in ("bad X server connection", "annot open display", "Xvfb failed to start")):
        break
    print("the X connection failed on display :%d (attempt %d of 3)" % (70 + 5 * attempt, attempt + 1))
check(run.returncode == 0, "paraview exits with 0 (got %d)" % run.returncode)
status_file = os.path.splitext(shot)[0] + ".json"
status = json.load(open(status_file)) if os.path.isfile(status_file) else {}
if not status:
    print(run.stdout[-3000:] + run.stderr[-3000:])
check(bool(status), "the GUI ran the script")
check(status.get("plugin_loaded") is True, "the GUI loaded SOLTPlugin from PV_PLUGIN_PATH")
check(status.get("simple_functions") is True,
      "paraview.simple offers SOLTSurface, BlueNoiseResampler, ResamplingMetrics")
check("error" not in status, "the pipeline script ran without error %s" % status.get("error", ""))
check(status.get("points") == 4000, "Blue Noise Resampler gave 4000 points (%s)" % status.get("points"))
check((status.get("surface_triangles") or 0) > 9000,
      "SOLT Surface triangulated the kitten (%s triangles)" % status.get("surface_triangles"))
check(status.get("screenshot") is True and os.path.isfile(shot), "screenshot saved")

if os.path.isfile(shot):
    update = os.environ.get("SOLT_UPDATE_BASELINES") == "1"
    if update or not os.path.isfile(baseline):
        shutil.copy(shot, baseline)
        check(update, "baseline %s %s" % ("written:" if update else "missing, written:", baseline))
    else:
        reader = vtkPNGReader()
        reader.SetFileName(shot)
        testing = vtkTesting()
        for arg in ("-V", baseline, "-T", output):
            testing.AddArgument(arg)
        result = testing.RegressionTest(reader, 0.15)
        check(result == vtkTesting.PASSED,
              "image %s: difference %g (threshold 0.15)%s" % (
                  name, testing.GetImageDifference(),
                  "" if result == vtkTesting.PASSED else
                  "; screenshot and difference image kept in %s (%s.png, %s.diff.png)"
                  % (output, name, name)))

finish()
