"""Runs Examples/Python/batch_resample.py on a folder of bundled clouds and checks what it
promises: exit status 0, a PLY and a VTP per cloud, a metrics CSV row per cloud, no VTK
error in the log. `mpi` runs it under `mpirun -np 2 pvbatch` (the ranks resample the
cloud together to the exact target); `serial` under pvpython with a spacing instead of a count.

    python3 TestBatchResample.py mpi|serial PVBATCH_OR_PVPYTHON PLUGIN.so SOURCE_DIR WORK_DIR
"""
import csv
import os
import shutil
import subprocess
import sys

mode, program, plugin, source, work = sys.argv[1:6]
data = os.path.join(source, "Testing", "Data")
script = os.path.join(source, "Examples", "Python", "batch_resample.py")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

shutil.rmtree(work, ignore_errors=True)
inputs, outputs = os.path.join(work, "clouds"), os.path.join(work, "resampled")
os.makedirs(inputs)
clouds = {"kitten": 5210, "fandisk": 6475}
for name in clouds:
    shutil.copy(os.path.join(data, name + ".ply"), inputs)
with open(os.path.join(inputs, "notes.txt"), "w") as out:  # not a cloud: ignored
    out.write("not a point cloud\n")

target = 3001
if mode == "mpi":
    command = [os.environ.get("SOLT_MPIRUN", "mpirun"), "--allow-run-as-root", "--oversubscribe", "-np", "2", program,
               script, inputs, outputs, "--plugin", plugin, "--target", str(target)]
    ranks = 2
else:
    command = [program, script, inputs, outputs, "--plugin", plugin, "--spacing", "2%",
               "--format", "ply,vtp"]
    ranks = 1
print(" ".join(command), flush=True)
# pvpython (which runs this driver) initialises MPI as a singleton: its OpenMPI/PMIx
# variables must not reach the child mpirun, which would take itself for a nested job.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
run = subprocess.run(command, capture_output=True, text=True, timeout=300, env=env)
log = run.stdout + run.stderr
print(log)
check(run.returncode == 0, "exit status 0 (got %d)" % run.returncode)
errors = [line for line in log.splitlines() if "ERR|" in line or "Traceback" in line]
check(not errors, "no VTK error or Python traceback in the log %s" % errors[:3])
progress = [line for line in run.stdout.splitlines() if line.startswith("[")]
check(len(progress) == 2, "one progress line per cloud (%d)" % len(progress))

rows = []
csv_path = os.path.join(outputs, "metrics.csv")
if os.path.isfile(csv_path):
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
check(sorted(r["file"] for r in rows) == ["fandisk.ply", "kitten.ply"], "a CSV row per cloud")
for row in rows:
    name = row["file"][:-4]
    n = int(row["output_points"])
    check(int(row["input_points"]) == clouds[name], "%s: input count %s" % (name, row["input_points"]))
    check(int(row["ranks"]) == ranks, "%s: ran on %d rank(s)" % (name, ranks))
    # A mesh resamples its own triangles on one rank, its SOLT on several (by default).
    expected = "input" if name == "fandisk" and mode != "mpi" else "solt"
    check(row["surface_from"] == expected, "%s: surface %s (%s expected)"
          % (name, row["surface_from"], expected))
    if mode == "mpi":
        # The piece-aware resampler: the whole cloud's target, exactly.
        check(n == target, "%s: the ranks resampled the cloud to the target (%d points)" % (name, n))
    else:
        check(300 < n < 3000, "%s: %d points at 2%% spacing" % (name, n))
        check(float(row["MinNearestNeighborPercent"]) >= 2.0 * 0.999,
              "%s: no two points closer than the spacing (min %.3f%%)"
              % (name, float(row["MinNearestNeighborPercent"])))
    check(float(row["ChamferDistancePercent"]) < 2.0 and float(row["Uniformity"]) > 80.0,
          "%s: Chamfer %.3f%%, uniformity %.1f%%" % (name, float(row["ChamferDistancePercent"]),
                                                   float(row["Uniformity"])))
    ply = os.path.join(outputs, name + "-resampled.ply")
    vtp = os.path.join(outputs, name + "-resampled.vtp")
    header = open(ply, "rb").read(400).split(b"end_header")[0].decode() if os.path.isfile(ply) else ""
    check("element vertex %d" % n in header and "property float nx" in header,
          "%s: PLY with %d vertices and normals" % (name, n))
    body = open(vtp).read(2000) if os.path.isfile(vtp) else ""
    check('NumberOfPoints="%d"' % n in body and "appended" not in body.lower(),
          "%s: VTP with %d points, inline binary" % (name, n))

finish()
