#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer harnesses (clang, ASan+UBSan) into build-fuzz/ and runs them.
#   scripts/fuzz.sh            short run (CI): ~45 s per reader, 60 s pipeline, 60 s api
#   scripts/fuzz.sh --long     long run: 20 min per reader, 40 min pipeline (>= 1e6 / 1e5 runs)
#   scripts/fuzz.sh --seconds N [TARGET...]   N seconds per target; TARGET in json_reader svg_reader pipeline api
#   scripts/fuzz.sh --runs N [--seconds S] [TARGET...]   stop after N executions (or S seconds, default 4 h)
# The corpus grows in build-fuzz/corpus/<target>; seeds come from tests/data and fuzz/seeds.
# A crash, leak or hang stops with the input in build-fuzz/artifacts/<target>/: copy it into
# tests/data/fuzz-regressions/<target>/ (test_cli replays that folder) and fix the bug.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
declare -A SECONDS_FOR=([json_reader]=45 [svg_reader]=45 [pipeline]=60 [api]=60)
# Small inputs keep runs fast; seeds above the limit are truncated by libFuzzer.
declare -A MAX_LEN=([json_reader]=2048 [svg_reader]=2048 [pipeline]=4096 [api]=4096)
# Seconds one input may take before libFuzzer calls it a hang: the whole pipeline under
# ASan+UBSan is several times slower than a release build (and its own limit is 5 s there).
declare -A TIMEOUT_FOR=([json_reader]=10 [svg_reader]=10 [pipeline]=60 [api]=60)
TARGETS=()
RUNS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --long) SECONDS_FOR=([json_reader]=1200 [svg_reader]=1200 [pipeline]=2400 [api]=2400); shift ;;
    --seconds) for t in json_reader svg_reader pipeline api; do SECONDS_FOR[$t]=$2; done; seconds_given=1; shift 2 ;;
    --runs) RUNS=(-runs="$2"); [ -n "${seconds_given:-}" ] || for t in json_reader svg_reader pipeline api; do SECONDS_FOR[$t]=14400; done; shift 2 ;;
    json_reader|svg_reader|pipeline|api) TARGETS+=("$1"); shift ;;
    *) echo "usage: $0 [--long | --seconds N | --runs N] [json_reader|svg_reader|pipeline|api]..." >&2; exit 2 ;;
  esac
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(json_reader svg_reader pipeline api)

JOBS=${JOBS:-$(nproc)}
# -O1: the sanitizers' recommended level; fast enough and keeps good stack traces.
# FUZZ_NO_CONFIGURE=1 reuses a build dir configured elsewhere (CI's combined build-asan).
if [ "${FUZZ_NO_CONFIGURE:-0}" != 1 ]; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g -DNDEBUG" \
    -DCMAKE_CXX_COMPILER=clang++ -DSMOOTHSKETCH_FUZZ=ON -DSMOOTHSKETCH_SANITIZE=ON \
    -DSMOOTHSKETCH_TESTS=OFF -DSMOOTHSKETCH_BENCH=OFF > "$BUILD.configure.log" 2>&1 \
    || { cat "$BUILD.configure.log"; exit 1; }
fi
cmake --build "$BUILD" -j "$JOBS" --target $(printf 'fuzz_%s ' "${TARGETS[@]}")

seed_dirs() {
  case "$1" in
    json_reader|pipeline) echo tests/data/sketches tests/data/generated tests/data/bad tests/data/extreme fuzz/seeds/json ;;
    svg_reader) echo tests/data/sketches tests/data/bad tests/data/extreme fuzz/seeds/svg ;;
    api) echo fuzz/seeds/api tests/data/sketches tests/data/bad fuzz/seeds/json fuzz/seeds/svg ;;
  esac
}
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"; artifacts="$BUILD/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  for d in $(seed_dirs "$t"); do
    [ -d "$d" ] || continue
    case "$t" in svg_reader) pat='*.svg' ;; *) pat='*.json' ;; esac
    if [ "$d" = fuzz/seeds/api ]; then
      cp -n fuzz/seeds/api/* "$corpus/"  # whole requests, small enough to reach the pipeline
      continue
    fi
    if [ "$t" = api ]; then
      # A request: endpoint byte, Content-Type line, query line, then the drawing as body.
      find "$d" \( -name '*.json' -o -name '*.svg' \) -size -16k | while read -r f; do
        for e in 0 1 2; do
          out="$corpus/seed-$e-$(basename "$f")"
          [ -e "$out" ] || { printf '%sapplication/json\nresolution=0.1&format=json\n' "$e" > "$out"; cat "$f" >> "$out"; }
        done
      done
      continue
    fi
    find "$d" -name "$pat" -size -64k -exec cp -n {} "$corpus/" \; 2>/dev/null || true
  done
  dict=(); [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  [ "$t" = pipeline ] || [ "$t" = api ] && [ -f fuzz/json_reader.dict ] && dict=(-dict=fuzz/json_reader.dict)
  echo "== fuzz_$t for ${SECONDS_FOR[$t]} s"
  log="$BUILD/fuzz_$t.log"
  if ! "$BUILD/fuzz/fuzz_$t" "$corpus" "${dict[@]}" -max_total_time="${SECONDS_FOR[$t]}" "${RUNS[@]}" -timeout="${TIMEOUT_FOR[$t]}" -max_len="${MAX_LEN[$t]}" \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" > "$log" 2>&1; then
    status=1
    echo "fuzz_$t FAILED; input in $artifacts; log $log:"; tail -60 "$log"
  fi
  grep -E '^Done [0-9]+ runs|stat::number_of_executed_units|stat::peak_rss_mb' "$log" || true
done
exit $status
