#!/usr/bin/env bash
# Builds amos and runs the whole test suite (long runs are labelled "long" and skipped;
# run them with: ctest --test-dir build -L long).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
build="${AMOS_BUILD_DIR:-$root/build}"
# The serial-link tests need pseudo-terminals; where there are none they skip (each says why).
if ! python3 -c 'import os; os.openpty()' 2>/dev/null; then
  echo "test: no pseudo-terminals here (devpts on /dev/pts): the serial-link and emulator tests are skipped" >&2
fi
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -LE long "$@"
