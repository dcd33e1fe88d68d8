# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshing releases the GIL: threads mesh drawings at once, each result as when run alone; the
time limit and Ctrl-C end a call whatever the stage."""

import os
import signal
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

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


def test_the_time_limit_ends_the_call():
    # A run far longer than the limit: the call raises at the limit (the watchdog raises even
    # where a stage does not poll), naming the keyword to raise.
    start = time.perf_counter()
    with pytest.raises(smoothsketch.LimitError) as caught:
        smoothsketch.mesh(DATA / "sketches" / "bean.json", resolution=8, time_limit=0.5)
    assert time.perf_counter() - start < 10
    assert "time limit of 0.5 s" in str(caught.value) and "time_limit" in caught.value.hint


def test_ctrl_c_interrupts_a_mesh():
    # Without the watchdog the interrupt would wait for the whole run (over a minute).
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        smoothsketch.mesh(DATA / "sketches" / "bean.json", resolution=8, time_limit=600)
    timer.join()
    assert time.perf_counter() - start < 10
