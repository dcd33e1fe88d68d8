#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# README command 1: set up, build the command-line tool (only it and the library), and mesh the
# bundled bean (one cusp, one T-junction): the mesh, a picture of it, and the completed drawing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --minimal
BUILD_DIR=${BUILD_DIR:-build}
TARGET=smoothsketch_cli BUILD_DIR="$BUILD_DIR" scripts/build.sh -DSMOOTHSKETCH_SERVER=OFF \
  -DSMOOTHSKETCH_WEB=OFF -DSMOOTHSKETCH_TESTS=OFF -DSMOOTHSKETCH_BENCH=OFF
cli="$BUILD_DIR/apps/smoothsketch"
mkdir -p out
"$cli" mesh examples/bean.json -o out/bean.obj --report out/bean.report.json
"$cli" render out/bean.obj -o out/bean.png --sketch examples/bean.json
"$cli" complete examples/bean.json -o out/bean-completion.svg --json out/bean-completion.json
echo "wrote, from examples/bean.json:"
echo "  out/bean.obj                the closed mesh (report: out/bean.report.json)"
echo "  out/bean.png                the mesh shaded: front view (strokes in red) and an oblique one"
echo "  out/bean-completion.svg     the completed drawing: hidden contours dashed, with labels"
