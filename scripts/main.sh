#!/usr/bin/env bash
# Builds amos and runs the main job: a small version (--quick) of each of the study's six
# experiments plus one climbing trial, then the report bundle made from them.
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
for e in weights convergence complex; do
  echo "== amos run $e --quick"
  "$amos" run "$e" --quick --out "$out/quick/$e"
done
# The later experiments use the learned-weights table just written.
weights="$out/quick/weights/weights.json"
for e in heatmap energy transfer; do
  echo "== amos run $e --quick --weights $weights"
  "$amos" run "$e" --quick --weights "$weights" --out "$out/quick/$e"
done
echo "== amos report"
"$amos" report "$out"/quick/* "$out/demo/climb" --out "$out/report"
echo "report bundle: $out/report/index.html"
