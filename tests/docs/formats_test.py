#!/usr/bin/env python3
"""docs/formats.md against what the tool writes: every documented CSV header and JSON key set.

Runs `reproduce --no-figures` (it writes the files of every folder command) and the single-point commands,
then, for each `### NAME (qualifier)` section of formats.md, reads the file (or stdout) it documents and
checks: a CSV header is exactly the documented columns in order (`<k>` standing for 1, 2, 3, ...); a JSON
document has every documented key that is not marked optional, no undocumented key, and its keys in the
documented order. A section the test cannot map to an output fails it, so the test grows with the page.

usage: formats_test.py HELICOSEIR FORMATS_MD
"""
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def parse_sections(text):
    """{(name, qualifier): [(field, optional)]} from the first table after each `### `NAME`` heading."""
    sections = {}
    current = None
    in_table = False
    for line in text.splitlines():
        heading = re.match(r"^### `([^`]+)`(?: \(([^)]*)\))?\s*$", line)
        if heading:
            current = (heading.group(1), heading.group(2) or "")
            sections[current] = []
            in_table = False
            continue
        if line.startswith("## "):
            current = None
            continue
        if current is None:
            continue
        row = re.match(r"^\| `([^`]+)`( \(optional\))? \|", line)
        if row:
            in_table = True
            sections[current].append((row.group(1), row.group(2) is not None))
        elif in_table and not line.startswith("|"):
            current = None  # only the first table documents the file
    return sections


def expand_columns(documented, header):
    """The documented columns with each run of `<k>` patterns repeated for k = 1, 2, ... as long as the header
    goes on with them (`im_<k>`, `krein_<k>` is im_1, krein_1, im_2, krein_2, ...)."""
    names = [name for name, _ in documented]
    expected = []
    i = 0
    while i < len(names):
        if "<k>" not in names[i]:
            expected.append(names[i])
            i += 1
            continue
        group = [names[i]]
        while i + len(group) < len(names) and "<k>" in names[i + len(group)]:
            group.append(names[i + len(group)])
        k = 1
        while header[len(expected):len(expected) + len(group)] == [g.replace("<k>", str(k)) for g in group]:
            expected.extend(g.replace("<k>", str(k)) for g in group)
            k += 1
        if k == 1:
            expected.extend(g.replace("<k>", "1") for g in group)  # none written: a mismatch below
        i += len(group)
    return expected


def check_csv(label, text, documented):
    header = text.splitlines()[0].split(",") if text else []
    expected = expand_columns(documented, header)
    if header != expected:
        fail(f"{label}: header {header} != documented {expected}")


def json_keys(value, prefix=""):
    """Dotted keys in document order; members of an array of objects under `[]`."""
    keys = []
    if isinstance(value, dict):
        for key, member in value.items():
            name = prefix + "." + key if prefix else key
            keys.append(name)
            keys.extend(json_keys(member, name))
    elif isinstance(value, list):
        for item in value:
            if isinstance(item, dict):
                for key in json_keys(item, prefix + "[]"):
                    if key not in keys:
                        keys.append(key)
    return keys


def check_json(label, text, documented):
    try:
        keys = json_keys(json.loads(text))
    except json.JSONDecodeError as error:
        fail(f"{label}: not JSON ({error})")
        return
    names = [name for name, _ in documented]
    for name, optional in documented:
        if not optional and name not in keys:
            fail(f"{label}: documented key {name} not written")
    undocumented = [key for key in keys if key not in names]
    if undocumented:
        fail(f"{label}: keys not documented: {undocumented}")
    written_in_doc_order = [key for key in names if key in keys]
    if [key for key in keys if key in names] != written_in_doc_order:
        fail(f"{label}: key order {keys} differs from the documented order")


