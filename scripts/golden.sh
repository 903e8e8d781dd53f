#!/usr/bin/env bash
# Characterisation outputs of one amos binary, for refactorings that must not change
# behaviour (#15): every command's --help, short trials over each obstacle kind and gait,
# refused specs, short learning runs, tiny experiment runs (energy too), energy-study, the CPG rhythm and
# report bundles (robot, log, validate and emulate are covered by tests/bridge). Usage:
#   scripts/golden.sh AMOS OUTDIR        # writes OUTDIR (replaced)
#   diff -r OUT_BEFORE OUT_AFTER         # must print nothing
# Lines naming the version, commit, date, host or timings are dropped, since they differ
# between any two builds or runs; everything else is compared byte for byte.
set -uo pipefail
amos="$(realpath "$1")"
out="$2"
root="$(cd "$(dirname "$0")/.." && pwd)"
rm -rf "$out" && mkdir -p "$out"
out="$(realpath "$out")"
cd "$root"
n=0
# run NAME ARGS...: stdout, stderr and exit code of one command, stripped of volatile lines.
run() {
  local name="$1"; shift
  n=$((n + 1))
  "$amos" "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
}
for c in bench calibrate-energy cpg emulate energy-study learn log merge render report robot run \
  trial validate; do
  run "help-$c" "$c" --help
done
run help-top --help
for spec in none step:h=0.08 pen:h=0.06 arena:h=0.04 hetero:left=0.04,right=0.08 \
  slanted:h=0.06,angle=30 valley:h=0.08,centre=0.04 stairs:h=0.04,lengths=0.1/0.1 \
  ramp:h=0.11 carpet:h=0.11; do
  safe="${spec//[:=,\/]/_}"
  run "trial-$safe" trial --obstacle "$spec" --time-limit 3 --rho1 0.3 --json --out "$out/trial-$safe.d"
done
for g in wave tetrapod caterpillar intermixed slow-tripod fast-tripod; do
  run "trial-gait-$g" trial --gait "$g" --time-limit 2 --json
done
run trial-openloop trial --controller open-loop --time-limit 2 --json
run trial-c trial --c 0.07 --time-limit 2 --json
for bad in step:h=-1 step step:h=0.05,foo=1 blob:h=1 hetero:left=0.04 valley:h=0.04,centre=0.08 \
  stairs:h=0.04,lengths=0.1/x carpet:h=0.11,friction=-1 ramp:h=0.1,length=0; do
  safe="${bad//[:=,\/]/_}"
  run "bad-$safe" trial --obstacle "$bad" --time-limit 1
done
run bad-gait trial --gait trot --time-limit 1
run bad-c trial --c 0.5 --time-limit 1
run learn learn --max-time 40 --episode-limit 20 --json --out "$out/learn.d"
run learn-auto learn --autonomous --max-time 30 --json --out "$out/learn-auto.d"
for e in convergence weights complex heatmap transfer energy; do
  run "list-$e" run "$e" --list --out "$out/list-$e.d"
done
run run-weights run weights --quick --heights 0.02 --gaits wave,fast-tripod --trials 1 --time-limit 60 \
  --jobs 2 --out "$out/run-weights.d"
run run-heatmap run heatmap --quick --heights 0.04 --gaits wave --trials 2 --rho1 0.3 --time-limit 8 \
  --jobs 2 --out "$out/run-heatmap.d"
run run-complex run complex --quick --obstacles step8 --trials 1 --time-limit 30 --jobs 2 \
  --out "$out/run-complex.d"
run cpg cpg --c-step 0.01 --json --out "$out/cpg.d"
# The trial records of experiment 6 (records/TrialRecord.h), its tables and sections. (Not
# transfer: amos robot's current log runs on the wall clock, so its energy differs run to run.)
run run-energy run energy --quick --obstacles carpet11,none --omegas 1 --trials 1 --rho1 0.3 --time-limit 4 \
  --series first --jobs 2 --out "$out/run-energy.d"
run report-energy report "$out/run-energy.d" --out "$out/report-energy.d"
run energy-study energy-study --rho1 0.3 --reps 1 --time-limit 20 --json --out "$out/energy-study.d"
run report report "$out/run-weights.d" "$out/run-heatmap.d" "$out/run-complex.d" "$out/trial-step_h_0.08.d" "$out/cpg.d" \
  --out "$out/report.d"
run report-weights report "$out/run-weights.d" --out "$out/report-weights.d"
# Volatile parts: in JSON the keys naming version, commit, dates, host and timings; in other
# text the lines that carry them; everywhere this run's absolute paths and temporary names.
find "$out" -type f \( -name '*.png' -o -name '*.gif' -o -name '*.pdf' \) -delete
python3 - "$out" "$root" <<'PY'
import json, os, re, sys
out, root = sys.argv[1], sys.argv[2]
volatile = {"amos_version", "version", "commit", "git_commit", "generator", "date", "date_utc", "created", "started", "finished", "host", "hostname",
            "machine", "wall_s", "elapsed_s", "cpu_s", "real_time_factor", "cpu_real_time_factor", "peak_rss_mb",
            "wall_time_s", "breakdown_us_per_step", "time_stamp", "timestamp"}
line_pat = re.compile(r"commit [0-9a-f]{7}|git_commit|[0-9]{4}-[0-9]{2}-[0-9]{2}[T ][0-9]{2}:[0-9]{2}|wall|elapsed|real.time|"
                      r"in [0-9.]+ ?(s|min)\b|/s\b|µs|us/step|\bRSS\b")
def paths(t):
    t = re.sub(r"\.tmp-?[A-Za-z0-9]{6}", ".tmpXXXXXX", t.replace(out, "OUT").replace(root, "ROOT"))
    return re.sub(r"\.tmp[0-9]+-[0-9]+", ".tmpXXXXXX", t)
def clean(v):
    if isinstance(v, dict): return {k: clean(x) for k, x in v.items() if k not in volatile}
    if isinstance(v, list): return [clean(x) for x in v]
    return paths(v) if isinstance(v, str) else v
for d, _, files in os.walk(out):
    for f in files:
        p = os.path.join(d, f)
        t = open(p, encoding="utf-8", errors="surrogateescape").read()
        try:
            if f.endswith(".json"): t = json.dumps(clean(json.loads(t)), indent=1, sort_keys=True) + "\n"
            elif f.endswith(".jsonl"):  # sorted: parallel runs finish in any order
                t = "".join(sorted(json.dumps(clean(json.loads(l)), sort_keys=True) + "\n" for l in t.splitlines() if l.strip()))
            elif f.endswith(".csv"):  # without the columns of wall-clock time
                rows = [l.split(",") for l in paths(t).splitlines()]
                drop = {i for i, h in enumerate(rows[0]) if h in volatile} if rows else set()
                t = "".join(",".join(c for i, c in enumerate(r) if i not in drop) + "\n" for r in rows)
            elif f.endswith(".stdout") and t.lstrip().startswith("{"): t = json.dumps(clean(json.loads(t)), indent=1, sort_keys=True) + "\n"
            else: raise ValueError
        except ValueError:
            t = "".join(l for l in paths(t).splitlines(True) if not line_pat.search(l))
        open(p, "w", encoding="utf-8", errors="surrogateescape").write(t)
PY
echo "golden: $n commands -> $out"
