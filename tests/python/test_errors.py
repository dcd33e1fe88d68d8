# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input raises the package's exceptions, naming the stroke and point, with a hint."""

import json

import numpy as np
import pytest

import smoothsketch
from conftest import DATA

# The CLI's exit codes (apps/cli/commands.hpp) and the exception each corresponds to.
EXCEPTION_OF_EXIT = {3: smoothsketch.InputError, 4: smoothsketch.NotCompletableError,
                     5: smoothsketch.LimitError, 6: smoothsketch.FileError}
BAD = json.loads((DATA / "bad" / "expected.json").read_text())["cases"]


@pytest.mark.parametrize("case", BAD, ids=[c["file"] for c in BAD])
def test_bad_corpus(case):
    orient = "keep" if case.get("args") == ["--orient", "keep"] else "infer"
    assert case.get("args") in (None, ["--orient", "keep"])
    with pytest.raises(EXCEPTION_OF_EXIT[case["exit"]]) as caught:
        smoothsketch.mesh(DATA / "bad" / case["file"], orient=orient)
    e = caught.value
    assert isinstance(e, smoothsketch.Error)
    for part in case["message"]:
        assert part.lower() in str(e).lower()
    if str(e).startswith("stroke "):
        assert e.stroke == int(str(e).split()[1].rstrip(":,"))


def test_lone_open_stroke_is_not_completable():
    with pytest.raises(smoothsketch.NotCompletableError) as caught:
        smoothsketch.mesh([np.array([[0.0, 0.0], [50, 20], [100, 0]])])
    assert caught.value.stroke == 0 and "lone open stroke" in str(caught.value)


def test_place_of_a_bad_point():
    strokes = smoothsketch.read_sketch(DATA / "sketches" / "circle.json")
    points = strokes[0].points.copy()
    points[7] = np.nan
    with pytest.raises(smoothsketch.InputError) as caught:
        smoothsketch.mesh([(points, True)])
    assert (caught.value.stroke, caught.value.point) == (0, 7)
    assert "finite" in caught.value.hint


@pytest.mark.parametrize("strokes, words", [
    ([np.zeros((4, 3))], "(N, 2)"),
    ([[[0, 0], [1]]], "not numbers"),
    ([{"closed": True}], "'points'"),
    ([{"points": [[0, 0], [1, 1], [2, 0]], "closed": "yes"}], "True or False"),
])
def test_malformed_strokes_name_the_stroke(strokes, words):
    with pytest.raises(smoothsketch.InputError, match=None) as caught:
        smoothsketch.mesh(strokes)
    assert caught.value.stroke == 0 and words in str(caught.value)


def test_not_a_drawing():
    for bad in (42, np.zeros((5, 2)), {"lines": []}):
        with pytest.raises(smoothsketch.InputError):
            smoothsketch.mesh(bad)


def test_unknown_options(bean):
    with pytest.raises(smoothsketch.InputError, match="orient"):
        smoothsketch.mesh(bean, orient="sideways")
    with pytest.raises(smoothsketch.InputError, match="surface"):
        smoothsketch.mesh(bean, surface="bumpy")


def test_missing_file_is_a_file_error(tmp_path):
    with pytest.raises(smoothsketch.FileError) as caught:
        smoothsketch.mesh(tmp_path / "nothing.json")
    assert isinstance(caught.value, OSError)


def test_limits_name_the_keyword_argument(bean):
    with pytest.raises(smoothsketch.LimitError) as caught:
        smoothsketch.mesh(bean, max_triangles=10)
    assert "max_triangles" in caught.value.hint and "::" not in str(caught.value)
    with pytest.raises(smoothsketch.LimitError) as caught:
        smoothsketch.mesh(bean, max_points=10)
    assert "max_points" in str(caught.value)


def test_time_limit_is_honoured(bean):
    with pytest.raises(smoothsketch.LimitError) as caught:
        smoothsketch.mesh(bean, resolution=8, time_limit=0.1)
    assert "time_limit" in caught.value.hint
    # Below the options table's least time limit, as the CLI's --time-limit.
    for call in (smoothsketch.mesh, smoothsketch.complete):
        with pytest.raises(smoothsketch.InputError, match=r"time_limit must be in \[0.1, 3600\]"):
            call(bean, time_limit=1e-4)


def test_alternative_out_of_range(bean):
    with pytest.raises(smoothsketch.Error) as caught:
        smoothsketch.mesh(bean, alternative=99)
    assert "alternative" in str(caught.value)
