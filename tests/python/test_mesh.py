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


def test_keywords_are_the_option_table():
    # The command line's options, by name, with the library's defaults: made from one table.
    signature = inspect.signature(smoothsketch.mesh).parameters
    table = {o["name"]: o for o in _core.OPTIONS}
    assert [n for n in signature if n != "strokes"] == list(table)
    for name, spec in table.items():
        assert signature[name].kind == inspect.Parameter.KEYWORD_ONLY
        assert signature[name].default == spec["default"], name
        assert name in smoothsketch.mesh.__doc__
    assert {"resolution", "time_limit", "orient", "surface", "max_points"} <= set(table)


def test_every_default_given_by_name_gives_the_default_mesh(bean):
    defaults = {n: p.default for n, p in inspect.signature(smoothsketch.mesh).parameters.items()
                if n != "strokes"}
    m = smoothsketch.mesh(bean, **defaults)
    reference = smoothsketch.mesh(bean)
    np.testing.assert_array_equal(m.faces, reference.faces)
    np.testing.assert_array_equal(m.vertices, reference.vertices)


@pytest.mark.parametrize("spec", _core.OPTIONS, ids=[o["name"] for o in _core.OPTIONS])
def test_values_the_table_refuses_name_the_keyword(bean, spec):
    name = spec["name"]
    bad = ["no such name", 1.0] if "choices" in spec else [spec["max"] + 1, spec["min"] - 1, "1"]
    if spec.get("integer"):
        bad.append(spec["min"] + 0.5)
    for value in bad:
        with pytest.raises(smoothsketch.InputError) as caught:
            smoothsketch.mesh(bean, **{name: value})
        assert str(caught.value).startswith(name + " ")


def test_an_unknown_keyword_is_a_type_error(bean):
    with pytest.raises(TypeError, match="'resolutoin'"):
        smoothsketch.mesh(bean, resolutoin=2)


def test_save_writes_the_mesh(bean, tmp_path):
    m = smoothsketch.mesh(bean)
    m.save(tmp_path / "bean.obj")
    lines = (tmp_path / "bean.obj").read_text().splitlines()
    assert sum(line.startswith("v ") for line in lines) == len(m.vertices)
    assert sum(line.startswith("f ") for line in lines) == len(m.faces)
