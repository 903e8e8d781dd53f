#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (GCC,
# -DAMOS_SANITIZE=ON, every UB report fatal) in build-asan/ and runs ctest without the
# "long" label. Any sanitizer report fails a test and so the script. See docs/reliability.md.
#   AMOS_ASAN_BUILD_DIR  build directory (default build-asan)
#   extra arguments go to ctest (e.g. -R Codec)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
build="${AMOS_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="$(nproc)"; ((jobs > 2)) && jobs=2
start=$(date +%s)
# RelWithDebInfo is -O2 -g here (see CMakeLists.txt): line numbers in reports.
# -Wno-array-bounds: GCC 12 warns about Simbody's inlined Mat/Vec stride loop in the
# default Rotation() (SimTKcommon/internal/Vec.h:784, from model/Obstacles.cpp), a false
# positive that the instrumented build multiplies; ASan checks those accesses at run time.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAMOS_SANITIZE=ON \
      -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=all -Wno-array-bounds" >/dev/null
cmake --build "$build" -j "$jobs"
built=$(date +%s)

# Simbody, SUNDIALS and Boost come uninstrumented from Debian; the suppression files name
# the few reports that originate inside them (each entry is explained in the file).
supp="$root/scripts/sanitizer-suppressions"
export ASAN_OPTIONS="abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# The closed-loop learning runs are labelled long (their own executable), so -LE long
# leaves them out; under ASan one takes over ten minutes.
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE long "$@"
end=$(date +%s)
echo "sanitize: ASan+UBSan build $((built - start)) s, tests $((end - built)) s"
