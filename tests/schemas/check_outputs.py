#!/usr/bin/env python3
"""Runs real amos commands and validates every JSON file and --json output they write
against its schema in docs/schemas/ (ctest runs one GROUP per test).

usage: check_outputs.py AMOS_EXE SCHEMA_DIR GROUP [--keep DIR]
GROUP: trial | learn | run | studies | calibrate | bridge | report | negative
  negative: a real trial summary with a stray key, an old spelling, a fact repeated in
            "energetics" or a key missing must each fail its schema (a broken writer is caught).
Besides the schemas, every JSON key and CSV column must follow the naming convention
(lower snake_case; the robot's joint and leg names as spelt), docs/results.md "Key names".
--keep DIR: leave the outputs in DIR (default: a temporary directory, removed).
Exit 0: all valid; 1: an output does not match its schema or a command failed.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    sys.exit("check_outputs: the Python module jsonschema is missing (Debian package python3-jsonschema); "
             "run scripts/install-deps.sh")


NAME_OK = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")
# Objects keyed by proper names (joints TC/CTr/..., legs R0.., motors TR0..) or by run keys.
NAMED_MAPS = {"energy_by_group_ws", "energy_by_leg_ws", "energy_by_motor_ws", "swing_ctr_threshold", "runs"}
# The robot's proper names, kept as spelt where they are part of a CSV column (cmd_TR0, angle_BJ_rad).
PROPER = ({"BJ", "TC", "CTr", "FTi"} | {l + s + str(i) for l in "TCF" for s in "RL" for i in range(3)}
          | {s + str(i) for s in "RL" for i in range(3)})


def bad_columns(header):
    """The columns of a CSV header that are not lower snake_case (apart from proper names)."""
    return [c for c in header.split(",")
            if not c or not all(NAME_OK.match(t) or t in PROPER for t in c.split("_"))]


def bad_names(doc, path="", out=None):
    """The keys of DOC that are not lower snake_case, as JSON paths."""
    out = [] if out is None else out
    if isinstance(doc, dict):
        for k, v in doc.items():
            p = path + "/" + k
            if not NAME_OK.match(k):
                out.append(p)
            if k not in NAMED_MAPS:
                bad_names(v, p, out)
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            bad_names(v, "%s/%d" % (path, i), out)
    return out


class Checker:
    def __init__(self, amos, schema_dir, work):
        self.amos, self.schema_dir, self.work = amos, schema_dir, work
        self.schemas = {}
        self.failures = []
        self.checked = 0

    def schema(self, name):
        if name not in self.schemas:
            path = os.path.join(self.schema_dir, name + ".schema.json")
            with open(path) as f:
                s = json.load(f)
            jsonschema.Draft202012Validator.check_schema(s)
            self.schemas[name] = jsonschema.Draft202012Validator(s)
        return self.schemas[name]

    def run(self, name, args, timeout=60):
        """Runs amos ARGS in the work directory; returns its stdout (also in NAME.out; stderr in NAME.err)."""
        err = os.path.join(self.work, name + ".err")
        with open(err, "w") as e:
            p = subprocess.run([self.amos] + args, cwd=self.work, stdout=subprocess.PIPE, stderr=e,
                               timeout=timeout, text=True)
        with open(os.path.join(self.work, name + ".out"), "w") as o:
            o.write(p.stdout)
        if p.returncode != 0:
            with open(err) as e:
                raise RuntimeError("amos %s exited %d:\n%s" % (" ".join(args), p.returncode, e.read()[-2000:]))
        return p.stdout

    def errors(self, schema, instance):
        return sorted(self.schema(schema).iter_errors(instance), key=lambda e: list(e.absolute_path))

    def check(self, schema, instance, what):
        self.checked += 1
        for k in bad_names(instance):
            self.failures.append("%s: key %s breaks the naming convention (lower snake_case, docs/results.md)" % (what, k))
        errs = self.errors(schema, instance)
        for e in errs[:10]:
            path = "/".join(str(p) for p in e.absolute_path) or "(top level)"
            self.failures.append("%s does not match %s.schema.json at %s: %s" % (what, schema, path, e.message))

    def check_stdout(self, schema, out, what):
        """--json: stdout is exactly one JSON document."""
        try:
            doc = json.loads(out)
        except ValueError as e:
            self.failures.append("%s: stdout is not one JSON document (%s): %r" % (what, e, out[:300]))
            return None
        self.check(schema, doc, what)
        return doc

    def check_file(self, schema, path):
        with open(os.path.join(self.work, path)) as f:
            doc = json.load(f)
        self.check(schema, doc, path)
        return doc

    def check_csv(self, path):
        """The header of a CSV file amos wrote follows the naming convention too."""
        with open(os.path.join(self.work, path)) as f:
            header = f.readline().rstrip("\n")
        self.checked += 1
        for col in bad_columns(header):
            self.failures.append("%s: column %r breaks the naming convention (docs/results.md)" % (path, col))

    def check_csvs(self, top):
        for d, _, files in sorted(os.walk(os.path.join(self.work, top))):
            for f in sorted(files):
                if f.endswith(".csv"):
                    self.check_csv(os.path.relpath(os.path.join(d, f), self.work))

    def check_lines(self, schema, path):
        with open(os.path.join(self.work, path)) as f:
            lines = f.read().splitlines()
        if not lines:
            self.failures.append(path + ": no records")
        for i, line in enumerate(lines, 1):
            self.check(schema, json.loads(line), "%s:%d" % (path, i))


def group_trial(c):
    out = c.run("trial", ["trial", "--time-limit", "2", "--out", "trial", "--json"])
    c.check_stdout("trial-summary", out, "amos trial --json")
    c.check_file("trial-summary", "trial/summary.json")
    c.check_csvs("trial")


def group_learn(c):
    out = c.run("learn", ["learn", "--max-time", "3", "--out", "learn", "--json"])
    c.check_stdout("learn-summary", out, "amos learn --json")
    c.check_file("learn-summary", "learn/summary.json")
    c.check_file("rho1", "learn/rho1.json")
    c.check_csvs("learn")


def group_run(c):
    # A trial experiment and a learning one, one short run each, every series kept.
    c.run("run-heatmap", ["run", "heatmap", "--heights", "0.02", "--gaits", "wave", "--configs", "learned",
                          "--trials", "1", "--time-limit", "2", "--rho1", "0.1", "--series", "all", "--jobs", "1",
                          "--out", "heatmap"])
    c.run("run-weights", ["run", "weights", "--heights", "0.02", "--gaits", "wave", "--trials", "1",
                          "--time-limit", "2", "--series", "all", "--jobs", "1", "--out", "weights"])
    for d in ("heatmap", "weights"):
        c.check_file("manifest", d + "/manifest.json")
        c.check_lines("record", d + "/records.jsonl")
    c.check_file("weights", "weights/weights.json")
    c.check_file("trial-summary", "heatmap/series/h=0.020/c=0.03/config=learned/rep=0/summary.json")
    c.check_file("learn-summary", "weights/series/h=0.020/c=0.03/rep=0/summary.json")
    c.check_csvs("heatmap")
    c.check_csvs("weights")
    # The manifests of the results committed under results/ (their records may hold old spellings).
    repo = os.path.dirname(os.path.dirname(c.schema_dir))
    for d, _, files in sorted(os.walk(os.path.join(repo, "results"))):
        if "manifest.json" in files:  # a results directory's, or a committed report bundle's
            path = os.path.join(d, "manifest.json")
            with open(path) as f:
                bundle = json.load(f).get("format", "").startswith("amos-report-")
            c.check_file("report-manifest" if bundle else "manifest", path)


def group_studies(c):
    out = c.run("bench", ["bench", "--seconds", "1", "--learning-seconds", "1", "--json"])
    c.check_stdout("bench", out, "amos bench --json")
    out = c.run("energy-study", ["energy-study", "--reps", "1", "--time-limit", "1", "--out", "study", "--json"])
    c.check_stdout("energy-study", out, "amos energy-study --json")
    c.check_file("energy-study", "study/energy_study.json")
    c.check_csvs("study")
    out = c.run("cpg", ["cpg", "--c-step", "0.03", "--out", "cpg", "--json"])
    c.check_stdout("cpg-rhythm", out, "amos cpg --json")
    c.check_file("cpg-rhythm", "cpg/cpg_rhythm.json")
    c.check_csvs("cpg")


def group_calibrate(c):
    # The fit at the real robot's 27 Hz alone (--compare-rate 0): two 1 m walks, ~15 s.
    os.makedirs(os.path.join(c.work, "cal"), exist_ok=True)
    out = c.run("calibrate", ["calibrate-energy", "--compare-rate", "0", "--out", "cal/energy_fit.json", "--json"],
                timeout=110)
    c.check_stdout("calibrate-energy", out, "amos calibrate-energy --json")
    c.check_file("calibrate-energy", "cal/energy_fit.json")
    shipped = os.path.join(os.path.dirname(c.schema_dir), "..", "data", "calibration", "energy_fit.json")
    c.check_file("calibrate-energy", os.path.normpath(shipped))


SKIP = 77  # ctest's SKIP_RETURN_CODE for these tests (CMakeLists.txt)


def pty_unavailable():
    """Why no pseudo-terminal opens here (a chroot or container without devpts), or ''."""
    try:
        m, s = os.openpty()
    except OSError as e:
        return "openpty: %s" % e.strerror
    os.close(m)
    os.close(s)
    return ""


def group_bridge(c):
    """amos robot and amos log on amos emulate's pty, then amos validate of the robot's log."""
    why = pty_unavailable()
    if why:
        print("SKIP: the bridge group needs a pseudo-terminal (devpts on /dev/pts): " + why)
        sys.exit(SKIP)
    err = open(os.path.join(c.work, "emulate.err"), "w")
    emu = subprocess.Popen([c.amos, "emulate", "--log", "truth.csv", "--pacing", "lockstep"], cwd=c.work,
                           stdout=subprocess.PIPE, stderr=err, text=True)
    try:
        dev = emu.stdout.readline().strip()
        if not dev.startswith("/dev/"):
            raise RuntimeError("amos emulate printed %r instead of its pty" % dev)
        out = c.run("robot", ["robot", "--port", dev, "--duration", "2", "--log", "robot.csv", "--json"])
        c.check_stdout("robot", out, "amos robot --json")
        c.check_file("current-log-summary", "robot.csv.summary.json")
        out = c.run("log", ["log", "--port", dev, "--duration", "1", "--log", "log.csv", "--json"])
        c.check_stdout("robot", out, "amos log --json")
    finally:
        emu.send_signal(signal.SIGTERM)
        emu.wait(10)
        err.close()
    out = c.run("validate", ["validate", "robot.csv", "--out", "val", "--json"])
    c.check_stdout("validation", out, "amos validate --json")
    c.check_file("validation", "val/validation.json")
    for f in ("robot.csv", "log.csv", "truth.csv"):
        c.check_csv(f)
    c.check_csvs("val")


def group_report(c):
    group_trial(c)
    c.run("report", ["report", "trial", "--out", "bundle"])
    c.check_file("report-manifest", "bundle/manifest.json")
    c.check_csvs("bundle")


def group_negative(c):
    """The schemas reject what the naming rules forbid: a real summary, broken in each of the ways below."""
    out = c.run("trial", ["trial", "--time-limit", "1", "--json"])
    good = json.loads(out)
    broken = {
        "a stray key": dict(good, stray_key=1),
        "an old spelling (energy_Ws)": dict(good, energy_Ws=good["energy_ws"]),
        "a fact repeated in energetics": dict(good, energetics=dict(good["energetics"], energy_ws=good["energy_ws"])),
        "a missing key": {k: v for k, v in good.items() if k != "energy_ws"},
        "the old outcome ended": dict(good, outcome="ended"),
    }
    if c.errors("trial-summary", good):
        c.failures.append("the unbroken summary does not match: %s" % c.errors("trial-summary", good)[0].message)
    for what, doc in broken.items():
        c.checked += 1
        if not c.errors("trial-summary", doc):
            c.failures.append("trial-summary.schema.json accepts a summary with " + what)


GROUPS = {"trial": group_trial, "learn": group_learn, "run": group_run, "studies": group_studies,
          "calibrate": group_calibrate, "bridge": group_bridge, "report": group_report, "negative": group_negative}


def main(argv):
    keep = None
    if "--keep" in argv:
        i = argv.index("--keep")
        keep = argv[i + 1]
        del argv[i:i + 2]
    if len(argv) != 4 or argv[3] not in GROUPS:
        sys.exit(__doc__)
    amos, schema_dir, group = os.path.abspath(argv[1]), os.path.abspath(argv[2]), argv[3]
    work = os.path.abspath(keep) if keep else tempfile.mkdtemp(prefix="amos-schemas-")
    os.makedirs(work, exist_ok=True)
    c = Checker(amos, schema_dir, work)
    try:
        GROUPS[group](c)
    except (RuntimeError, subprocess.TimeoutExpired, OSError, ValueError, KeyError) as e:
        c.failures.append("%s: %s" % (group, e))
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)
    for f in c.failures:
        print("FAIL: " + f)
    print("check_outputs %s: %d outputs checked, %d failures" % (group, c.checked, len(c.failures)))
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
