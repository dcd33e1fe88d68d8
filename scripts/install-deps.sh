#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages the build uses. Idempotent: when all are present it installs
# nothing. Run as root (or with sudo available).
#   scripts/install-deps.sh            everything: library, apps, web app, tests, fuzzing
#   scripts/install-deps.sh --minimal  the library and the CLI only (scripts/run-example.sh)
#   scripts/install-deps.sh --python   the library and the Python package (docs/python.md)
set -euo pipefail
MINIMAL=(
  build-essential g++ cmake ninja-build pkg-config ccache
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
  nlohmann-json3-dev libcli11-dev libtinygltf-dev libpugixml-dev libpng-dev
)
# The Python package's build and tests; its build tools: install-python-build-deps.sh.
PYTHON=(python3 python3-dev python3-venv python3-pip python3-numpy python3-pytest)
REST=(
  git libcpp-httplib-dev libfmt-dev
  libgtest-dev googletest libbenchmark-dev
  clang libclang-rt-14-dev
  python3-scipy python3-pil
  nodejs npm
  chromium fonts-dejavu-core
  blender
)
case "${1:-}" in
  --minimal) PACKAGES=("${MINIMAL[@]}") ;;
  --python) PACKAGES=("${MINIMAL[@]}" "${PYTHON[@]}") ;;
  "") PACKAGES=("${MINIMAL[@]}" "${PYTHON[@]}" "${REST[@]}") ;;
  *) echo "usage: $0 [--minimal | --python]" >&2; exit 2 ;;
esac
missing=()
for p in "${PACKAGES[@]}"; do
  # A nodejs build that bundles npm (e.g. NodeSource's, which conflicts with Debian's npm
  # package) already provides it.
  if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Not fatal: without them the Python package builds only where PyPI is reachable, and its tests
# say they were skipped.
[ "${1:-}" = --minimal ] || "$(dirname "$0")/install-python-build-deps.sh" ||
  echo "install-deps: warning: nanobind and scikit-build-core not installed (docs/python.md)" >&2
