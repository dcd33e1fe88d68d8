#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# README command 1: set up, build, and mesh a bundled example.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/apps/smoothsketch mesh examples/circle.json -o out/circle.obj --report out/circle.report.json
echo "wrote out/circle.obj (report: out/circle.report.json)"
