# SPDX-License-Identifier: BSD-3-Clause
"""What solt-resample's --help says about an option, for the scan tests and the scan
benchmark, which must work on CLIs with and without the newer stages' options (they pass
an option only when the CLI lists it)."""
import re
import subprocess


def help_text(cli):
    return subprocess.run([cli, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True).stdout


def has_option(text, option):
    return re.search(r"^\s*%s\b" % re.escape(option), text, re.M) is not None


def off_value(text, option):
    """The value that turns `option` off according to --help: "off" for `on|off`
    options, "0" when its help says 0 means off (or disables it); None when the option is
    absent or documents no off value. The help of an option is its line and up to two
    indented continuation lines."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if re.match(r"\s*%s\b" % re.escape(option), line):
            block = [line]
            for follow in lines[i + 1:i + 3]:
                if not follow.startswith("      ") or follow.strip().startswith("-"):
                    break
                block.append(follow)
            block = " ".join(block)
            if re.search(r"%s\s+on\|off" % re.escape(option), block):
                return "off"
            if re.search(r"\b0\b[^.;]{0,20}\b(off|disables?|none)\b", block):
                return "0"
            return None
    return None
