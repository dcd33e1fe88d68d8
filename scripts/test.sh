#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# README command 2: set up, build, and run every test.
#   1. the suite in build/ (Release);
#   2. the suite again under ASan+UBSan in build-asan/ (clang -O1; SKIP_SANITIZE=1 skips it);
#   3. a short libFuzzer run of each harness built there, scripts/fuzz.sh (SKIP_FUZZ=1 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600)

# One clang build serves both: the suite under ASan+UBSan and the libFuzzer harnesses (a
# second full build of the project costs minutes on 2 cores). -O1 as the sanitizers advise.
if [ "${SKIP_SANITIZE:-0}" != 1 ] || [ "${SKIP_FUZZ:-0}" != 1 ]; then
  BUILD_DIR=build-asan scripts/build.sh -DCMAKE_CXX_COMPILER=clang++ -DSMOOTHSKETCH_SANITIZE=ON \
    -DSMOOTHSKETCH_FUZZ=ON -DSMOOTHSKETCH_BENCH=OFF -DSMOOTHSKETCH_WEB=OFF -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG"
fi
if [ "${SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== test suite under ASan+UBSan (build-asan)"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --output-on-failure -j "$(nproc)" --timeout 900 ${ASAN_CTEST_ARGS:-})
fi
if [ "${SKIP_FUZZ:-0}" != 1 ]; then
  echo "== short fuzz run (build-asan/fuzz)"
  FUZZ_BUILD_DIR=build-asan FUZZ_NO_CONFIGURE=1 scripts/fuzz.sh
fi
