#!/usr/bin/env python3
"""The repository is self-contained: nothing in it refers to a file that is not in it.

Two checks over every text file git knows (tracked, or new and not ignored; outside a git
checkout, every file under the root except build folders):

1. No reference to the project's outside notes (the specification, design and style notes, the
   reference notes on the papers, the MATLAB code and performance, or paths outside the tree),
   nor to a numbered section of one ("§" and an Arabic number, e.g. §9.10: the papers number
   their sections in Roman numerals, "C20 §IV-A", "[T21 §V-A]", which pass).
   A fact from a paper is cited by the paper (docs/method.md "References"), never by a note.
2. Every path that names a file of the tree (a word starting with one of the top folders, such
   as tests/sandbox/scenario_test.py, or a bare source-file name such as scenario_test.py) names
   a file or folder that exists.

    self_contained.py [ROOT]      exit 0 when clean, 1 with one line per finding
"""
import fnmatch
import os
import re
import subprocess
import sys

# Words that name the outside notes. Built from pieces so that this file does not match itself.
OUTSIDE = re.compile("|".join([
    r"\b" + "SP" + r"EC\b", r"\b" + "DES" + r"IGN\b", r"\b" + "STY" + r"LE\b",
    "papers" + r"\.md", "matlab-" + "reference", "performance-" + "notes", "perf-" + "notes",
    "ecosystem-" + "notes", "style-" + "anchors", r"\bshared/", r"\breference/", "/wo" + "rk/",
]))
# A section of an outside note: "§" and an Arabic number (the papers' sections are Roman).
NOTE_SECTION = re.compile("\u00a7" + r"\s?\d+(?:\.\d+)*")

TOP = ("docs", "tests", "tools", "scripts", "examples", "assets", "physics", "render",
       "controllers", "sandbox", ".ci")
# A path of the tree: a top folder at the start of a word (not inside build/..., out/...).
TREE_PATH = re.compile(r"(?<![\w./-])(?:" + "|".join(re.escape(t) for t in TOP) +
                       r")/[\w./*-]*[\w/*]")
# A bare source-file name: these are never generated, so each must exist somewhere in the tree.
SOURCE_NAME = re.compile(r"(?<![\w./${}-])[\w-]+\.(?:py|cpp|hpp|cmake|sh)\b")
# Files of other projects that comments name on purpose.
# and names of files a user makes or the build generates, named in the docs as examples.
EXTERNAL = {"b2_distance_joint.cpp", "box2dConfigVersion.cmake", "my_app.cpp", "stringnetConfig.cmake"}


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z", "-co", "--exclude-standard"], check=True,
                             capture_output=True).stdout.decode()
        files = [f for f in out.split("\0") if f]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, dirs, names in os.walk(root):
        dirs[:] = [x for x in dirs if not x.startswith("build") and x not in (".git", "out")]
        files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return files


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    me = os.path.relpath(os.path.abspath(__file__), root)
    files = sorted(tracked_files(root))
    names = {os.path.basename(f) for f in files}
    dirs = {os.path.dirname(f) for f in files}
    dirs |= {os.path.dirname(d) for d in list(dirs)}
    paths = set(files)
    findings = []

    def exists(p):
        p = p.rstrip("/.")
        if "*" in p:
            return any(fnmatch.fnmatch(f, p) for f in files)
        # A program named by its source (tools/sweep for tools/sweep.py).
        if p in paths or p + ".cpp" in paths or p + ".py" in paths or p in dirs or p in TOP or os.path.exists(os.path.join(root, p)):
            return True
        # A header named by its folder and file (controllers/dbscan.hpp for
        # controllers/include/stringnet/controllers/dbscan.hpp).
        head, tail = p.split("/", 1)
        return any(f.startswith(head + "/") and f.endswith("/" + tail) for f in files)

    for rel in files:
        if rel == me:
            continue
        try:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, IsADirectoryError, FileNotFoundError):
            continue  # binary files (PNG) and files deleted in the work tree
        for n, line in enumerate(lines, 1):
            for m in OUTSIDE.finditer(line):
                findings.append(f"{rel}:{n}: refers to an outside note ({m.group(0)!r})")
            for m in NOTE_SECTION.finditer(line):
                findings.append(f"{rel}:{n}: cites a section of an outside note ({m.group(0)!r}):"
                                " cite the paper (authors, venue, section, equation)")
            for m in TREE_PATH.finditer(line):
                if not exists(m.group(0)):
                    findings.append(f"{rel}:{n}: no such file or folder: {m.group(0)}")
            for m in SOURCE_NAME.finditer(line):
                if m.group(0) not in names and m.group(0) not in EXTERNAL:
                    findings.append(f"{rel}:{n}: no such file in the tree: {m.group(0)}")
    for f in findings:
        print(f)
    if findings:
        print(f"self_contained: {len(findings)} finding(s)", file=sys.stderr)
        return 1
    print(f"self_contained: {len(files)} files, no outside reference, every named file exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
