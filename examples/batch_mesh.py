#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes every drawing (.json, .svg) of a folder across processes, with a progress bar.

    python3 examples/batch_mesh.py DRAWINGS OUT [--workers N] [--threads] [--format obj]

Writes OUT/<name>.<format> for each drawing it can mesh and OUT/summary.json (per drawing:
genus, components, faces, seconds, or the error), then prints the throughput. Uses tqdm for
the progress bar when it is installed. --threads meshes in threads of one process instead:
smoothsketch releases the GIL while meshing.
"""

import argparse
import json
import os
import pathlib
import sys
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed

import smoothsketch

try:
    from tqdm import tqdm
except ImportError:
    tqdm = None


def mesh_one(path, out_dir, fmt):
    start = time.perf_counter()
    entry = {"drawing": path.name}
    try:
        m = smoothsketch.mesh(path)
        m.save(out_dir / f"{path.stem}.{fmt}")
        entry.update(genus=m.genus, components=m.components, faces=len(m.faces))
    except smoothsketch.Error as e:
        entry.update(error=type(e).__name__, message=str(e))
    entry["seconds"] = round(time.perf_counter() - start, 4)
    return entry


def progress(total):
    if tqdm is not None:
        return tqdm(total=total, unit="drawing")

    class Counter:  # a one-line counter on stderr when tqdm is not installed
        done = 0

        def update(self, n):
            self.done += n
            print(f"\r{self.done}/{total}", end="", file=sys.stderr, flush=True)

        def close(self):
            print(file=sys.stderr)

    return Counter()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("drawings", type=pathlib.Path)
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    parser.add_argument("--threads", action="store_true", help="threads instead of processes")
    parser.add_argument("--format", default="obj", choices=["obj", "ply", "stl", "glb"])
    args = parser.parse_args()
    paths = sorted(p for p in args.drawings.iterdir()
                   if p.suffix in (".json", ".svg") and p.name != "index.json")
    args.out.mkdir(parents=True, exist_ok=True)
    pool_type = ThreadPoolExecutor if args.threads else ProcessPoolExecutor
    start = time.perf_counter()
    bar = progress(len(paths))
    with pool_type(max_workers=args.workers) as pool:
        futures = [pool.submit(mesh_one, p, args.out, args.format) for p in paths]
        entries = []
        for f in as_completed(futures):
            entries.append(f.result())
            bar.update(1)
    bar.close()
    seconds = time.perf_counter() - start
    entries.sort(key=lambda e: e["drawing"])
    (args.out / "summary.json").write_text(json.dumps(entries, indent=1) + "\n")
    failed = sum("error" in e for e in entries)
    kind = "thread" if args.threads else "process"
    print(f"{len(paths)} drawings ({failed} refused) in {seconds:.1f} s, {args.workers} {kind}"
          f"{'' if args.workers == 1 else 'es' if kind == 'process' else 's'}: "
          f"{len(paths) / seconds:.2f} drawings/s")


if __name__ == "__main__":
    main()
