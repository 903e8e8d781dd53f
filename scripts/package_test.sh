#!/usr/bin/env bash
# Builds the Debian package of amos (CPack DEB), installs it with apt (which pulls its
# runtime dependencies), and checks the installed amos from a directory outside the source
# tree: --version, a man page, a trial that reads its robot description from
# /usr/share/amos, an experiment listing from the installed experiment files. Then removes
# the package again. Needs root or sudo (as the other scripts' apt-get).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${AMOS_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
(cd "$build" && rm -f amos_*.deb && cpack -G DEB >"$build/cpack.log" 2>&1) ||
  { tail -n 30 "$build/cpack.log" >&2; exit 1; }
deb=$(ls "$build"/amos_*.deb)
echo "package_test: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB; depends: $(dpkg-deb -f "$deb" Depends)"
log="${TMPDIR:-/tmp}/amos-package-install.log"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$deb" >"$log" 2>&1 ||
  { tail -n 30 "$log" >&2; exit 1; }
work=$(mktemp -d)
trap '$SUDO env DEBIAN_FRONTEND=noninteractive apt-get remove -y -q amos >>"$log" 2>&1 || true; rm -rf "$work"' EXIT

cd "$work"
fail() { echo "package_test: FAILED: $*" >&2; exit 1; }
[ "$(command -v amos)" = /usr/bin/amos ] || fail "amos is not /usr/bin/amos"
env -u AMOS_DATA_DIR amos --version | grep -q '^amos ' || fail "amos --version"
ls /usr/share/man/man1/amos-trial.1* >/dev/null 2>&1 || fail "no man page amos-trial.1"
env -u AMOS_DATA_DIR amos trial --time-limit 0.5 --out t --json >trial.json 2>trial.err || fail "trial: $(cat trial.err)"
# summary.json names data files relative to the data directory ("data/amos2.json"); --json
# gives the path that was read.
grep -q '"description": *"/usr/share/amos/amos2.json"' trial.json ||
  fail "the trial did not read /usr/share/amos/amos2.json: $(grep -o '"description": *"[^"]*"' trial.json)"
grep -q '"description": *"data/amos2.json"' t/summary.json ||
  fail "summary.json does not name the description by its data path: $(grep description t/summary.json)"
env -u AMOS_DATA_DIR amos run weights --quick --list --out r >list.txt 2>&1 || fail "run --list: $(cat list.txt)"
[ -s list.txt ] || fail "run --list printed nothing"
echo "package_test: installed amos runs from /usr/bin with its data in /usr/share/amos"
