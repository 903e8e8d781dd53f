#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan+UBSan, build-fuzz/) and runs each
# for SECONDS (default 10) from the seed corpus in tests/fuzz/corpus/<target>/. Fails on
# any crash, sanitizer report, leak, timeout or broken invariant; prints the inputs tried
# per target. Crashing inputs are left in build-fuzz/artifacts/. See docs/reliability.md.
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 600 codec obstacle
#   AMOS_FUZZ_BUILD_DIR   build directory (default build-fuzz)
#   AMOS_FUZZ_ARGS        extra libFuzzer flags (e.g. "-jobs=2 -workers=2")
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-10}"
shift || true
[[ "$seconds" =~ ^[0-9]+$ ]] && ((seconds > 0)) || { echo "fuzz.sh: SECONDS must be a positive integer" >&2; exit 2; }

"$root/scripts/install-deps.sh"
need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  echo "fuzz.sh: installing ${need[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

build="${AMOS_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="$(nproc)"; ((jobs > 2)) && jobs=2
t0=$(date +%s)
# Only the libraries that have parsers are built (the readers in experiments/ and bridge/;
# not the amos executable, not the GoogleTest suites);
# all of them instrumented for coverage (fuzzer-no-link) and with ASan/UBSan, UB fatal.
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DAMOS_SANITIZE=ON -DAMOS_FUZZ=ON -DAMOS_MODULES="control;energetics;model;bridge;sim;experiments;reports;app" \
      -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link -fno-sanitize-recover=all" >/dev/null
cmake --build "$build" -j "$jobs" --target amos_fuzz
t1=$(date +%s)
echo "fuzz.sh: built the fuzz targets in $((t1 - t0)) s"

targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(answer_framer command_parser codec serial_config description obstacle
           electrical_params rho1 controller_state trajectory_csv report_inputs
           records manifest experiment weights robot_log)
fi
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
mkdir -p "$build/artifacts" "$build/logs"
failed=()
printf '%-20s %12s %10s %8s  %s\n' target inputs exec/s corpus result
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz.sh: no target $t" >&2; failed+=("$t"); continue; }
  seeds="$root/tests/fuzz/corpus/$t"
  work="$build/corpus/$t"   # grows with what the fuzzer finds; the repo's seeds stay small
  mkdir -p "$work"
  dict=(); maxlen=16384
  case "$t" in
    serial_config|description|electrical_params|rho1|controller_state|records|manifest|experiment|weights)
      dict=(-dict="$root/tests/fuzz/json.dict") ;;
    obstacle) dict=(-dict="$root/tests/fuzz/obstacle.dict"); maxlen=512 ;;
    trajectory_csv|report_inputs|robot_log) dict=(-dict="$root/tests/fuzz/csv.dict"); maxlen=4096 ;;
    answer_framer|command_parser|codec) maxlen=512 ;;
  esac
  log="$build/logs/$t.log"
  rc=0
  # shellcheck disable=SC2086
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$maxlen" \
         -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "${dict[@]}" \
         ${AMOS_FUZZ_ARGS:-} "$work" "$seeds" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  units=$(find "$work" -type f | wc -l)
  if ((rc == 0)); then res=ok; else res="FAILED (exit $rc, log $log)"; failed+=("$t"); fi
  printf '%-20s %12s %10s %8s  %s\n' "$t" "${runs:-?}" "${speed:-?}" "$units" "$res"
  if ((rc != 0)); then grep -m1 -A25 -E "ERROR|runtime error|invariant failed|deadly signal|Timeout|uncaught" "$log" | head -40 >&2 || tail -30 "$log" >&2; fi
done
echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each, $(( $(date +%s) - t1 )) s of fuzzing"
if ((${#failed[@]})); then
  echo "fuzz.sh: FAILED: ${failed[*]} (crashing inputs in $build/artifacts/)" >&2
  exit 1
fi
