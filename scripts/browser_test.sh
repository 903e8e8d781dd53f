#!/usr/bin/env bash
# Browser test of a report bundle: headless Chromium opens index.html from disk (file://),
# every image must load (complete, naturalWidth > 0), and a full-page screenshot is written.
#
#   scripts/browser_test.sh [BUNDLE_DIR]
#
# Without BUNDLE_DIR it builds amos and test_reports (in AMOS_BUILD_DIR, default build/) and
# makes a full bundle from the report tests' own results (toy process + tiny real trial/learn
# runs; every section present). The screenshot goes to AMOS_SCREENSHOT (default
# BUILD_DIR/report-screenshot.png). Installs chromium with apt-get when it is missing.
# Exit 0 when every image loaded, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AMOS_BUILD_DIR:-build}
start=$(date +%s)

if ! command -v chromium >/dev/null 2>&1; then
  echo "browser_test: installing chromium" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium fonts-dejavu-core >/dev/null
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/amos-browser-XXXXXX")
trap 'rm -rf "$work"' EXIT

if [ $# -ge 1 ]; then
  bundle=$(cd "$1" && pwd)
else
  ./scripts/install-deps.sh
  [ -f "$BUILD_DIR/CMakeCache.txt" ] || cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" -j"${AMOS_JOBS:-2}" --target amos test_reports >/dev/null
  bundle="$work/bundle"
  AMOS_REPORT_BROWSER_BUNDLE="$bundle" "$BUILD_DIR/tests/reports/test_reports" \
    --gtest_filter='Report.RerunGivesIdenticalFilesAndReplacesTheBundle' >"$work/test.log" 2>&1 ||
    { cat "$work/test.log" >&2; exit 1; }
fi
[ -f "$bundle/index.html" ] || { echo "browser_test: no index.html in $bundle" >&2; exit 1; }
screenshot=${AMOS_SCREENSHOT:-$BUILD_DIR/report-screenshot.png}
mkdir -p "$(dirname "$screenshot")"
screenshot=$(cd "$(dirname "$screenshot")" && pwd)/$(basename "$screenshot")

# A copy of the page with a checker that writes the image count into the DOM after load.
cp -r "$bundle" "$work/check"
cat > "$work/checker.js" <<'EOF'
<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images), bad = [];
  imgs.forEach(function (i) { if (!i.complete || i.naturalWidth === 0) bad.push(i.getAttribute('src')); });
  var p = document.createElement('pre');
  p.id = 'amos-image-check';
  p.textContent = 'IMAGES ' + imgs.length + ' BROKEN ' + bad.length + (bad.length ? ' ' + bad.join(' ') : '');
  document.body.appendChild(p);
});
</script>
EOF
sed -i -e "/<\/body>/{r $work/checker.js" -e "}" "$work/check/index.html"

chrome=(chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
        --disable-background-networking --disable-component-update --disable-sync
        --disable-dev-shm-usage --hide-scrollbars)
"${chrome[@]}" --user-data-dir="$work/profile1" --virtual-time-budget=15000 \
  --dump-dom "file://$work/check/index.html" >"$work/dom.html" 2>"$work/chromium.log" ||
  { cat "$work/chromium.log" >&2; echo "browser_test: chromium failed" >&2; exit 1; }
result=$(grep -o 'IMAGES [0-9]* BROKEN [0-9]*[^<]*' "$work/dom.html" || true)
[ -n "$result" ] || { echo "browser_test: the page's load handler never ran" >&2; tail -5 "$work/chromium.log" >&2; exit 1; }
images=$(echo "$result" | awk '{print $2}')
broken=$(echo "$result" | awk '{print $4}')

"${chrome[@]}" --user-data-dir="$work/profile2" --virtual-time-budget=15000 --window-size=1280,6000 \
  --screenshot="$screenshot" "file://$bundle/index.html" >/dev/null 2>>"$work/chromium.log" ||
  { cat "$work/chromium.log" >&2; echo "browser_test: screenshot failed" >&2; exit 1; }
[ -s "$screenshot" ] || { echo "browser_test: no screenshot" >&2; exit 1; }

echo "browser_test: $bundle/index.html: $images images, $broken broken; screenshot $screenshot ($(( $(date +%s) - start )) s)"
if [ "$images" -eq 0 ] || [ "$broken" -ne 0 ]; then
  echo "browser_test: FAILED: $result" >&2
  exit 1
fi
