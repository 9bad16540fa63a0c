"""The two ways the benchmark suite reaches SOLT's filters, behind one small interface.

- ParaViewBackend (ParaView mode, run under `pvpython`): the plugin is loaded by path
  (`LoadPlugin(path, remote=False, ns=...)`) and the filters are paraview.simple proxies
  (SOLTSurface, BlueNoiseResampler, ResamplingMetrics) on PLYReader proxies; outputs come
  back with `servermanager.Fetch`. Per-stage timers of the C++ classes are not reachable
  from pvpython (the plugin's module is wrapped for client-server only), so a stage is the
  wall-clock time of its proxy's UpdatePipeline().
- VTKBackend (VTK mode, Debian's `/usr/bin/python3` + python3-vtk9 and our package
  `solt` on PYTHONPATH): the same filters as plain VTK objects; stage times are the wall
  clock of each Update() plus the filters' own sub-stage timers (GetNeighborsTime() ...).

Both read and write PLY with vtkmodules' vtkPLYReader/vtkPLYWriter (ParaView's vtkmodules
under pvpython, Debian's under python3), so every result is measured from the same kind of
file whichever mode runs. Nothing here may print to stdout: workers talk on stdout.
"""
import math
import os
import time


def make_backend(kind, plugin=None):
    """kind: "paraview" (needs plugin, the SOLTPlugin.so path) or "vtk"."""
    if kind == "paraview":
        return ParaViewBackend(plugin)
    if kind == "vtk":
        return VTKBackend()
    raise ValueError("unknown backend %r (expected paraview or vtk)" % kind)


def write_points_ply(polydata, path):
    """Writes the points of a vtkPolyData (cells dropped) as binary PLY."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    points_only = vtkPolyData()
    points_only.SetPoints(polydata.GetPoints())
    writer = vtkPLYWriter()
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    writer.SetInputData(points_only)
    if not writer.Write():
        raise RuntimeError("could not write %s" % path)


def table_row(table):
    """Row 0 of a vtkTable as {column: float} (NaN stays NaN)."""
    row = {}
    for c in range(table.GetNumberOfColumns()):
        column = table.GetColumn(c)
        if column.GetNumberOfTuples() > 0:
            row[table.GetColumnName(c)] = float(column.GetTuple1(0))
    return row


def histogram(table):
    """The metrics filter's histogram table as {"lower","upper","center","count"} lists."""
    out = {}
    for key, name in (("lower", "BinLower"), ("upper", "BinUpper"), ("center", "BinCenter"),
                      ("count", "Count")):
        column = table.GetColumnByName(name)
        n = column.GetNumberOfTuples() if column is not None else 0
        out[key] = [float(column.GetTuple1(i)) for i in range(n)]
    return out


class VTKBackend:
    """Our filters as VTK objects from the `solt` package (VTK mode)."""
    name = "vtk"

    def __init__(self):
        import solt  # the VTK-mode Python package; PYTHONPATH=<build>/lib/python3.11/site-packages
        self._solt = solt

    @staticmethod
    def _reader(path):
        from vtkmodules.vtkIOPLY import vtkPLYReader
        reader = vtkPLYReader()
        reader.SetFileName(path)
        reader.Update()
        if reader.GetOutput().GetNumberOfPoints() == 0:
            raise RuntimeError("no points read from %s" % path)
        return reader

    def solt_surface(self, path):
        """Reads `path` (untimed), runs the SOLT. Returns (handle, {stage: seconds})."""
        reader = self._reader(path)
        surface = self._solt.vtkSOLTSurface()
        surface.SetInputConnection(reader.GetOutputPort())
        t0 = time.perf_counter()
        surface.Update()
        wall = time.perf_counter() - t0
        stages = {"solt": wall,
                  "solt.neighbors": surface.GetNeighborsTime(),
                  "solt.tangent_plane": surface.GetTangentPlaneTime(),
                  "solt.fan": surface.GetFanTime(),
                  "solt.merge": surface.GetMergeTime(),
                  "solt.orientation": surface.GetOrientationTime()}
        return {"reader": reader, "surface": surface, "resampler": None}, stages

    def resample(self, handle, target, relaxation, seed):
        """Blue noise (target count) on the SOLT. Returns (vtkPolyData, {stage: seconds})."""
        resampler = handle["resampler"]
        if resampler is None:
            resampler = self._solt.vtkBlueNoiseResampler()
            resampler.SetInputConnection(handle["surface"].GetOutputPort())
            handle["resampler"] = resampler
        resampler.SetSamplingModeToBlueNoiseCount()
        resampler.SetTargetNumberOfPoints(int(target))
        resampler.SetRelaxationIterations(int(relaxation))
        resampler.SetSeed(int(seed))
        t0 = time.perf_counter()
        resampler.Update()
        wall = time.perf_counter() - t0
        stages = {"resample": wall,
                  "resample.candidates": resampler.GetCandidateTime(),
                  "resample.elimination": resampler.GetEliminationTime(),
                  "resample.relaxation": resampler.GetRelaxationTime(),
                  "resample.attributes": resampler.GetAttributeTime()}
        return resampler.GetOutput(), stages

    def metrics(self, reference_path, result_path, coverage_samples, bins, seed, volume=True):
        """Our metrics filter: (row dict, histogram dict, seconds); `volume` False skips the
        volume columns (the costliest; NaN then)."""
        reference = self._reader(reference_path)
        result = self._reader(result_path)
        m = self._solt.vtkResamplingMetrics()
        m.SetInputConnection(0, reference.GetOutputPort())
        m.SetInputConnection(1, result.GetOutputPort())
        m.SetCoverageSamples(int(coverage_samples))
        m.SetNumberOfHistogramBins(int(bins))
        m.SetSeed(int(seed))
        m.SetComputeVolume(bool(volume))
        t0 = time.perf_counter()
        m.Update()
        seconds = time.perf_counter() - t0
        return table_row(m.GetOutput(0)), histogram(m.GetOutputDataObject(1)), seconds


