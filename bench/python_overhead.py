#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python call's overhead over the C++ pipeline, on one drawing (the bean by default).

    python3 bench/python_overhead.py BENCH_PIPELINE [--drawing PATH] [--rounds N]

BENCH_PIPELINE is build/bench/bench_pipeline (Google Benchmark: run_pipeline alone, real time).
Alternates rounds of it and of smoothsketch.mesh on the same strokes (arrays in, arrays and
report out), so both see the same machine load, and prints the medians and the overhead. Also
prints the overhead within each Python call: its wall time less the stage times the report
gives, which a loaded machine disturbs less.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import time

import smoothsketch

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cpp_ms(exe, name, repetitions):
    out = subprocess.run([exe, f"--benchmark_filter=^run/{name}/100$",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return [b["real_time"] for b in runs]  # ms (the benchmark's unit)


def python_ms(strokes, repetitions):
    walls, inside = [], []
    for _ in range(repetitions):
        start = time.perf_counter()
        m = smoothsketch.mesh(strokes, time_limit=600)
        wall = (time.perf_counter() - start) * 1000
        walls.append(wall)
        inside.append(wall - m.report["total_ms"])
    return walls, inside


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench_pipeline")
    parser.add_argument("--drawing", default=ROOT / "tests/data/sketches/bean.json",
                        type=pathlib.Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    name = args.drawing.stem
    strokes = smoothsketch.read_sketch(args.drawing)  # arrays, as a caller holds them
    smoothsketch.mesh(strokes)  # warm up
    cpp, py, over = [], [], []
    for _ in range(args.rounds):
        cpp += cpp_ms(args.bench_pipeline, name, args.repetitions)
        walls, inside = python_ms(strokes, args.repetitions)
        py += walls
        over += inside
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"{name}: C++ run_pipeline {c:.1f} ms, smoothsketch.mesh {p:.1f} ms (medians of "
          f"{len(cpp)} and {len(py)}): overhead {100 * (p - c) / c:+.1f}%")
    o = statistics.median(over)
    print(f"within each Python call, beyond the pipeline's stages: {o:.2f} ms "
          f"({100 * o / (p - o):.1f}% of the stages' time)")


if __name__ == "__main__":
    main()
