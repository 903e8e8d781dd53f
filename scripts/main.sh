#!/usr/bin/env bash
# Builds amos and runs the main job: for now a short demonstration trial on flat ground
# that prints its outcome.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" >/dev/null
build="${AMOS_BUILD_DIR:-$root/build}"
exec "$build/app/amos" trial --controller open-loop --time-limit 20 --out "${1:-$root/out/demo}" "${@:2}"
