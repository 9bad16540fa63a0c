#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Quality by default and speed at scale, with the peers in the same run: every row of
docs/performance.md, measured with the project's public tools (solt-resample,
BenchmarkSOLTSurface, BenchmarkFeatures) and Open3D 0.16.1, medians of --repeat runs.

    defaults_benchmark.py --tools DIR --data DIR [--repeat 3] [--quick] [--no-peers]
                          [--cap SECONDS] [--work DIR] [--json FILE] [--docs FILE]

--tools: the directory holding solt-resample, BenchmarkSOLTSurface and BenchmarkFeatures
(scripts/benchmark-defaults.sh finds them in a build). --data: ../shared/data. --quick:
smaller clouds (500k instead of 2M and 10M points) to check the driver, not for figures.
Rows (a goal in brackets):
- quality: uniformity and relative radius with the CLI's defaults on the bunny at 20k
  [>= 97%, >= 0.80], and on every mesh at half and 4x its vertex count [>= 96%, 0.78];
  the bunny with the former default quality path (no refinement, 10 relaxation steps);
- time: the dragon (437k) resampled to 200k with the defaults, resampling stage [<= 1 s];
- order: the SOLT of the dragon's vertices in file order and shuffled, time and triangles
  [same time, same triangles];
- scale: the SOLT of 2M points sampled on the dragon in random order [<= 5 s]; the SOLT
  per point and its peak bytes per point from 100k to 10M (plot); 10M points -> 1M
  blue-noise points through the CLI, total and peak memory [<= 25 s, <= 2 GB];
- modes: feature-aware / plain resampling [<= 1.3], plane pairs / triangle normals
  [<= 2], the metrics' volume step / SOLT of the result cloud [<= 1];
- peers: Open3D normals + orientation + Poisson (depth 9) on the dragon's vertices;
  Open3D sample_points_poisson_disk to 200k on the dragon's mesh, capped at --cap s.
A program, not a test.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = ["bunny", "blade", "dragon_100k", "dragon_437k", "eight", "fandisk", "fertility",
          "pugan_fandisk"]


def run(cmd, cap=None, env=None):
    """stdout of cmd (raises on failure); cap: seconds, None when exceeded."""
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=cap, env=env)
    except subprocess.TimeoutExpired:
        return None
    if proc.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), proc.returncode,
                                                   proc.stderr.strip()[-400:]))
    return proc.stdout + proc.stderr


def timed(cmd):
    """(output, wall seconds, peak RSS in bytes) of one run through /usr/bin/time."""
    out = run(["/usr/bin/time", "-f", "TIME %e %M"] + cmd)
    wall, kb = re.findall(r"^TIME ([\d.]+) (\d+)$", out, re.M)[-1]
    return out, float(wall), int(kb) * 1024


def cli_timings(out):
    """The CLI's `timings (s): read R, SOLT S, ...` line as a dict."""
    line = re.search(r"timings \(s\): (.*?) \(", out).group(1)
    return {k.strip(): float(v) for k, v in (p.rsplit(" ", 1) for p in line.split(", "))}


def median(values):
    return statistics.median(values) if values else None


