#!/usr/bin/env bash
# Builds amos and runs the test suite (ctest), all but the tests labelled "long" (full
# learning runs), which it names. ctest's own output (two lines per test) goes to
# BUILD_DIR/ctest.log; the terminal gets a progress line at every tenth of the tests, the
# summary, and on failure the failed tests with their output. AMOS_TEST_VERBOSE=1 shows
# ctest's output instead. Extra arguments go to ctest (e.g. -R Render).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
build="${AMOS_BUILD_DIR:-$root/build}"

long=$(ctest --test-dir "$build" -N -L long | sed -n 's/^ *Test *#[0-9]*: //p' | paste -sd, - | sed 's/,/, /g')
[ -n "$long" ] && printf 'test: not run, labelled long (full learning runs):\n      %s\n      run them with: %s\n' \
  "$long" "ctest --test-dir ${build#"$PWD"/} -L long" >&2
# The serial-link tests need pseudo-terminals; where there are none they skip (each says why).
if ! python3 -c 'import os; os.openpty()' 2>/dev/null; then
  echo "test: no pseudo-terminals here (devpts on /dev/pts): the serial-link and emulator tests are skipped" >&2
fi

args=(--test-dir "$build" --output-on-failure -j "$(nproc)" -LE long "$@")
if [ "${AMOS_TEST_VERBOSE:-0}" = 1 ]; then
  exec ctest "${args[@]}"
fi
log="$build/ctest.log"
t0=$SECONDS
set +e
ctest "${args[@]}" 2>&1 | tee "$log" | {
  last=-10
  while IFS= read -r line; do
    # " 12/789 Test  #3: ..." : one line per finished test.
    if [[ $line =~ ^\ *([0-9]+)/([0-9]+)\ Test ]]; then
      p=$((100 * BASH_REMATCH[1] / BASH_REMATCH[2]))
      if ((p >= last + 10)); then
        last=$p
        printf 'test: %3d%% of %d tests after %d s\n' "$p" "${BASH_REMATCH[2]}" $((SECONDS - t0)) >&2
      fi
    fi
  done
}
rc=${PIPESTATUS[0]}
set -e
# ctest's summary: "N% tests passed, ...", the skipped and the failed tests.
sed -n '/tests passed, /,$p' "$log" | grep -v '^Total Test time\|^Errors while running CTest\|^$' >&2 || true
if [ "$rc" -ne 0 ]; then
  echo "test: failed (full output: $log); the failed tests' output:" >&2
  awk '/\*\*\*(Failed|Timeout|Exception)/{show=1; print; next} /^ *([0-9]+\/[0-9]+ Test|Start )/{show=0} show' "$log" |
    tail -n 200 >&2
  echo "test: re-run the failed ones with: ctest --test-dir $build --rerun-failed --output-on-failure" >&2
  exit "$rc"
fi
echo "test: done in $((SECONDS - t0)) s (log: $log)" >&2
