"""How a benchmark worker (one subprocess per method family and data set) talks to the
driver, and how it measures its peak memory.

A worker is started as `INTERPRETER worker.py JOB.json` (one positional argument, so
pvpython's own option parser never sees ours). JOB.json holds `input` (the PLY cloud),
`out_dir`, `targets` (output point counts) and method parameters. For every finished row
the worker prints one line `ROW {json}` on stdout, as soon as the row is done, so rows
finished before the driver's time cap kills the worker are kept. Fields of a row:
`method`, `target`, `status` ("ok" or "not applicable: ..."), `output` (PLY of the points
to measure), `n_out`, `stages` ({name: seconds}; names with a dot are sub-stages, already
counted in their parent), `shared_stages` (the stages computed once and counted in every
row of this worker), `total_s` (sum of top-level stages), `peak_bytes`, `params`,
`needs_normals` (true when normal estimation + orientation are included in the time),
`base_bytes` (the worker's resident set before it read the input: interpreter and
libraries, to subtract from the peak when comparing algorithms alone).

Peak memory: Linux's VmHWM (peak resident set) of the worker. Before each row's own
stage the high-water mark is reset (`echo 5 > /proc/self/clear_refs`, Linux >= 4.0), so
a row's peak is max(peak of the shared stages, peak during the row); that peak includes
the interpreter and the input cloud, as a user's process would. Where the reset is not
permitted the peak is the worker's running maximum and the row says so
(`peak_scope: "process"`).
"""
import json
import sys


def read_job():
    with open(sys.argv[1]) as f:
        return json.load(f)


def reset_peak():
    """Resets VmHWM to the current RSS; False where the kernel refuses."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _status_bytes(key):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key):
                return int(line.split()[1]) * 1024
    return 0


def peak_bytes():
    return _status_bytes("VmHWM:")


class RowEmitter:
    """Accumulates shared stages and emits rows on stdout."""

    def __init__(self):
        """Create it once the interpreter and libraries are loaded, before the input:
        its resident set then is the row's `base_bytes` (what no algorithm allocated)."""
        self.shared = {}
        self.shared_peak = 0
        self.base_bytes = _status_bytes("VmRSS:")

    def add_shared(self, stages):
        self.shared.update(stages)
        self.shared_peak = max(self.shared_peak, peak_bytes())

    def begin_row(self):
        """Call right before a row's own stage; returns the peak scope of the row."""
        self.shared_peak = max(self.shared_peak, peak_bytes())
        return "row" if reset_peak() else "process"

    def emit(self, method, target, stages, output=None, n_out=0, params=None,
             needs_normals=False, status="ok", peak_scope="row", note=None):
        all_stages = dict(self.shared)
        all_stages.update(stages)
        total = sum(v for k, v in all_stages.items() if "." not in k)
        row = {"method": method, "target": int(target), "status": status,
               "output": output, "n_out": int(n_out), "stages": all_stages,
               "shared_stages": sorted(self.shared), "total_s": total,
               "peak_bytes": max(self.shared_peak, peak_bytes()) if status == "ok" else None,
               "base_bytes": self.base_bytes, "peak_scope": peak_scope, "params": params or {},
               "needs_normals": bool(needs_normals)}
        if note:
            row["note"] = note
        sys.stdout.write("ROW " + json.dumps(row) + "\n")
        sys.stdout.flush()


def not_applicable(emitter, method, target, reason, params=None, needs_normals=False):
    emitter.emit(method, target, {}, status="not applicable: " + reason, params=params,
                 needs_normals=needs_normals)


def search_size(run, target, initial, tolerance=0.05, max_trials=24):
    """Finds a size parameter (voxel edge, disk radius) whose output count is within
    `tolerance` of `target`, for methods that take a size, not a count. Counts fall as
    the size grows. Bracketing by factors of 2 in log space, then bisection in log space.
    Returns (size, result, count, trials): the trial closest to the target when the
    tolerance is not reached within max_trials. Every trial's time is the method's time."""
    import math
    best = None
    lo = hi = None  # lo: a size giving too many points, hi: too few
    size = initial
    for trial in range(1, max_trials + 1):
        result, count = run(size)
        if best is None or abs(count - target) < abs(best[2] - target):
            best = (size, result, count, trial)
        if abs(count - target) <= tolerance * target:
            return size, result, count, trial
        if count > target:
            lo = size
        else:
            hi = size
        if lo is not None and hi is not None:
            size = math.exp(0.5 * (math.log(lo) + math.log(hi)))
        elif hi is None:
            size = size * 2.0
        else:
            size = size * 0.5
    return best[0], best[1], best[2], max_trials
