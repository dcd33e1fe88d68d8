#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package as a user installs it: a fresh virtual environment, `pip install` of the
# repository, then the pytest suite against the installed package.
#   run_tests.sh SOURCE_DIR WORK_DIR [PYTEST_ARGS...]
# The environment sees the system's packages (Debian's numpy and pytest). When Debian's
# nanobind and scikit-build-core are there (scripts/install-deps.sh), pip builds with them and
# asks no package index; else it fetches the build tools as pyproject.toml names them, and
# with no index either it exits 77 (ctest: skipped).
set -euo pipefail
src=$(cd "$1" && pwd)
work=$2
shift 2
python=${SMOOTHSKETCH_TEST_PYTHON:-/usr/bin/python3}
[ -x "$python" ] || python=python3
rm -rf "$work/venv"
mkdir -p "$work"
"$python" -m venv --system-site-packages "$work/venv"
py="$work/venv/bin/python"
pip=("$py" -m pip install --disable-pip-version-check --quiet)
if "$py" -c "import nanobind, scikit_build_core" 2>/dev/null; then
  pip+=(--no-build-isolation --no-index)
elif ! timeout 120 "$py" -m pip download --quiet --no-deps --no-cache-dir -d "$work/probe" \
  scikit-build-core > /dev/null 2>&1; then
  echo "skipped: neither Debian's nanobind and scikit-build-core" \
    "(scripts/install-python-build-deps.sh) nor a package index to fetch them from"
  exit 77
fi
# The build directory persists, so a rerun only rebuilds what changed. SMOOTHSKETCH_CXX: the
# compiler of the calling build (ccache keys name it).
settings=(--config-settings=build-dir="$work/build")
[ -z "${SMOOTHSKETCH_CXX:-}" ] ||
  settings+=(--config-settings=cmake.define.CMAKE_CXX_COMPILER="$SMOOTHSKETCH_CXX")
"${pip[@]}" "${settings[@]}" "$src"
cd "$work"
exec "$py" -m pytest -q -p no:cacheprovider "$src/tests/python" "$@"
