# SPDX-License-Identifier: BSD-3-Clause
"""What the Python test scripts share: check() prints one result line and records a
failure; finish() ends the script, with exit code 1 when any check failed."""
import sys

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)
