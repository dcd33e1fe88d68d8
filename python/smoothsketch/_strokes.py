# SPDX-License-Identifier: GPL-3.0-or-later
"""What ``mesh`` and ``complete`` take as a drawing, turned into the extension's plain form."""

import os
from typing import Any, List, NamedTuple, Tuple

import numpy as np

from . import _core
from ._errors import InputError


class Stroke(NamedTuple):
    """One stroke: ``points`` an (N, 2) float64 array in screen coordinates (y down)."""

    points: np.ndarray
    closed: bool = False


def read_sketch(path: "str | os.PathLike[str]") -> List[Stroke]:
    """The strokes of a drawing file (smoothsketch JSON or SVG), in file order."""
    return [Stroke(points, closed) for points, closed in _core.read_sketch(os.fspath(path))]


def _points(points: Any, stroke: int) -> np.ndarray:
    try:
        array = np.ascontiguousarray(points, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InputError(f"stroke {stroke}: points are not numbers ({e})", stroke=stroke,
                         hint="give an (N, 2) array of x, y") from None
    if array.ndim != 2 or array.shape[1] != 2:
        raise InputError(f"stroke {stroke}: points must be an (N, 2) array, not of shape "
                         f"{array.shape}", stroke=stroke, hint="give an (N, 2) array of x, y")
    return array


def _closed(closed: Any, stroke: int) -> bool:
    if not isinstance(closed, (bool, np.bool_)):
        raise InputError(f"stroke {stroke}: closed must be True or False, not {closed!r}",
                         stroke=stroke)
    return bool(closed)


def _stroke(item: Any, index: int) -> Tuple[np.ndarray, bool]:
    if isinstance(item, dict):
        if "points" not in item:
            raise InputError(f"stroke {index}: a stroke dict needs 'points'", stroke=index,
                             hint="{'points': [[x, y], ...], 'closed': False}")
        return _points(item["points"], index), _closed(item.get("closed", False), index)
    if isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], (bool, np.bool_)):
        return _points(item[0], index), bool(item[1])
    return _points(item, index), False


def as_strokes(strokes: Any) -> List[Tuple[np.ndarray, bool]]:
    """A path, a smoothsketch-strokes dict, or a list of strokes, each an (N, 2) array (open),
    a (points, closed) pair, a Stroke or a {'points', 'closed'} dict."""
    if isinstance(strokes, (str, os.PathLike)):
        return [tuple(s) for s in read_sketch(strokes)]
    if isinstance(strokes, dict):
        if "strokes" not in strokes:
            raise InputError("a drawing dict needs 'strokes'",
                             hint="use the smoothsketch-strokes JSON form")
        strokes = strokes["strokes"]
    if isinstance(strokes, np.ndarray):
        raise InputError("strokes must be a list of (N, 2) arrays, not one array",
                         hint="wrap a single stroke in a list: [points]")
    try:
        items = list(strokes)
    except TypeError:
        raise InputError(f"strokes must be a list, a dict or a path, not "
                         f"{type(strokes).__name__}") from None
    return [_stroke(item, i) for i, item in enumerate(items)]
