# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshing releases the GIL: threads mesh drawings at once, each result as when run alone."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import smoothsketch
from conftest import DATA

DRAWINGS = [DATA / "sketches" / name for name in
            ("bean.json", "torus_front.json", "snake.json", "two_blobs.json", "leg_front.json")]


def test_threads_give_the_serial_results():
    serial = [smoothsketch.mesh(p) for p in DRAWINGS]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(smoothsketch.mesh, DRAWINGS * 2))
    for k, m in enumerate(threaded):
        expected = serial[k % len(DRAWINGS)]
        np.testing.assert_array_equal(m.faces, expected.faces)
        np.testing.assert_array_equal(m.vertices, expected.vertices)


def test_python_runs_while_a_thread_meshes():
    # With the GIL held for the whole call, this thread could not run until the mesh is done:
    # its longest pause would be the whole meshing time.
    done = threading.Event()
    span = {}

    def work():
        start = time.perf_counter()
        smoothsketch.mesh(DATA / "sketches" / "torus_front.json", resolution=2)
        span["seconds"] = time.perf_counter() - start
        done.set()

    worker = threading.Thread(target=work)
    last = time.perf_counter()
    longest_pause = 0.0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        longest_pause = max(longest_pause, now - last)
        last = now
        time.sleep(0.001)
    worker.join()
    assert longest_pause < 0.5 * span["seconds"], (longest_pause, span)
