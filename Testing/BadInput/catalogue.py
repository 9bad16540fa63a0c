#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The bad-input catalogue of solt-resample: generated faulty files, paths and parameters,
each asserting the documented promise.

    catalogue.py --list                  # every case name (ctest registers one test each)
    catalogue.py TOOL WORK_DIR CASE      # run one case in WORK_DIR/CASE (fresh)
    catalogue.py TOOL WORK_DIR --all     # run every case, print a summary

Cases live in the modules cases_*.py of this folder: each has `cases()`, a list of Case.
The promise checked for every case:
- an error: the expected exit code (1 runtime failure, 2 usage error), exactly one line
  on stderr (naming the user's path when `names` is given), no output written, every
  protected file unchanged, no temporary file left in the work folder;
- a warning: exit 0, warnings only on stderr, the outputs written, and the case's own
  checks of them (point count, bounds);
- any case: no crash (exit codes other than 0, 1, 2 fail), within the time limit.
"""
import glob
import hashlib
import importlib.util
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


class Case:
    """name: unique id; setup(work) -> list of arguments (files made in work);
    expect: "error" or "warning" (or "ok"); code: the error's exit code; outputs: paths
    (relative to work) that must not exist after an error / must exist after success;
    protect: files (relative) that must be unchanged; names: a string the error line must
    contain; check(work, stderr) -> None or raise AssertionError, for the case's own
    promises; timeout in seconds; env: extra environment."""

    def __init__(self, name, setup, expect="error", code=None, outputs=(), protect=(),
                 names=None, check=None, timeout=120, env=None):
        self.name, self.setup, self.expect, self.code = name, setup, expect, code
        self.outputs, self.protect, self.names, self.check = outputs, protect, names, check
        self.timeout, self.env = timeout, env or {}


def load_cases():
    found = []
    for path in sorted(glob.glob(os.path.join(HERE, "cases_*.py"))):
        spec = importlib.util.spec_from_file_location(os.path.basename(path)[:-3], path)
        module = importlib.util.module_from_spec(spec)
        sys.path.insert(0, HERE)
        spec.loader.exec_module(module)
        found += module.cases()
    names = [c.name for c in found]
    duplicate = {n for n in names if names.count(n) > 1}
    if duplicate:
        raise SystemExit("duplicate case names: %s" % sorted(duplicate))
    return found


def digest(path):
    if os.path.isdir(path):
        return "dir"
    if not os.path.exists(path):
        return None
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def listing(work):
    out = set()
    for root, dirs, files in os.walk(work):
        for f in files + dirs:
            out.add(os.path.relpath(os.path.join(root, f), work))
    return out


def run_case(tool, work_root, case):
    work = os.path.join(work_root, case.name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    args = [str(a) for a in case.setup(work)]
    before = {p: digest(os.path.join(work, p)) for p in case.protect}
    files_before = listing(work)
    env = dict(os.environ)
    env.update(case.env)
    t0 = time.time()
    try:
        proc = subprocess.run([tool] + args, cwd=work, capture_output=True, timeout=case.timeout,
                              env=env)
    except subprocess.TimeoutExpired:
        raise AssertionError("did not finish within %d s" % case.timeout)
    seconds = time.time() - t0
    stderr = proc.stderr.decode("utf-8", "replace")
    lines = [l for l in stderr.splitlines() if l.strip()]
    where = "exit %d after %.1f s, stderr:\n%s" % (proc.returncode, seconds, stderr)
    if proc.returncode not in (0, 1, 2):
        raise AssertionError("crashed or killed: " + where)
    for p, d in before.items():
        if digest(os.path.join(work, p)) != d:
            raise AssertionError("protected file %s was changed or deleted; %s" % (p, where))
    left = [f for f in listing(work) - files_before
            if os.path.basename(f).startswith(".") or ".tmp" in f or "~" in f]
    if left:
        raise AssertionError("temporary files left behind: %s; %s" % (left, where))
    if case.expect == "error":
        if proc.returncode == 0:
            raise AssertionError("expected a failure; " + where)
        if case.code is not None and proc.returncode != case.code:
            raise AssertionError("expected exit %d; %s" % (case.code, where))
        if len(lines) != 1:
            raise AssertionError("expected exactly one line on stderr; " + where)
        if case.names and case.names not in lines[0]:
            raise AssertionError("the error line must name %r; %s" % (case.names, where))
        for o in case.outputs:
            if o not in case.protect and os.path.exists(os.path.join(work, o)) and \
                    o not in files_before:
                raise AssertionError("output %s written despite the failure; %s" % (o, where))
    else:
        if proc.returncode != 0:
            raise AssertionError("expected success; " + where)
        bad = [l for l in lines if "warning" not in l]
        if bad:
            raise AssertionError("stderr holds more than warnings; " + where)
        if case.expect == "warning" and not lines:
            raise AssertionError("expected a warning; " + where)
        for o in case.outputs:
            if not os.path.exists(os.path.join(work, o)):
                raise AssertionError("output %s missing; %s" % (o, where))
    if case.check:
        case.check(work, stderr)
    return seconds


def main(argv):
    cases = load_cases()
    if len(argv) == 2 and argv[1] == "--list":
        print("\n".join(c.name for c in cases))
        return 0
    if len(argv) != 4:
        print(__doc__)
        return 2
    tool, work_root, which = os.path.abspath(argv[1]), os.path.abspath(argv[2]), argv[3]
    chosen = cases if which == "--all" else [c for c in cases if c.name == which]
    if not chosen:
        print("no case %r" % which)
        return 2
    failed = 0
    for case in chosen:
        try:
            seconds = run_case(tool, work_root, case)
            print("PASS %s (%.1f s)" % (case.name, seconds))
        except AssertionError as e:
            failed += 1
            print("FAIL %s: %s" % (case.name, e))
    print("%d cases, %d failed" % (len(chosen), failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
