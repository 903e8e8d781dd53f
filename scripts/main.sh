#!/usr/bin/env bash
# Builds amos and runs the main job: a small version (--quick) of each of the study's six
# experiments, the CPG's rhythm (Fig. 6B) and one climbing trial, then the report bundle made
# from them — a miniature of results/study/report with every one of its figures.
#   scripts/main.sh [OUT_DIR]     (default out/; the bundle is OUT_DIR/report/index.html)
# Re-running resumes: finished runs are skipped, the bundle is rebuilt.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
build="${AMOS_BUILD_DIR:-$root/build}"
amos="$build/app/amos"
out="${1:-$root/out}"
mkdir -p "$out"

echo "== a climbing trial (wave gait, 8 cm step, rho1 = 0.5)"
"$amos" trial --gait wave --obstacle step:h=0.08 --rho1 0.5 --distance 1 --time-limit 180 --out "$out/demo/climb"
echo "== amos cpg (Fig. 6B: the CPG's rhythm against c)"
"$amos" cpg --out "$out/quick/cpg"
for e in weights convergence complex; do
  echo "== amos run $e --quick"
  "$amos" run "$e" --quick --out "$out/quick/$e"
done
# Experiments 4 and 5 use the learned-weights table just written (its quick grid is the
# heatmap's, so it covers both). Experiment 6 keeps its own table, the study's (11 cm, wave)
# cell (data/experiments/energy.json), as the full protocol does: the quick table has no 11 cm.
weights="$out/quick/weights/weights.json"
for e in heatmap transfer; do
  echo "== amos run $e --quick --weights $weights"
  "$amos" run "$e" --quick --weights "$weights" --out "$out/quick/$e"
done
echo "== amos run energy --quick"
"$amos" run energy --quick --out "$out/quick/energy"
echo "== amos report"
"$amos" report "$out"/quick/* "$out/demo/climb" --out "$out/report"
echo "report bundle: $out/report/index.html"
