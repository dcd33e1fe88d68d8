# SPDX-License-Identifier: GPL-3.0-or-later
"""smoothsketch.mesh on the repository's drawings: closed meshes of the indexed topology."""

import inspect

import numpy as np
import pytest

import smoothsketch
from smoothsketch import _core
from conftest import corpus
from topology import closed_genus


def check_topology(m, expected):
    assert m.vertices.dtype == np.float64 and m.vertices.ndim == 2 and m.vertices.shape[1] == 3
    assert m.faces.dtype == np.int32 and m.faces.ndim == 2 and m.faces.shape[1] == 3
    assert m.faces.min() >= 0 and m.faces.max() < len(m.vertices)
    closed, components, genus = closed_genus(m.vertices, m.faces)
    assert closed
    assert genus == expected["genus"]
    if "components" in expected:
        assert components == expected["components"]
    # The report says the same as the arrays.
    assert (m.report["vertices"], m.report["faces"]) == (len(m.vertices), len(m.faces))
    assert (m.genus, m.components) == (genus, components)


@pytest.mark.parametrize("path, expected", corpus())
def test_corpus(path, expected):
    check_topology(smoothsketch.mesh(path, time_limit=60), expected)


def test_mesh_spans_the_drawing(bean):
    strokes = smoothsketch.read_sketch(bean)
    points = np.concatenate([s.points for s in strokes])
    m = smoothsketch.mesh(strokes)
    # Output frame: drawing units, (x, -y_screen, z).
    assert m.vertices[:, 0].min() == pytest.approx(points[:, 0].min(), abs=5)
    assert m.vertices[:, 0].max() == pytest.approx(points[:, 0].max(), abs=5)
    assert -m.vertices[:, 1].max() == pytest.approx(points[:, 1].min(), abs=5)
    assert -m.vertices[:, 1].min() == pytest.approx(points[:, 1].max(), abs=5)
    assert m.report["signed_volume"] > 0


def test_every_stroke_form_gives_the_same_mesh(bean):
    strokes = smoothsketch.read_sketch(bean)
    forms = [
        bean,
        str(bean),
        strokes,
        [(s.points, s.closed) for s in strokes],
        [{"points": s.points.tolist(), "closed": s.closed} for s in strokes],
        {"format": "smoothsketch-strokes", "strokes": [{"points": s.points.tolist(),
                                                        "closed": s.closed} for s in strokes]},
    ]
    if not any(s.closed for s in strokes):
        forms.append([s.points for s in strokes])  # bare arrays are open strokes
    reference = smoothsketch.mesh(bean)
    for form in forms:
        m = smoothsketch.mesh(form)
        np.testing.assert_array_equal(m.faces, reference.faces)
        np.testing.assert_allclose(m.vertices, reference.vertices)


def test_arrays_are_not_copies(bean):
    m = smoothsketch.mesh(bean)
    # The arrays view the library's own buffers (their owner is not an ndarray).
    assert not m.vertices.flags.owndata and not isinstance(m.vertices.base, np.ndarray)
    assert not m.faces.flags.owndata and not isinstance(m.faces.base, np.ndarray)
    assert m.vertices.flags.c_contiguous and m.faces.flags.c_contiguous


def test_options_change_the_mesh(bean):
    coarse = smoothsketch.mesh(bean, resolution=0.5)
    fine = smoothsketch.mesh(bean, resolution=2.0)
    assert len(fine.faces) > 2 * len(coarse.faces)
    flat = smoothsketch.mesh(bean, inflation=0.5)
    round_ = smoothsketch.mesh(bean, inflation=2.0)
    depth = lambda m: np.ptp(m.vertices[:, 2])
    assert depth(round_) > 1.5 * depth(flat)


def test_keyword_defaults_are_the_librarys():
    signature = inspect.signature(smoothsketch.mesh).parameters
    for name, value in _core.DEFAULTS.items():
        assert signature[name].default == value, name


def test_save_writes_the_mesh(bean, tmp_path):
    m = smoothsketch.mesh(bean)
    m.save(tmp_path / "bean.obj")
    lines = (tmp_path / "bean.obj").read_text().splitlines()
    assert sum(line.startswith("v ") for line in lines) == len(m.vertices)
    assert sum(line.startswith("f ") for line in lines) == len(m.faces)
