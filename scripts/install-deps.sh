#!/usr/bin/env bash
# Installs the Debian packages amos needs, only those that are missing.
set -euo pipefail
pkgs=(build-essential cmake pkg-config git
      libsimbody-dev libeigen3-dev libsundials-dev libboost-program-options-dev
      nlohmann-json3-dev libgtest-dev libgmock-dev gnuplot-nox)
# Not ffmpeg: `amos render` writes GIF with gnuplot alone; MP4 would need ffmpeg, 76 packages and
# 151 MB on Debian 12 (--no-install-recommends), for a format GIF already covers (docs/reports.md).
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
