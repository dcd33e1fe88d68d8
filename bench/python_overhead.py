#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python call's overhead over the C++ pipeline, on one drawing (the bean by default).

    python3 bench/python_overhead.py BENCH_PIPELINE [--drawing PATH] [--rounds N]

BENCH_PIPELINE is build/bench/bench_pipeline (Google Benchmark: run_pipeline alone). Alternates
rounds of it and of smoothsketch.mesh on the same strokes (arrays in, arrays and report out),
so both see the same machine load, and prints the medians of both in CPU time (the process's,
as the benchmark measures it; a loaded machine inflates wall time) and the overhead. Also
prints the overhead within each Python call: its wall time less the stage times the report
gives.

Both processes keep freed memory for reuse, as the CLI does (apps/cli/keep_freed_memory.cpp),
through GLIBC_TUNABLES: otherwise the allocator's state, not the call, decides the difference
(glibc returns the pipeline's large blocks to the system in the benchmark, and page faults
cost it a third more CPU time; a Python process keeps more of them).
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import smoothsketch

ROOT = pathlib.Path(__file__).resolve().parents[1]
KEEP_FREED_MEMORY = "glibc.malloc.trim_threshold=4000000000:glibc.malloc.mmap_threshold=4000000000"


def cpp_ms(exe, name, repetitions):
    out = subprocess.run([exe, f"--benchmark_filter=^run/{name}/100/",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return [b["cpu_time"] for b in runs]  # ms (the benchmark's unit), the process's CPU time


def python_ms(strokes, repetitions):
    cpu, inside = [], []
    for _ in range(repetitions):
        start, start_cpu = time.perf_counter(), time.process_time()
        m = smoothsketch.mesh(strokes, time_limit=600)
        cpu.append((time.process_time() - start_cpu) * 1000)
        inside.append((time.perf_counter() - start) * 1000 - m.report["total_ms"])
    return cpu, inside


def main():
    if os.environ.get("GLIBC_TUNABLES") != KEEP_FREED_MEMORY:  # read at start: run again
        os.execve(sys.executable, [sys.executable, *sys.argv],
                  {**os.environ, "GLIBC_TUNABLES": KEEP_FREED_MEMORY})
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
    print(f"{name}: C++ run_pipeline {c:.1f} ms, smoothsketch.mesh {p:.1f} ms of CPU (medians "
          f"of {len(cpp)} and {len(py)}): overhead {100 * (p - c) / c:+.1f}%")
    o = statistics.median(over)
    print(f"within each Python call, beyond the pipeline's stages: {o:.2f} ms of wall time")


if __name__ == "__main__":
    main()
