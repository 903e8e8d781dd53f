#!/usr/bin/env bash
# Configures and builds amos (optimised, see CMakeLists.txt on Simbody and NDEBUG).
# The compiler's output goes to BUILD_DIR/build.log; the terminal gets a progress line at
# every tenth of the work (so a 15-minute cold build is not silent; a build with nothing to
# do prints one line), and the log's errors and tail if the build fails.
# AMOS_BUILD_VERBOSE=1 shows everything instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
build="${AMOS_BUILD_DIR:-$root/build}"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
if [ "${AMOS_BUILD_VERBOSE:-0}" = 1 ]; then
  exec cmake --build "$build" -j "$(nproc)" "$@"
fi
log="$build/build.log"
t0=$SECONDS
set +e
cmake --build "$build" -j "$(nproc)" "$@" 2>&1 | tee "$log" | {
  last=-10
  while IFS= read -r line; do
    # Only lines of real work: "Built target" lines alone (a no-op build) print nothing.
    if [[ $line =~ ^\[\ *([0-9]+)%\]\ (Building|Linking|Generating) ]]; then
      p=${BASH_REMATCH[1]}
      if ((p >= last + 10 || (p == 100 && last < 100))); then
        last=$p
        printf 'build: %3d%% after %d s\n' "$p" $((SECONDS - t0)) >&2
      fi
    fi
  done
}
rc=${PIPESTATUS[0]}
set -e
if [ "$rc" -ne 0 ]; then
  echo "build: failed (full output: $log); errors and the end of it:" >&2
  grep -E "error|Error" "$log" | head -n 40 >&2 || true
  tail -n 20 "$log" >&2
  exit "$rc"
fi
if ! grep -qE '^\[ *[0-9]+%\] (Building|Linking|Generating)' "$log"; then
  echo "build: up to date ($build)" >&2
  exit 0
fi
warnings=$(grep -c "warning:" "$log" || true)
echo "build: done in $((SECONDS - t0)) s, $warnings compiler warnings (log: $log)" >&2
