#!/usr/bin/env bash
# Builds amos and runs the whole test suite (long runs are labelled "long" and skipped;
# run them with: ctest --test-dir build -L long).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
build="${AMOS_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -LE long "$@"
