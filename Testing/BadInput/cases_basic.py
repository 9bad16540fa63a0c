# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases that must already hold: missing files, empty files, bad options."""
import os

from catalogue import Case
from inputs import sphere, write_xyz


def _cloud(work, name="in.xyz"):
    return write_xyz(os.path.join(work, name), sphere())


def cases():
    out = []
    out.append(Case("missing_input", lambda w: ["nothere.xyz", "out.xyz"], code=1,
                    outputs=["out.xyz"], names="nothere.xyz"))

    def empty(w):
        open(os.path.join(w, "empty.xyz"), "w").close()
        return ["empty.xyz", "out.xyz"]
    out.append(Case("empty_xyz", empty, code=1, outputs=["out.xyz"], names="empty.xyz"))
    for option, value in (("--target", "0"), ("--target", "-3"), ("--ratio", "nan"),
                          ("--relax", "1001"), ("--candidate-factor", "1"),
                          ("--threads", "-1"), ("--mode", "poisson"), ("--seed", "x")):
        out.append(Case("option_%s_%s" % (option.strip("-").replace("-", "_"),
                                          value.replace("-", "m").replace(".", "p")),
                        lambda w, o=option, v=value: [_cloud(w), "out.xyz", o, v], code=2,
                        outputs=["out.xyz"], protect=["in.xyz"], names=option))
    out.append(Case("output_equals_input_string", lambda w: [_cloud(w), "in.xyz"], code=2,
                    protect=["in.xyz"]))
    return out
