#!/usr/bin/env bash
# README command 2: set up, build, and run every test.
#   1. the suite in build/ (Release);
#   2. the suite again under ASan+UBSan in build-asan/ (-O1; SKIP_SANITIZE=1 skips it);
#   3. a short libFuzzer run of each harness, scripts/fuzz.sh (SKIP_FUZZ=1 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600)

if [ "${SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== test suite under ASan+UBSan (build-asan)"
  BUILD_DIR=build-asan scripts/build.sh -DSMOOTHSKETCH_SANITIZE=ON -DSMOOTHSKETCH_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG"
  # detect_leaks: also fail on leaks; the death tests fork, which LSan tolerates.
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --output-on-failure -j "$(nproc)" --timeout 900 ${ASAN_CTEST_ARGS:-})
fi

if [ "${SKIP_FUZZ:-0}" != 1 ]; then
  echo "== short fuzz run (build-fuzz)"
  scripts/fuzz.sh
fi
