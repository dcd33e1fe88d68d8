#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs every Debian package the build, the tests and the web app use. Idempotent: when all
# are present it installs nothing. Run as root (or with sudo available).
set -euo pipefail
PACKAGES=(
  build-essential g++ cmake ninja-build pkg-config ccache git
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev libcpp-httplib-dev libtinygltf-dev libfmt-dev libpugixml-dev
  libgtest-dev googletest libbenchmark-dev libpng-dev
  clang libclang-rt-14-dev
  python3 python3-numpy python3-scipy python3-pil
  nodejs npm
  chromium fonts-dejavu-core
)
missing=()
for p in "${PACKAGES[@]}"; do
  # A nodejs build that bundles npm (e.g. NodeSource's, which conflicts with Debian's npm
  # package) already provides it.
  if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
