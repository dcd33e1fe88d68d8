#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds into build/ (Release, ccache when present): everything (apps, web app,
# tests, benchmarks) unless the extra args, which go to cmake, turn parts off.
#   BUILD_DIR=dir  build directory (build)    JOBS=n  parallel jobs (all cores)
#   TARGET="a b"   build only these targets (and what they need)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
EVERYTHING=(-DSMOOTHSKETCH_CLI=ON -DSMOOTHSKETCH_SERVER=ON -DSMOOTHSKETCH_WEB=ON
  -DSMOOTHSKETCH_TESTS=ON -DSMOOTHSKETCH_BENCH=ON)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${EVERYTHING[@]}" "$@" \
  > "$BUILD_DIR.configure.log" 2>&1 || { cat "$BUILD_DIR.configure.log"; exit 1; }
# shellcheck disable=SC2086 # TARGET is a list
cmake --build "$BUILD_DIR" -j "$JOBS" ${TARGET:+--target $TARGET}
