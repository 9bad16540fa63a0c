# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of the paths a user gives: no output may destroy the input or another
output, whatever the spelling; failed writes clean up and name the user's path; the
messages about the display, memory, threads and the metrics JSON say what is true.

Some cases change the tool's process before it starts (a file-size limit, SIGXFSZ
ignored, running as `nobody` when the catalogue runs as root, so that folder permissions
apply): their setup asks the runner's next subprocess.run in the case's folder to call
a preexec_fn in the child (see `_in_child`); nothing else of the runner changes.
"""
import json
import os
import re
import resource
import signal
import stat
import subprocess

from catalogue import Case
from inputs import sphere, write_pcd_ascii, write_ply, write_vtp, write_xyz

NOBODY = 65534
SMALL = ["--target", "50"]
FSIZE_LIMIT = 2048  # bytes: more than a 3-point cloud, less than any other output


# --------------------------------------------------------------------------------------- helpers
_REAL_RUN = subprocess.run


def _in_child(work, *actions):
    """The runner's next subprocess.run with cwd=work (the tool's run) calls `actions` in
    the child before exec; the patch is removed by that call."""
    def run(*args, **kwargs):
        if kwargs.get("cwd") != work:
            return _REAL_RUN(*args, **kwargs)
        subprocess.run = _REAL_RUN

        def preexec():
            for action in actions:
                action()
        return _REAL_RUN(*args, preexec_fn=preexec, **kwargs)
    subprocess.run = run


def _file_size_limit(limit=FSIZE_LIMIT):
    return lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


def _ignore_sigxfsz():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def _as_nobody():
    os.setgroups([])
    os.setgid(NOBODY)
    os.setuid(NOBODY)


def _root():
    return os.geteuid() == 0


def _cloud(work, name="in.xyz"):
    return write_xyz(os.path.join(work, name), sphere())


def _ply(work, name="k.ply"):
    return write_ply(os.path.join(work, name), sphere())


def _touch(work, name, content=b"a user's file\n"):
    with open(os.path.join(work, name), "wb") as f:
        f.write(content)
    return name


def _hardware_threads():
    return len(os.sched_getaffinity(0))


def _json(work, name):
    """The metrics file, which must be strict UTF-8 and valid JSON."""
    with open(os.path.join(work, name), "rb") as f:
        raw = f.read()
    try:
        return json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise AssertionError("%s is not valid UTF-8 JSON: %s" % (name, e))


def _no_temp_name(work, stderr):
    if ".solt-" in stderr or ".tmp" in stderr:
        raise AssertionError("the error names a temporary file: " + stderr)


def _says(*words):
    def check(work, stderr):
        for w in words:
            if w not in stderr:
                raise AssertionError("stderr must say %r: %s" % (w, stderr))
    return check


def _all(*checks):
    def check(work, stderr):
        for c in checks:
            c(work, stderr)
    return check


# -------------------------------------------------------------------- outputs that are the input
def _input_spellings():
    """(case, setup, names): setup(work) -> arguments whose OUTPUT reaches the input k.ply."""
    def plain(spelling):
        return lambda w: [_ply(w), spelling(w) if callable(spelling) else spelling]

    def in_sub(w):
        os.mkdir(os.path.join(w, "sub"))
        return [_ply(w), "sub/../k.ply"]

    def absolute_in_sub(w):
        os.mkdir(os.path.join(w, "sub"))
        return [_ply(w), os.path.join(w, "sub", "..", "k.ply")]

    def symlink(w, name="link.ply", to="k.ply"):
        os.symlink(to, os.path.join(w, name))
        return name

    def chain(w):
        symlink(w, "a.ply")
        return symlink(w, "b.ply", "a.ply")

    def hardlink(w):
        os.link(os.path.join(w, "k.ply"), os.path.join(w, "hard.ply"))
        return "hard.ply"

    def folder_alias(w):
        os.symlink(".", os.path.join(w, "alias"))
        return [_ply(w), "alias/k.ply"]

    def input_through_symlink(w):
        _ply(w)
        return [symlink(w), "k.ply"]

    yield "dot_slash", plain("./k.ply"), "./k.ply"
    yield "absolute", plain(lambda w: os.path.join(w, "k.ply")), "k.ply"
    yield "dotdot_detour", in_sub, "sub/../k.ply"
    yield "parent_detour", plain(lambda w: "../%s/k.ply" % os.path.basename(w)), "/k.ply"
    yield "absolute_dotdot", absolute_in_sub, "/../k.ply"
    yield "double_slash", plain(".//k.ply"), ".//k.ply"
    yield "dot_components", plain("././k.ply"), "././k.ply"
    yield "symlink", plain(symlink), "link.ply"
    yield "symlink_absolute", plain(lambda w: symlink(w, to=os.path.join(w, "k.ply"))), "link.ply"
    yield "symlink_chain", plain(chain), "b.ply"
    yield "hardlink", plain(hardlink), "hard.ply"
    yield "symlinked_folder", folder_alias, "alias/k.ply"
    yield "input_through_symlink", input_through_symlink, "k.ply"


def _input_cases():
    out = []
    for spelling, setup, names in _input_spellings():
        out.append(Case("output_is_input_" + spelling, setup, code=2, protect=["k.ply"],
                        names=names, check=_says("input")))
    # The same through every other output (the input's content is checked unchanged).
    def surface(w):
        return [_ply(w), "o.ply", "--surface", "./k.ply"]
    out.append(Case("surface_is_input_dot_slash", surface, code=2, outputs=["o.ply"],
                    protect=["k.ply"], names="./k.ply"))

    def surface_hard(w):
        _ply(w)
        os.link(os.path.join(w, "k.ply"), os.path.join(w, "s.ply"))
        return ["k.ply", "o.ply", "--surface", "s.ply"]
    out.append(Case("surface_is_input_hardlink", surface_hard, code=2, outputs=["o.ply"],
                    protect=["k.ply", "s.ply"], names="s.ply"))

    def surface_vtp(w):
        write_vtp(os.path.join(w, "in.vtp"), sphere())
        return ["in.vtp", "o.xyz", "--surface", os.path.join(w, "in.vtp")]
    out.append(Case("surface_is_vtp_input_absolute", surface_vtp, code=2, outputs=["o.xyz"],
                    protect=["in.vtp"], names="in.vtp"))

    def xyz(w):
        return [_cloud(w), "./in.xyz"]
    out.append(Case("output_is_xyz_input_dot_slash", xyz, code=2, protect=["in.xyz"],
                    names="./in.xyz"))

    def metrics_symlink(w):
        os.symlink("in.xyz", os.path.join(w, "m.json"))
        return [_cloud(w), "o.xyz", "--metrics", "m.json"] + SMALL
    out.append(Case("metrics_is_input_symlink", metrics_symlink, code=2, outputs=["o.xyz"],
                    protect=["in.xyz"], names="m.json"))

    def picture_hard(w):
        _cloud(w)
        os.link(os.path.join(w, "in.xyz"), os.path.join(w, "p.png"))
        return ["in.xyz", "o.xyz", "--picture", "p.png"] + SMALL
    # A clash is a usage error before the display is looked at.
    out.append(Case("picture_is_input_hardlink", picture_hard, code=2, outputs=["o.xyz"],
                    protect=["in.xyz"], names="p.png", env={"DISPLAY": ":987"}))

    # Not clashes: another file of another case, a new name next to the input.
    def upper(w):
        return [_ply(w), "K.ply"] + SMALL
    out.append(Case("output_differs_by_case_only", upper, expect="ok", outputs=["K.ply"],
                    protect=["k.ply"]))

    def sibling(w):
        return [_ply(w), "./k2.ply", "--surface", "sub/../s.ply"] + SMALL

    def make_sub(w):
        os.mkdir(os.path.join(w, "sub"))
        return sibling(w)
    out.append(Case("outputs_next_to_input", make_sub, expect="ok", outputs=["k2.ply", "s.ply"],
                    protect=["k.ply"]))
    return out


# ------------------------------------------------------------------- outputs that are each other
def _output_cases():
    out = []

    def existing(w, *names):
        for n in names:
            _touch(w, n)

    def dot_slash(w):
        existing(w, "o.ply")
        return [_cloud(w), "o.ply", "--surface", "./o.ply"]
    # The case that used to delete o.ply: one temp name for two spellings.
    out.append(Case("surface_is_existing_output_dot_slash", dot_slash, code=2,
                    protect=["in.xyz", "o.ply"], names="./o.ply"))

    def dot_slash_new(w):
        return [_cloud(w), "./o.ply", "--surface", "o.ply"]
    out.append(Case("surface_is_new_output_dot_slash", dot_slash_new, code=2, outputs=["o.ply"],
                    protect=["in.xyz"], names="o.ply"))

    def absolute(w):
        return [_cloud(w), "o.vtp", "--surface", os.path.join(w, "o.vtp")]
    out.append(Case("surface_is_output_absolute", absolute, code=2, outputs=["o.vtp"],
                    protect=["in.xyz"], names="o.vtp"))

    def detour(w):
        os.mkdir(os.path.join(w, "sub"))
        return [_cloud(w), "o.ply", "--surface", "sub/../o.ply"]
    out.append(Case("surface_is_output_dotdot", detour, code=2, outputs=["o.ply"],
                    protect=["in.xyz"], names="sub/../o.ply"))

    def alias(w):
        os.symlink(".", os.path.join(w, "alias"))
        return [_cloud(w), "o.vtp", "--surface", "alias/o.vtp"]
    out.append(Case("surface_is_output_symlinked_folder", alias, code=2, outputs=["o.vtp"],
                    protect=["in.xyz"], names="alias/o.vtp"))

    def symlink(w):
        existing(w, "o.ply")
        os.symlink("o.ply", os.path.join(w, "s.ply"))
        return [_cloud(w), "o.ply", "--surface", "s.ply"]
    out.append(Case("surface_is_output_symlink", symlink, code=2,
                    protect=["in.xyz", "o.ply"], names="s.ply"))

    def dangling(w):
        os.symlink("s.ply", os.path.join(w, "o.ply"))
        return [_cloud(w), "o.ply", "--surface", "s.ply"]
    out.append(Case("output_is_dangling_symlink_to_surface", dangling, code=2, outputs=["s.ply"],
                    protect=["in.xyz"], names="s.ply"))

    def hardlink(w):
        existing(w, "o.ply")
        os.link(os.path.join(w, "o.ply"), os.path.join(w, "s.ply"))
        return [_cloud(w), "o.ply", "--surface", "s.ply"]
    out.append(Case("surface_is_output_hardlink", hardlink, code=2,
                    protect=["in.xyz", "o.ply", "s.ply"], names="s.ply"))

    def metrics_picture(w):
        existing(w, "m.json")
        os.link(os.path.join(w, "m.json"), os.path.join(w, "p.png"))
        return [_cloud(w), "o.xyz", "--metrics", "m.json", "--picture", "p.png"]
    out.append(Case("picture_is_metrics_hardlink", metrics_picture, code=2, outputs=["o.xyz"],
                    protect=["in.xyz", "m.json", "p.png"], names="p.png",
                    env={"DISPLAY": ":987"}))

    def metrics_output(w):
        existing(w, "o.ply")
        os.symlink("o.ply", os.path.join(w, "m.json"))
        return [_cloud(w), "o.ply", "--metrics", "m.json"]
    out.append(Case("metrics_is_output_symlink", metrics_output, code=2,
                    protect=["in.xyz", "o.ply"], names="m.json"))
    return out


# ----------------------------------------------------------------- folders, directories, slashes
def _folder_cases():
    out = []

    def directory(option, name):
        def setup(w):
            os.mkdir(os.path.join(w, name))
            if option == "OUTPUT":
                return [_cloud(w), name] + SMALL
            return [_cloud(w), "o.xyz", option, name] + SMALL
        return setup

    for option, name in (("OUTPUT", "adir.xyz"), ("--surface", "sdir.ply"),
                         ("--metrics", "mdir.json"), ("--picture", "pdir.png")):
        label = option.strip("-").lower()
        out.append(Case("%s_is_a_directory" % label, directory(option, name), code=1,
                        outputs=["o.xyz"], protect=["in.xyz"], names=name,
                        check=_says("directory"), env={"DISPLAY": ":987"}))

    def missing(option, path):
        def setup(w):
            if option == "OUTPUT":
                return [_cloud(w), path] + SMALL
            return [_cloud(w), "o.xyz", option, path] + SMALL
        return setup

    for option, path in (("OUTPUT", "nodir/o.xyz"), ("--surface", "nodir/s.vtp"),
                         ("--metrics", "nodir/../m.json"), ("--picture", "nodir/p.png")):
        label = option.strip("-").lower()
        out.append(Case("%s_in_missing_folder" % label, missing(option, path), code=1,
                        outputs=["o.xyz"], protect=["in.xyz"], names=path,
                        check=_says("does not exist"), env={"DISPLAY": ":987"}))

    def under_file(w):
        return [_cloud(w), "in.xyz/o.xyz"] + SMALL
    out.append(Case("output_folder_is_a_file", under_file, code=1, protect=["in.xyz"],
                    names="in.xyz/o.xyz", check=_says("not a folder")))

    def read_only(option, path):
        def setup(w):
            os.mkdir(os.path.join(w, "ro"))
            args = [_cloud(w)] + ([path] if option == "OUTPUT" else ["o.xyz", option, path])
            if _root():
                os.chmod(w, 0o777)  # the other outputs' folder stays writable
                _in_child(w, _as_nobody)  # root ignores folder permissions
            os.chmod(os.path.join(w, "ro"), 0o555)
            return args + SMALL
        return setup

    for option, path in (("OUTPUT", "ro/o.ply"), ("--surface", "ro/s.ply"),
                         ("--metrics", "ro/m.json")):
        label = option.strip("-").lower()
        out.append(Case("%s_in_read_only_folder" % label, read_only(option, path), code=1,
                        outputs=["o.xyz", path], protect=["in.xyz"], names=path,
                        check=_says("not writable")))

    # A trailing slash names a folder, never a file of the output's format.
    for option, path, make in (("OUTPUT", "o.xyz/", False), ("--surface", "s.ply/", False),
                               ("OUTPUT", "adir.xyz/", True)):
        def setup(w, option=option, path=path, make=make):
            if make:
                os.mkdir(os.path.join(w, path))
            if option == "OUTPUT":
                return [_cloud(w), path]
            return [_cloud(w), "o.xyz", option, path]
        label = option.strip("-").lower() + ("_existing_folder" if make else "")
        out.append(Case("%s_trailing_slash" % label, setup, code=2, outputs=["o.xyz"],
                        protect=["in.xyz"], names=path))
    return out


# ---------------------------------------------------------------------------------------- commit
def _commit_cases():
    out = []
    # The longest name a folder allows: the temporary name must still fit.
    longest = "o" * (os.pathconf(".", "PC_NAME_MAX") - 4) + ".ply"
    out.append(Case("output_name_of_maximal_length", lambda w: [_cloud(w), longest] + SMALL,
                    expect="ok", outputs=[longest], protect=["in.xyz"]))

    # A rename that fails after others succeeded: as `nobody`, onto root's file in a
    # sticky folder (EPERM), which no check before the commit can see. Only as root.
    if not _root():
        return out

    def setup(w, existing):
        os.chmod(w, 0o777)
        if existing:
            _touch(w, "o.ply", b"the user's earlier o.ply\n")
            os.chown(os.path.join(w, "o.ply"), NOBODY, NOBODY)
        os.mkdir(os.path.join(w, "shared"))
        os.chmod(os.path.join(w, "shared"), 0o1777)
        _touch(w, "shared/s.ply", b"root's s.ply\n")
        _in_child(w, _as_nobody)
        return [_cloud(w), "o.ply", "--surface", "shared/s.ply"] + SMALL

    out.append(Case("commit_failure_restores_existing_output", lambda w: setup(w, True), code=1,
                    protect=["in.xyz", "o.ply", "shared/s.ply"], names="shared/s.ply",
                    check=_no_temp_name))
    out.append(Case("commit_failure_removes_new_output", lambda w: setup(w, False), code=1,
                    outputs=["o.ply"], protect=["in.xyz", "shared/s.ply"], names="shared/s.ply",
                    check=_no_temp_name))
    return out


# -------------------------------------------------------------------------------- write failures
def _write_failure_cases():
    out = []
    # (case, arguments after the input, the path that fails, outputs)
    variants = [
        ("output_ply", ["o.ply", "--target", "300"], "o.ply", ["o.ply"]),
        ("output_vtp", ["o.vtp", "--target", "300"], "o.vtp", ["o.vtp"]),
        ("output_xyz", ["o.xyz", "--target", "300"], "o.xyz", ["o.xyz"]),
        ("surface_ply", ["o.ply", "--target", "3", "--surface", "s.ply"], "s.ply",
         ["o.ply", "s.ply"]),
        ("surface_vtp", ["o.xyz", "--target", "3", "--surface", "s.vtp"], "s.vtp",
         ["o.xyz", "s.vtp"]),
        ("metrics", ["o.ply", "--target", "3", "--metrics", "m.json", "--coverage-samples",
                     "1000", "--volume", "off"], "m.json", ["o.ply", "m.json"]),
    ]
    for name, args, fails, outputs in variants:
        def setup(w, args=args):
            _in_child(w, _file_size_limit(), _ignore_sigxfsz)
            return [_cloud(w)] + args
        out.append(Case("file_size_limit_" + name, setup, code=1, outputs=outputs,
                        protect=["in.xyz"], names=fails + ": ",
                        check=_all(_no_temp_name, _says("File too large"))))

    # SIGXFSZ left at its default: the tool ignores it itself, or it would be killed with
    # its temporary file left behind.
    def default_signal(w):
        _in_child(w, _file_size_limit())
        return [_cloud(w), "o.vtp", "--target", "300"]
    out.append(Case("file_size_limit_sigxfsz_default", default_signal, code=1, outputs=["o.vtp"],
                    protect=["in.xyz"], names="o.vtp", check=_says("File too large")))

    def keeps_existing(w):
        _touch(w, "o.vtp", b"the user's earlier o.vtp\n")
        _in_child(w, _file_size_limit(), _ignore_sigxfsz)
        return [_cloud(w), "o.vtp", "--target", "300"]
    out.append(Case("file_size_limit_keeps_existing_output", keeps_existing, code=1,
                    protect=["in.xyz", "o.vtp"], names="o.vtp"))
    return out


# ------------------------------------------------------------------------------- picture display
def _display_cases():
    out = []
    # A long run (ratio 40, relaxation) that must be refused before it starts.
    long_run = ["--ratio", "40", "--relax", "30", "--metrics", "m.json"]
    for name, display in (("missing_display", ":987"), ("malformed_display", "no-such-display"),
                          ("unset_display", "")):
        def setup(w):
            return [_cloud(w), "o.xyz", "--picture", "p.png"] + long_run
        out.append(Case("picture_" + name, setup, code=1, outputs=["o.xyz", "p.png", "m.json"],
                        protect=["in.xyz"], names="--picture", timeout=20,
                        check=_says(display) if display else _says("DISPLAY"),
                        env={"DISPLAY": display}))
    return out


# -------------------------------------------------------------------------------------- messages
def _memory_total_gb():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal"):
                return int(line.split()[1]) * 1024 / 1e9
    return 0.0


def _memory_check(work, stderr):
    m = re.search(r"needs about ([0-9.]+) GB of memory, more than the ([0-9.]+) GB "
                  r"\(80% of this machine's ([0-9.]+) GB\) it may use", stderr)
    if not m:
        raise AssertionError("the memory refusal must state the limit it applies: " + stderr)
    needed, allowed, total = (float(x) for x in m.groups())
    if abs(total - _memory_total_gb()) > 0.1 or abs(allowed - 0.8 * total) > 0.1 or \
            needed <= allowed:
        raise AssertionError("the figures do not add up: " + stderr)


def _message_cases():
    out = []
    if _memory_total_gb() < 100:  # the requests below could really run on a larger machine
        out.append(Case("memory_refusal_states_limit_target",
                        lambda w: [_cloud(w), "o.xyz", "--target", "100000000"], code=1,
                        outputs=["o.xyz"], protect=["in.xyz"], names="--target",
                        check=_memory_check))
        out.append(Case("memory_refusal_states_limit_min_distance",
                        lambda w: [_cloud(w), "o.xyz", "--min-distance", "5e-4"], code=1,
                        outputs=["o.xyz"], protect=["in.xyz"], names="--min-distance",
                        check=_memory_check))
    # A name that is not UTF-8 is quoted as \xNN, on one line.
    out.append(Case("missing_input_non_utf8_name",
                    lambda w: [os.fsdecode(b"no\xffthere.xyz"), "o.xyz"], code=1,
                    outputs=["o.xyz"], names="no\\xffthere.xyz"))
    return out


# --------------------------------------------------------------------------------------- threads
def _threads_check(expected_warning):
    def check(work, stderr):
        n = _hardware_threads()
        if "TBB" in stderr:
            raise AssertionError("a raw TBB message reached stderr: " + stderr)
        if expected_warning and ("using %d" % n) not in stderr:
            raise AssertionError("the warning must say %d threads are used: %s" % (n, stderr))
        if not expected_warning and stderr.strip():
            raise AssertionError("nothing expected on stderr: " + stderr)
        used = _json(work, "m.json")["parameters"]["threads"]
        if used != n:
            raise AssertionError("the metrics report %s threads, %d were used" % (used, n))
    return check


def _thread_cases():
    out = []
    metrics = ["--metrics", "m.json", "--coverage-samples", "1000", "--volume", "off"] + SMALL
    for request in ("1000", "1024", str(4 * _hardware_threads() + 1)):
        out.append(Case("threads_%s_capped" % request,
                        lambda w, r=request: [_cloud(w), "o.xyz", "--threads", r] + metrics,
                        expect="warning", outputs=["o.xyz", "m.json"], protect=["in.xyz"],
                        check=_threads_check(True)))
    out.append(Case("threads_hardware_no_warning",
                    lambda w: [_cloud(w), "o.xyz", "--threads", str(_hardware_threads())] + metrics,
                    expect="ok", outputs=["o.xyz", "m.json"], protect=["in.xyz"],
                    check=_threads_check(False)))
    out.append(Case("threads_1000_quiet",
                    lambda w: [_cloud(w), "o.xyz", "--threads", "1000", "--quiet"] + metrics,
                    expect="ok", outputs=["o.xyz", "m.json"], protect=["in.xyz"],
                    check=_threads_check(False)))
    return out


# ---------------------------------------------------------------------------------- JSON strings
def _json_cases():
    out = []
    metrics = ["--metrics", "m.json", "--coverage-samples", "1000", "--volume", "off"] + SMALL

    def expect(member, value):
        def check(work, stderr):
            doc = _json(work, "m.json")
            got = doc
            for key in member:
                got = got[key]
            if got != value:
                raise AssertionError("%s is %r, expected %r" % ("/".join(map(str, member)), got,
                                                               value))
        return check

    def pcd(w):
        write_pcd_ascii(os.path.join(w, "in.pcd"), sphere(), extra=b"int\xffensity")
        return ["in.pcd", "o.vtp"] + metrics
    out.append(Case("json_pcd_field_not_utf8", pcd, expect="ok", outputs=["o.vtp", "m.json"],
                    protect=["in.pcd"],
                    check=expect(("input", "point_arrays"), ["int\ufffdensity"])))

    names = [
        ("latin1_byte", b"cl\xffud.xyz", "cl\ufffdud.xyz"),
        ("overlong_slash", b"a\xc0\xafb.xyz", "a\ufffd\ufffdb.xyz"),
        ("surrogate", b"s\xed\xa0\x80.xyz", "s\ufffd\ufffd\ufffd.xyz"),
        ("truncated_sequence", b"t\xe2\x82.xyz", "t\ufffd\ufffd.xyz"),
        ("beyond_unicode", b"u\xf4\x90\x80\x80.xyz", "u\ufffd\ufffd\ufffd\ufffd.xyz"),
        ("valid_utf8_kept", "nübel-点-🙂.xyz".encode(), "nübel-点-🙂.xyz"),
        ("control_characters", b"c\x01\x1f.xyz", "c\x01\x1f.xyz"),
    ]
    for label, raw, shown in names:
        def input_name(w, raw=raw):
            name = os.fsdecode(raw)
            write_xyz(os.path.join(w, name), sphere())
            return [name, "o.xyz"] + metrics
        out.append(Case("json_input_name_" + label, input_name, expect="ok",
                        outputs=["o.xyz", "m.json"], check=expect(("input", "path"), shown)))

    def output_name(w):
        return [_cloud(w), os.fsdecode(b"o\xfe\xff.xyz")] + metrics
    out.append(Case("json_output_name_not_utf8", output_name, expect="ok",
                    outputs=["m.json", os.fsdecode(b"o\xfe\xff.xyz")], protect=["in.xyz"],
                    check=expect(("output", "path"), "o\ufffd\ufffd.xyz")))
    return out


def cases():
    return (_input_cases() + _output_cases() + _folder_cases() + _commit_cases() +
            _write_failure_cases() + _display_cases() + _message_cases() + _thread_cases() +
            _json_cases())
