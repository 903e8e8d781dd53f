#!/usr/bin/env python3
"""Checks that the records committed under results/study/ read back (each results directory
through `amos merge`, which checks its manifest, every record and the grid's keys) and that
every report bundle there regenerates from them (issue #14): for each bundle, `amos report` is run again on the inputs its
manifest names, from the same relative paths, and the new bundle is compared with the
committed one file by file. Where results/study/report_inputs.json names the study bundle's
inputs, `amos report results/study --out ...` must give results/study/report too.

Usage: check_study_bundles.py AMOS [REPO_ROOT]

In a git checkout the committed state (HEAD) is checked, exported to a temporary directory,
so that a run appending to results/study while this runs cannot make it fail; outside git
(a source tarball) the tree itself is checked.

What "identical" means: every text file (Markdown, HTML, CSV, JSON, gnuplot scripts, SVG) is
compared byte for byte, except the one "made by amos X (commit Y)" line of README.md,
index.html and manifest.json, which names the binary that made the bundle and so differs
for every commit. PNG and PDF files are rasterised or embedded with the system's fonts, so
they are compared by their presence and, for PNG, their pixel size (GIF and MP4 animations
by presence); their bytes are compared too and a difference is reported, not failed. Exit 0 when all bundles match, 1 otherwise.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

GENERATOR = re.compile(r"amos [0-9][^ ]* \(commit [^)]*\)")  # also "(commit unknown)" outside git
GENERATOR_LINE = re.compile(r'^(Made by |<p>Made by |  "generator": )')


def committed_tree(root, tmp):
    """results/study of HEAD in tmp, or None when root is not a git checkout."""
    try:
        subprocess.run(["git", "-C", root, "rev-parse", "--is-inside-work-tree"], check=True,
                       capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    archive = subprocess.run(["git", "-C", root, "archive", "HEAD", "results/study"], check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
    return tmp


def manifests(tree, fmt):
    """(name, manifest) of each directory of tree/results/study whose manifest.json has format fmt."""
    study = os.path.join(tree, "results", "study")
    found = []
    for name in sorted(os.listdir(study)):
        path = os.path.join(study, name, "manifest.json")
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                m = json.load(f)
            if m.get("format") == fmt:
                found.append((name, m))
    return found


def bundles(tree):
    """(name, inputs) of each bundle in tree/results/study, inputs as the manifest lists them."""
    return [(name, [entry.split(":", 1)[0] for entry in m["inputs"]])
            for name, m in manifests(tree, "amos-report-1")]


def results_dirs(tree):
    """The amos run results directories in tree/results/study."""
    return [name for name, _ in manifests(tree, "amos-results-1")]


def files(top):
    out = set()
    for d, _, names in os.walk(top):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), top))
    return out


def normalised(data):
    lines = data.decode("utf-8").split("\n")
    return "\n".join(GENERATOR.sub("amos (generator)", l) if GENERATOR_LINE.match(l) else l
                     for l in lines)


def png_size(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def compare(committed, made):
    """Problems (failures) and notes (raster byte differences) between two bundle dirs."""
    problems, notes = [], []
    a, b = files(committed), files(made)
    problems += ["only in the committed bundle: " + f for f in sorted(a - b)]
    problems += ["only in the regenerated bundle: " + f for f in sorted(b - a)]
    for f in sorted(a & b):
        with open(os.path.join(committed, f), "rb") as x, open(os.path.join(made, f), "rb") as y:
            da, db = x.read(), y.read()
        if da == db:
            continue
        if f.endswith(".png"):
            if png_size(da) != png_size(db) or png_size(da) is None:
                problems.append(f"{f}: PNG size {png_size(da)} committed, {png_size(db)} regenerated")
            else:
                notes.append(f"{f}: same size, other pixels (fonts of this system)")
        elif f.endswith((".pdf", ".gif", ".mp4")):
            if not db:
                problems.append(f + ": empty when regenerated")
            else:
                notes.append(f"{f}: other bytes (fonts of this system)")
        else:
            try:
                same = normalised(da) == normalised(db)
            except UnicodeDecodeError:
                same = False
            if not same:
                problems.append(f + ": differs")
    return problems, notes


def remade(amos, tree, label, args, bundle, out, hint):
    """Runs `amos report ARGS --out OUT` in tree and compares OUT with the committed bundle
    results/study/BUNDLE, printing what differs (and hint) under label; True when they match."""
    run = subprocess.run([amos, "report", *args, "--out", out], cwd=tree, capture_output=True, text=True)
    if run.returncode != 0:
        print(f"{label}: amos report failed ({run.returncode}):\n{run.stderr}", file=sys.stderr)
        return False
    problems, notes = compare(os.path.join(tree, "results", "study", bundle), out)
    for n in notes:
        print(f"{label}: note: {n}")
    for p in problems:
        print(f"{label}: {p}", file=sys.stderr)
    if problems:
        print(f"{label}: {hint}", file=sys.stderr)
    return not problems


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    amos = os.path.realpath(sys.argv[1])
    root = os.path.realpath(sys.argv[2] if len(sys.argv) == 3 else
                            os.path.join(os.path.dirname(__file__), ".."))
    with tempfile.TemporaryDirectory() as tmp:
        export = os.path.join(tmp, "export")
        os.mkdir(export)
        tree = committed_tree(root, export) or root
        where = "HEAD" if tree == export else root
        found = bundles(tree)
        if not found:
            print(f"check_study_bundles: no report bundle in results/study of {where}", file=sys.stderr)
            return 1
        failed = False
        # The records pass the readers' checks: amos merge reads each results directory as a
        # resume or a report would (manifest fields, every record line, keys of the grid).
        for name in results_dirs(tree):
            run = subprocess.run([amos, "merge", os.path.join(tmp, "read", name), f"results/study/{name}",
                                  "--allow-incomplete"], cwd=tree, capture_output=True, text=True)
            if run.returncode != 0:
                print(f"results/study/{name}: its records do not read back ({run.returncode}):\n{run.stderr}",
                      file=sys.stderr)
                failed = True
            else:
                print(f"results/study/{name}: records read back ({run.stdout.strip()})")
        for name, inputs in found:
            if remade(amos, tree, f"results/study/{name}", inputs, name, os.path.join(tmp, "made", name),
                      f"does not regenerate from its records ({where}); remake it:\n"
                      f"  amos report {' '.join(inputs)} --out results/study/{name}"):
                print(f"results/study/{name}: regenerates from {len(inputs)} input{'' if len(inputs) == 1 else 's'} ({where})")
            else:
                failed = True
        # The command: results/study names its bundle's inputs (report_inputs.json), so
        # `amos report results/study --out results/study/report` remakes that bundle.
        if os.path.isfile(os.path.join(tree, "results", "study", "report_inputs.json")):
            if remade(amos, tree, "amos report results/study", ["results/study"], "report",
                      os.path.join(tmp, "made", "study-dir"),
                      "does not give results/study/report; make report_inputs.json list that bundle's "
                      "inputs, or remake the bundle with it"):
                print(f"amos report results/study: gives results/study/report ({where})")
            else:
                failed = True
        return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