class ParaViewBackend:
    """Our filters as paraview.simple proxies of the loaded plugin (ParaView mode)."""
    name = "paraview"

    def __init__(self, plugin):
        if not plugin:
            raise ValueError("the ParaView backend needs the plugin path (SOLTPlugin.so)")
        from paraview import servermanager, simple
        self._simple = simple
        self._sm = servermanager
        # LoadPlugins skips an empty (falsy) namespace: seed it so the constructors land here.
        self._ns = {"__name__": __name__}
        simple.LoadPlugin(os.path.abspath(plugin), remote=False, ns=self._ns)
        for name in ("SOLTSurface", "BlueNoiseResampler", "ResamplingMetrics"):
            if name not in self._ns:
                raise RuntimeError("plugin %s does not define %s" % (plugin, name))

    def _reader(self, path):
        reader = self._simple.PLYReader(FileNames=[path])
        reader.UpdatePipeline()
        if reader.GetDataInformation().GetNumberOfPoints() == 0:
            raise RuntimeError("no points read from %s" % path)
        return reader

    def solt_surface(self, path):
        reader = self._reader(path)
        surface = self._ns["SOLTSurface"](Input=reader)
        t0 = time.perf_counter()
        surface.UpdatePipeline()
        return {"reader": reader, "surface": surface, "resampler": None}, \
            {"solt": time.perf_counter() - t0}

    def resample(self, handle, target, relaxation, seed):
        resampler = handle["resampler"]
        if resampler is None:
            resampler = self._ns["BlueNoiseResampler"](Input=handle["surface"])
            handle["resampler"] = resampler
        resampler.SamplingMode = "Blue Noise (Target Count)"
        resampler.TargetNumberOfPoints = int(target)
        resampler.RelaxationIterations = int(relaxation)
        resampler.Seed = int(seed)
        t0 = time.perf_counter()
        resampler.UpdatePipeline()
        wall = time.perf_counter() - t0
        return self._sm.Fetch(resampler), {"resample": wall}

    def metrics(self, reference_path, result_path, coverage_samples, bins, seed, volume=True):
        reference = self._reader(reference_path)
        result = self._reader(result_path)
        m = self._ns["ResamplingMetrics"](Reference=reference, Result=result)
        m.CoverageSamples = int(coverage_samples)
        m.NumberOfHistogramBins = int(bins)
        m.Seed = int(seed)
        m.ComputeVolume = int(bool(volume))
        t0 = time.perf_counter()
        m.UpdatePipeline()
        seconds = time.perf_counter() - t0
        row = table_row(self._sm.Fetch(m))
        hist = histogram(self._sm.Fetch(m, idx=1))
        for proxy in (m, result, reference):
            self._simple.Delete(proxy)
        return row, hist, seconds


def finite_or_none(value):
    """JSON has no NaN/Inf: undefined metrics are stored as null."""
    return value if isinstance(value, (int, float)) and math.isfinite(value) else None
