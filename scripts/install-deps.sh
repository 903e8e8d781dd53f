#!/usr/bin/env bash
# Installs the Debian packages amos needs, only those that are missing. apt's own output
# (about 1 500 lines on a bare Debian 12, and a harmless update-alternatives error about
# PETSc) goes to a log file; the terminal gets a summary, or the log's tail on failure.
#   AMOS_DEPS_LOG: the log file (default ${TMPDIR:-/tmp}/amos-install-deps.log)
set -euo pipefail
pkgs=(build-essential cmake pkg-config git
      libsimbody-dev libeigen3-dev libsundials-dev libboost-program-options-dev
      nlohmann-json3-dev libgtest-dev libgmock-dev gnuplot-nox help2man python3-jsonschema file)
# file: `cpack -G DEB` runs it on every installed file (dpkg-shlibdeps' input); a minimal
# Debian 12 does not have it.
# python3-jsonschema: the tests validate every JSON file amos writes against docs/schemas/
# (tests/schemas/check_outputs.py); Debian 12 has no C++ JSON Schema validator.
# Not ffmpeg: `amos render` writes GIF with gnuplot alone; MP4 would need ffmpeg, 76 packages and
# 151 MB on Debian 12 (--no-install-recommends), for a format GIF already covers (docs/reports.md).
# CI installs it (.ci/run) so that the MP4 test runs there.
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  # A jsonschema module installed otherwise (pip) serves the tests as well.
  # (tests/schemas/CMakeLists.txt takes the first of python3 on PATH and /usr/bin/python3 that has it.)
  [ "$p" = python3-jsonschema ] && python3 -c 'import jsonschema' 2>/dev/null && continue
  missing+=("$p")
done
((${#missing[@]})) || exit 0

log="${AMOS_DEPS_LOG:-${TMPDIR:-/tmp}/amos-install-deps.log}"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]} with their dependencies (log: $log)" >&2
t0=$SECONDS
before=$(dpkg-query -W -f='${Installed-Size}\n' 2>/dev/null | awk '{s+=$1} END {print s+0}')
if ! { $SUDO apt-get update -q &&
       $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"; } \
     >"$log" 2>&1; then
  echo "install-deps: apt-get failed; the end of $log:" >&2
  tail -n 30 "$log" >&2
  exit 1
fi
after=$(dpkg-query -W -f='${Installed-Size}\n' 2>/dev/null | awk '{s+=$1} END {print s+0}')
count=$(grep -c '^Setting up ' "$log" || true)
echo "install-deps: $count packages set up, $(((after - before) / 1024)) MiB installed, $((SECONDS - t0)) s" >&2