def run(binary, *args, cwd):
    result = subprocess.run([binary, *args], cwd=cwd, capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        fail(f"helicoseir {' '.join(args)} exited {result.returncode}: {result.stderr.strip()}")
    return result.stdout


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def one(pattern):
    paths = sorted(glob.glob(pattern))
    if not paths:
        fail(f"no file {pattern}")
        return ""
    return read(paths[0])


def outputs(binary, work):
    """{(name, qualifier): (kind, text)} for every file and stdout formats.md documents."""
    b = lambda *args: run(binary, *args, cwd=work)
    r = os.path.join(work, "r")
    b("reproduce", "--no-figures", "--out", r)
    b("solve", "--alpha", "14.7", "--mode", "2", "--shape", os.path.join(work, "shape.csv"))
    b("stability", "--alpha", "14.7", "--mode", "2", "--eigenvectors", os.path.join(work, "ev2.csv"))
    b("stability", "--3d", "--alpha", "14.7", "--mode", "2", "--eigenvectors", os.path.join(work, "ev3.csv"))
    b("diagram", "--modes", "1-2", "--alpha-max", "20", "--onset", "--no-figures", "--out", os.path.join(work, "d"))
    # reproduce's runs in space draw no animation: a short one of its own for animation.csv.
    b("simulate", "--3d", "--mode", "2", "--omega", "12", "--time", "0.2", "--no-figures", "--out",
      os.path.join(work, "s3"))
    plane, space = os.path.join(r, "simulation_mode2"), os.path.join(r, "simulation3d_stable")
    return {
        ("critical", "stdout"): ("csv", b("critical", "--modes", "3")),
        ("critical --json", "stdout"): ("json", b("critical", "--modes", "3", "--json")),
        ("solve --json", "stdout"): ("json", b("solve", "--omega", "12", "--mode", "2", "--json")),
        ("shape.csv", "solve --shape"): ("csv", read(os.path.join(work, "shape.csv"))),
        ("branches.csv", ""): ("csv", read(os.path.join(r, "diagram", "branches.csv"))),
        ("special_points.csv", ""): ("csv", read(os.path.join(r, "diagram", "special_points.csv"))),
        ("shapes.csv", ""): ("csv", read(os.path.join(r, "diagram", "shapes.csv"))),
        ("onset_law.csv", ""): ("csv", read(os.path.join(work, "d", "onset_law.csv"))),
        ("stability --json", "stdout"): ("json", b("stability", "--omega", "12", "--mode", "2", "--json")),
        ("eigenvectors.csv", "stability --eigenvectors, in the plane"): ("csv", read(os.path.join(work, "ev2.csv"))),
        ("stability.csv", ""): ("csv", read(os.path.join(r, "stability", "stability.csv"))),
        ("diagram_stable.csv", ""): ("csv", read(os.path.join(r, "stability", "diagram_stable.csv"))),
        ("diagram_unstable.csv", ""): ("csv", read(os.path.join(r, "stability", "diagram_unstable.csv"))),
        ("unstable_modes_alpha<A>_mode<N>.csv", ""):
            ("csv", one(os.path.join(r, "stability", "unstable_modes_alpha*_mode*.csv"))),
        ("stability --3d --json", "stdout"):
            ("json", b("stability", "--3d", "--omega", "12", "--mode", "2", "--json")),
        ("eigenvectors.csv", "stability --3d --eigenvectors"): ("csv", read(os.path.join(work, "ev3.csv"))),
        ("stability3d.csv", ""): ("csv", read(os.path.join(r, "stability3d", "stability3d.csv"))),
        ("flutter_windows.csv", ""): ("csv", read(os.path.join(r, "stability3d", "flutter_windows.csv"))),
        ("diagram_3d_runs.csv", ""): ("csv", read(os.path.join(r, "stability3d", "diagram_3d_runs.csv"))),
        ("diagram_3d_edges.csv", ""): ("csv", read(os.path.join(r, "stability3d", "diagram_3d_edges.csv"))),
        ("paper_cases.csv", ""): ("csv", read(os.path.join(r, "stability3d", "paper_cases.csv"))),
        ("summary.json", "simulate"): ("json", read(os.path.join(plane, "summary.json"))),
        ("history.csv", "simulate"): ("csv", read(os.path.join(plane, "history.csv"))),
        ("trajectory.csv", "simulate"): ("csv", read(os.path.join(plane, "trajectory.csv"))),
        ("frames.csv", "simulate"): ("csv", read(os.path.join(plane, "frames.csv"))),
        ("animation.csv", "simulate"): ("csv", read(os.path.join(plane, "animation.csv"))),
        ("summary.json", "simulate --3d"): ("json", read(os.path.join(space, "summary.json"))),
        ("timing.json", "simulate, in the plane and in space"): ("json", read(os.path.join(space, "timing.json"))),
        ("history.csv", "simulate --3d"): ("csv", read(os.path.join(space, "history.csv"))),
        ("trajectory.csv", "simulate --3d"): ("csv", read(os.path.join(space, "trajectory.csv"))),
        ("frames.csv", "simulate --3d"): ("csv", read(os.path.join(space, "frames.csv"))),
        ("animation.csv", "simulate --3d"): ("csv", read(os.path.join(work, "s3", "animation.csv"))),
        ("residuals.csv", ""): ("csv", read(os.path.join(r, "comparison", "residuals.csv"))),
        ("comparison_points.csv", ""): ("csv", read(os.path.join(r, "comparison", "comparison_points.csv"))),
        ("critical.csv", ""): ("csv", read(os.path.join(r, "critical.csv"))),
        ("shape_alpha<A>_mode<N>.csv", ""): ("csv", one(os.path.join(r, "shape_alpha*_mode*.csv"))),
    }


def main():
    binary, formats = sys.argv[1], sys.argv[2]
    sections = parse_sections(read(formats))
    if len(sections) < 30:
        fail(f"only {len(sections)} sections parsed from {formats}: the markup changed")
    with tempfile.TemporaryDirectory() as work:
        written = outputs(binary, work)
        plane_timing = read(os.path.join(work, "r", "simulation_mode2", "timing.json"))
    for section, documented in sections.items():
        label = f"{section[0]} ({section[1]})" if section[1] else section[0]
        if not documented:
            fail(f"{label}: no table parsed")
        elif section not in written:
            fail(f"{label}: documented, but this test does not know which output it is")
        else:
            kind, text = written[section]
            (check_csv if kind == "csv" else check_json)(label, text, documented)
    timing = sections.get(("timing.json", "simulate, in the plane and in space"), [])
    check_json("timing.json (simulate, in the plane)", plane_timing, timing)
    for section in written:
        if section not in sections:
            fail(f"{section[0]} ({section[1]}): the test reads it, formats.md has no such section")
    print(f"{len(sections)} sections checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
