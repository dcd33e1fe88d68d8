# SPDX-License-Identifier: GPL-3.0-or-later
"""Which input strokes the pipeline reversed and joined, for a mesh and for each reading."""

import numpy as np

import smoothsketch
from conftest import DATA


def circle(radius, counter_clockwise):
    # Counter-clockwise on screen (y down) when asked.
    a = np.linspace(0, 2 * np.pi, 120, endpoint=False) * (1 if counter_clockwise else -1)
    return (np.stack([radius * np.cos(a), -radius * np.sin(a)], axis=1), True)


def test_pieces_drawn_in_any_direction_are_joined_and_reversed():
    # genus2_05 cut into pieces, some reversed, shuffled (the scrambled corpus).
    path = DATA / "real" / "genus2_05_scrambled.json"
    m = smoothsketch.mesh(path)
    assert m.reversed_strokes and m.joined_strokes
    assert m.reversed_strokes == m.report["reversed_strokes"]
    assert m.joined_strokes == m.report["joined_strokes"]
    c = smoothsketch.complete(path)
    assert (c.reversed_strokes, c.joined_strokes) == (m.reversed_strokes, m.joined_strokes)
    # Every input stroke is used once, alone or in one group.
    grouped = [k for group in m.joined_strokes for k in group]
    assert len(grouped) == len(set(grouped))
    assert set(m.reversed_strokes) <= set(range(len(smoothsketch.read_sketch(path))))


def test_a_reading_of_other_directions_says_which_strokes_it_reverses():
    # A circle inside a circle: a hole (one body, the likelier), or a part in front.
    ring = [circle(100, True), circle(40, True)]
    c = smoothsketch.complete(ring)
    assert [(a.genus, a.components) for a in c.alternatives] == [(1, 1), (0, 2)]
    assert c.alternatives[0].reversed_strokes == []
    assert c.alternatives[1].reversed_strokes == [1]
    hole, in_front = smoothsketch.mesh(ring), smoothsketch.mesh(ring, alternative=1)
    assert (hole.genus, in_front.components) == (1, 2)
    assert hole.reversed_strokes == c.reversed_strokes == [1]  # drawn counter-clockwise
    assert set(hole.reversed_strokes) ^ set(in_front.reversed_strokes) == {1}
