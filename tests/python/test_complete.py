# SPDX-License-Identifier: GPL-3.0-or-later
"""smoothsketch.complete: ranked readings with their hidden contours, and mesh(alternative=k)."""

import numpy as np
import pytest

import smoothsketch
from conftest import DATA, corpus


@pytest.mark.parametrize("path, expected", corpus())
def test_best_reading_has_the_indexed_topology(path, expected):
    c = smoothsketch.complete(path)
    assert c.best.genus == expected["genus"]
    assert c.best.components == expected.get("components", c.best.components)
    scores = [a.score for a in c.alternatives]
    assert scores == sorted(scores)


def test_hidden_curves_join_the_drawings_ends(bean):
    c = smoothsketch.complete(bean)
    ends = np.array([p for s in c.strokes if not s.closed for p in (s.points[0], s.points[-1])])
    curves = c.best.hidden_curves
    assert curves and all(k.dtype == np.float64 and k.shape[1] == 2 for k in curves)
    # Each hidden curve starts and ends at an end of a visible stroke (screen coordinates).
    size = np.ptp(np.concatenate([s.points for s in c.strokes]), axis=0).max()
    for k in curves:
        for p in (k[0], k[-1]):
            assert np.linalg.norm(ends - p, axis=1).min() < 0.02 * size
    # The bean's hidden contour ends in one hidden cusp (paper figure 2).
    assert c.best.hidden_cusps.shape == (1, 2)


def test_mesh_of_an_alternative_has_its_topology():
    # Two blobs, one behind the other: read as one body or as two.
    path = DATA / "sketches" / "two_blobs.json"
    c = smoothsketch.complete(path)
    assert len(c.alternatives) >= 2
    for k, a in enumerate(c.alternatives[:2]):
        m = smoothsketch.mesh(path, alternative=k)
        assert (m.genus, m.components) == (a.genus, a.components)


def test_closed_strokes_only():
    c = smoothsketch.complete(DATA / "sketches" / "circle.json")
    assert c.best.hidden_curves == [] and c.best.hidden_cusps.shape == (0, 2)
    assert (c.best.genus, c.best.components) == (0, 1)


def test_hidden_curves_lie_over_the_mesh(bean):
    # Drawing coordinates (y down), as the strokes: the mesh's vertex (x, y, z) lies over the
    # drawing point (x, -y), so every hidden point has the surface right behind or before it.
    c = smoothsketch.complete(bean)
    m = smoothsketch.mesh(bean)
    over = m.vertices[:, :2] * np.array([1.0, -1.0])
    size = np.ptp(over, axis=0).max()
    points = np.concatenate(c.best.hidden_curves + [c.best.hidden_cusps])
    for p in points:
        assert np.linalg.norm(over - p, axis=1).min() < 0.02 * size
    # Not so in the mesh's own frame: the bean lies below the screen's x axis there.
    assert np.linalg.norm(m.vertices[:, :2] - points[0], axis=1).min() > 0.1 * size