class Bench:
    def __init__(self, a):
        self.a = a
        self.cli = os.path.join(a.tools, "solt-resample")
        self.rows = {}
        os.makedirs(a.work, exist_ok=True)

    def mesh(self, name):
        return os.path.join(self.a.data, "meshes", name + ".ply")

    def quality(self, mesh, target, extra=()):
        """Uniformity (%) and relative radius of a CLI run with the defaults (+ extra)."""
        out = os.path.join(self.a.work, "q.ply")
        metrics = os.path.join(self.a.work, "q.json")
        run([self.cli, mesh, out, "--target", str(target), "--metrics", metrics,
             "--volume", "off"] + list(extra))
        m = json.load(open(metrics))["metrics"]
        return {"uniformity": m["Uniformity"], "relative_radius": m["RelativeRadius"]}

    def quality_rows(self):
        bunny = self.mesh("bunny")
        self.rows["bunny_20k_defaults"] = self.quality(bunny, 20000)
        self.rows["bunny_20k_through_solt"] = self.quality(bunny, 20000,
                                                          ["--surface-from", "solt"])
        self.rows["bunny_20k_relax10_no_refine"] = self.quality(
            bunny, 20000, ["--refine", "0", "--relax", "10"])
        table = []
        for name in MESHES[:3] if self.a.quick else MESHES:
            n = vertex_count(self.mesh(name))
            for factor in (0.5, 4.0):
                q = self.quality(self.mesh(name), int(round(factor * n)))
                table.append(dict(q, mesh=name, factor=factor, target=int(round(factor * n))))
        self.rows["meshes"] = table

    def resample_time(self):
        """The dragon to 200k with the defaults: the CLI's resampling stage and total."""
        out = os.path.join(self.a.work, "d200k.ply")
        runs = [cli_timings(run([self.cli, self.mesh("dragon_437k"), out, "--target",
                                 "200000"])) for _ in range(self.a.repeat)]
        self.rows["dragon_200k"] = {"resample_s": median([r["resample"] for r in runs]),
                                    "total_s": median([r["total"] for r in runs])}

    def solt_surface(self, args):
        """BenchmarkSOLTSurface lines as dicts (one per file, order and thread count)."""
        out = run([os.path.join(self.a.tools, "BenchmarkSOLTSurface"), "--threads", "2",
                   "--repeat", str(self.a.repeat)] + args)
        head = next(l for l in out.splitlines() if l.startswith("file"))
        keys = head.split()
        rows = []
        for line in out.splitlines():
            words = line.split()
            if len(words) == len(keys) and words[0] != "file" and words[0] != "backend":
                rows.append(dict(zip(keys, [w if i < 3 else float(w)
                                            for i, w in enumerate(words)])))
        return rows

    def order_rows(self):
        rows = self.solt_surface(["--order", "file,shuffled", self.mesh("dragon_437k")])
        self.rows["dragon_437k_order"] = {
            r["order"]: {"total_s": r["total_s"], "triangles": int(r["triangles"])}
            for r in rows}

    def scale_rows(self):
        sizes = [100000, 500000] if self.a.quick else [100000, 1000000, 2000000, 10000000]
        scaling = []
        for n in sizes:
            r = self.solt_surface(["--sample", str(n), self.mesh("dragon_437k")])[0]
            scaling.append({"points": n, "total_s": r["total_s"], "us_per_point": r["us/pt"],
                            "peak_bytes_per_point": r["peak_B/pt"],
                            "stages_s": {k[:-2]: r[k] for k in r if k.endswith("_s")
                                         and k != "total_s"}})
        self.rows["solt_scaling"] = scaling
        self.rows["solt_2m_random"] = next((s for s in scaling if s["points"] == 2000000),
                                           None)

    def big_cli_row(self):
        """n points sampled on the dragon (random order) -> n/10 blue-noise points."""
        n = 500000 if self.a.quick else 10000000
        cloud = os.path.join(self.a.work, "dragon-%d.ply" % n)
        if not os.path.exists(cloud):
            write_sampled_cloud(self.mesh("dragon_437k"), n, cloud)
        runs = []
        for _ in range(self.a.repeat):
            out, wall, peak = timed([self.cli, cloud, os.path.join(self.a.work, "big.ply"),
                                     "--target", str(n // 10)])
            runs.append(dict(cli_timings(out), wall=wall, peak=peak))
        self.rows["cli_big"] = {"points": n, "target": n // 10,
                                "total_s": median([r["total"] for r in runs]),
                                "wall_s": median([r["wall"] for r in runs]),
                                "peak_bytes": max(r["peak"] for r in runs),
                                "stages_s": {k: median([r[k] for r in runs])
                                             for k in ("read", "SOLT", "resample", "write")}}
        # The same run in tiles under a bound below its in-memory peak (one run: slow).
        bound = "2G" if n >= 10000000 else "%dM" % max(1, n * 200 // 1048576 + 16)
        out, wall, peak = timed([self.cli, cloud, os.path.join(self.a.work, "big-tiled.ply"),
                                 "--target", str(n // 10), "--max-memory", bound])
        tiles = re.search(r"SOLT surface in (\d+) tiles", out or "")
        self.rows["cli_big_tiled"] = dict(cli_timings(out), wall_s=wall, peak_bytes=peak,
                                          bound=bound, tiles=int(tiles.group(1)) if tiles else 1)

    def mode_rows(self):
        out = run([os.path.join(self.a.tools, "BenchmarkFeatures"), "--threads", "2",
                   "--repeat", str(self.a.repeat), "--target", "200000",
                   self.mesh("dragon_437k")])
        ratios = re.search(r"ratios: feature-aware / plain ([\d.]+), plane pairs / triangle "
                           r"normals ([\d.]+), volume step / SOLT of the result cloud "
                           r"([\d.]+)", out)
        self.rows["mode_ratios"] = {"feature_aware": float(ratios.group(1)),
                                    "plane_pairs": float(ratios.group(2)),
                                    "volume_step": float(ratios.group(3))}

    def peer_rows(self):
        dragon = self.mesh("dragon_437k")
        peers = {}
        out = run(["/usr/bin/python3", os.path.join(HERE, "open3d_poisson.py"), dragon],
                  cap=self.a.cap)
        line = out and re.search(r"^open3d_poisson \S+ \d+ [\d.]+ [\d.]+ [\d.]+ ([\d.]+)",
                                 out, re.M)
        peers["open3d_poisson_s"] = float(line.group(1)) if line else None
        out = run(["/usr/bin/python3", os.path.join(HERE, "open3d_poisson_disk.py"), dragon,
                   "200000"], cap=self.a.cap)
        line = out and re.search(r"^open3d_poisson_disk \S+ \d+ ([\d.]+)", out, re.M)
        peers["open3d_poisson_disk_200k_s"] = float(line.group(1)) if line else None
        self.rows["peers"] = peers


def vertex_count(path):
    with open(path, "rb") as f:
        head = f.read(4096).split(b"end_header")[0].decode("latin-1")
    return int(re.search(r"element vertex (\d+)", head).group(1))


def write_sampled_cloud(mesh, n, path):
    """n points uniform on the mesh's triangles (area-weighted, independent draws, so in
    random order; seed 1), as a float32 PLY."""
    import numpy as np
    data = open(mesh, "rb").read()
    end = data.index(b"end_header\n") + 11
    head = data[:end].decode("latin-1")
    nv = int(re.search(r"element vertex (\d+)", head).group(1))
    nf = int(re.search(r"element face (\d+)", head).group(1))
    props = re.findall(r"property float (\w+)", head.split("element face")[0])
    v = np.frombuffer(data, "<f4", nv * len(props), end).reshape(nv, len(props))[:, :3]
    faces = np.frombuffer(data, np.dtype([("n", "u1"), ("i", "<i4", 3)]), nf,
                          end + 4 * nv * len(props))["i"]
    a, b, c = (v[faces[:, k]].astype(float) for k in range(3))
    area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    rng = np.random.default_rng(1)
    with open(path, "wb") as out:
        out.write(b"ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x"
                  b"\nproperty float y\nproperty float z\nend_header\n" % n)
        for first in range(0, n, 1000000):
            m = min(1000000, n - first)
            t = rng.choice(len(faces), m, p=area / area.sum())
            r1, r2 = np.sqrt(rng.random(m)), rng.random(m)
            p = ((1 - r1)[:, None] * a[t] + (r1 * (1 - r2))[:, None] * b[t] +
                 (r1 * r2)[:, None] * c[t])
            out.write(p.astype("<f4").tobytes())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--tools", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--no-peers", action="store_true")
    p.add_argument("--cap", type=float, default=900.0)
    p.add_argument("--work", default="/tmp/solt-defaults-benchmark")
    p.add_argument("--json", default=None)
    p.add_argument("--docs", default=None)
    a = p.parse_args()
    bench = Bench(a)
    start, load = time.time(), os.getloadavg()
    steps = [bench.quality_rows, bench.resample_time, bench.order_rows, bench.scale_rows,
             bench.big_cli_row, bench.mode_rows] + ([] if a.no_peers else [bench.peer_rows])
    for step in steps:
        t = time.time()
        step()
        print("== %s: %.0f s" % (step.__name__, time.time() - t), flush=True)
    report = {"rows": bench.rows, "repeat": a.repeat, "quick": a.quick,
              "machine": "%s, %d cores" % (platform.platform(), os.cpu_count()),
              "load_at_start": load, "load_at_end": os.getloadavg(),
              "wall_s": time.time() - start}
    if a.json:
        json.dump(report, open(a.json, "w"), indent=1)
    sys.path.insert(0, HERE)
    from defaults_report import write_report
    text = write_report(report, os.path.dirname(os.path.abspath(a.docs)) if a.docs else None)
    print(text)
    if a.docs:
        open(a.docs, "w").write(text)


if __name__ == "__main__":
    main()
