# SPDX-License-Identifier: GPL-3.0-or-later
"""The Blender add-on's bridge meshes through the package when it can import it."""

import importlib.util
import json
import pathlib
import sys

import pytest

import numpy as np

from conftest import DATA
from topology import closed_genus

BRIDGE = pathlib.Path(__file__).resolve().parents[2] / "blender" / "smoothsketch_addon" / "bridge.py"


@pytest.fixture(scope="module")
def bridge():
    spec = importlib.util.spec_from_file_location("smoothsketch_bridge", BRIDGE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # bridge.py needs no bpy
    return module


def strokes(name):
    # What bridge.strokes_of reads off Grease Pencil strokes: lists of (x, y) and a flag.
    sketch = json.loads((DATA / "sketches" / name).read_text())
    return [{"points": [tuple(p) for p in s["points"]], "closed": s["closed"]}
            for s in sketch["strokes"]]


def test_package_is_the_backend(bridge):
    assert bridge.backend("") is None
    # An executable set in the preferences is used as it is.
    assert bridge.backend(sys.executable) == sys.executable


def test_mesh_through_the_package(bridge):
    result = bridge.mesh(None, strokes("torus_front.json"))
    closed, components, genus = closed_genus(np.array(result.vertices), np.array(result.faces))
    assert closed and (genus, components) == (1, 1)
    assert result.report["genus"] == 1
    readings = bridge.readings(None, strokes("two_blobs.json"))
    assert len(readings) >= 2 and {"genus", "components", "energy"} <= set(readings[0])


def test_errors_reach_the_status_bar(bridge):
    with pytest.raises(bridge.SmoothsketchError, match="lone open stroke"):
        bridge.mesh(None, [{"points": [(0, 0), (50, 20), (100, 0)], "closed": False}])
