# SPDX-License-Identifier: GPL-3.0-or-later
"""mesh() and complete(): a drawing in, a closed mesh or the ranked completions out."""

import inspect
import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

from . import _core
from ._errors import InputError
from ._strokes import Stroke, as_strokes


class Mesh:
    """A closed triangle mesh: ``vertices`` (V, 3) float64 in drawing units with y = -y_screen
    and the viewer at +z (the vertex (x, y, z) lies over the drawing point (x, -y)); ``faces``
    (F, 3) int32, counter-clockwise seen from outside; ``report`` the run report (counts,
    topology, per-stage times), as ``smoothsketch mesh --report`` writes it, without the fit
    figures. The arrays view the library's own mesh (no copy); the report is made on first
    use. ``reversed_strokes``: the input strokes the mesh runs against their drawn direction;
    ``joined_strokes``: the groups of input strokes joined into one, each in order along it."""

    __slots__ = ("_run", "_report", "vertices", "faces", "reversed_strokes", "joined_strokes")

    def __init__(self, run: Any):
        self._run = run
        self._report: Optional[Dict[str, Any]] = None
        self.vertices: np.ndarray = run.vertices
        self.faces: np.ndarray = run.faces
        changes = run.stroke_changes()
        self.reversed_strokes: List[int] = changes["reversed_strokes"]
        self.joined_strokes: List[List[int]] = changes["joined_strokes"]

    @property
    def report(self) -> Dict[str, Any]:
        if self._report is None:
            self._report = json.loads(self._run.report())
        return self._report

    @property
    def genus(self) -> int:
        return self.report["genus"]

    @property
    def components(self) -> int:
        return self.report["components"]

    def __repr__(self) -> str:
        return f"Mesh({len(self.vertices)} vertices, {len(self.faces)} faces)"

    def save(self, path: "str | os.PathLike[str]") -> None:
        """Writes the mesh; the format follows the extension: .obj, .ply, .stl or .glb."""
        _core.write_mesh(np.ascontiguousarray(self.vertices, dtype=np.float64),
                         np.ascontiguousarray(self.faces, dtype=np.int32), os.fspath(path))


# The library's options table (include/smoothsketch/options.hpp): mesh()'s keyword arguments,
# their defaults and their checks, so the package cannot drift from the command line.
OPTIONS: Dict[str, Dict[str, Any]] = {o["name"]: o for o in _core.OPTIONS}


def _split_options(given: Dict[str, Any]) -> "tuple[Dict[str, float], Dict[str, str]]":
    numbers: Dict[str, float] = {}
    choices: Dict[str, str] = {}
    for name, value in given.items():
        spec = OPTIONS.get(name)
        if spec is None:
            raise TypeError(f"mesh() got an unexpected keyword argument '{name}'")
        if "choices" in spec:
            if not isinstance(value, str):
                raise InputError(f"{name} must be one of {', '.join(map(repr, spec['choices']))},"
                                 f" got {value!r}")
            choices[name] = value
        elif isinstance(value, bool) or not isinstance(value, (int, float, np.integer,
                                                                np.floating)):
            raise InputError(f"{name} must be a number, got {value!r}")
        else:
            numbers[name] = float(value)
    return numbers, choices


def mesh(strokes: Any, **options: Any) -> Mesh:
    return Mesh(_core.mesh(as_strokes(strokes), *_split_options(options)))


def _option_line(spec: Dict[str, Any]) -> str:
    if "choices" in spec:
        kind = " | ".join(f'"{c}"' for c in spec["choices"])
    else:
        kind = f"{'int' if spec['integer'] else 'float'} in [{spec['min']:g}, {spec['max']:g}]"
    return f"    ``{spec['name']}`` ({kind}, default {spec['default']!r}): {spec['help']}"


mesh.__signature__ = inspect.Signature(  # type: ignore[attr-defined]
    [inspect.Parameter("strokes", inspect.Parameter.POSITIONAL_OR_KEYWORD)] +
    [inspect.Parameter(o["name"], inspect.Parameter.KEYWORD_ONLY, default=o["default"])
     for o in _core.OPTIONS],
    return_annotation=Mesh)
mesh.__doc__ = """Meshes a drawing of visible contours into a smooth closed surface.

    ``strokes``: a path to a .json or .svg drawing, a smoothsketch-strokes dict, or a list of
    strokes, each an (N, 2) array of screen coordinates (y down; an open stroke), a
    ``(points, closed)`` pair, a :class:`Stroke` or a ``{"points": ..., "closed": ...}`` dict.

    The keyword arguments are the command line's ``mesh`` options (``--time-limit`` is
    ``time_limit``), with its defaults and ranges; ``alternative`` picks the K-th ranked
    completion (see :func:`complete`). A value out of range raises :class:`InputError`. The run
    stops with :class:`LimitError` after ``time_limit`` seconds (a watchdog raises it even if a
    stage does not stop in time) or past a ``max_*`` limit; Ctrl-C interrupts it. Raises
    :class:`InputError` or :class:`NotCompletableError` for drawings it cannot mesh. Releases
    the GIL while meshing, so threads mesh in parallel.

""" + "\n".join(_option_line(o) for o in _core.OPTIONS) + "\n"


@dataclass(frozen=True)
class Alternative:
    """One reading of the drawing: its hidden contours and the surface they imply.

    ``energy`` is the sum of the hidden paths' energies (likelihood exp(-energy)); ``score``
    adds the topology prior and ranks the readings (lower first). ``hidden_curves`` are
    (K, 2) arrays and ``hidden_cusps`` an (H, 2) array in the drawing's screen coordinates
    (y down), as the strokes: the mesh of this reading has its vertex (x, y, z) over the
    point (x, -y). ``reversed_strokes``: the input strokes this reading runs the other way
    from the first reading (readings of other stroke directions; empty for most)."""

    energy: float
    score: float
    genus: int
    components: int
    euler_characteristic: int
    hidden_curves: List[np.ndarray] = field(repr=False)
    hidden_cusps: np.ndarray = field(repr=False)
    reversed_strokes: List[int] = field(default_factory=list)


@dataclass(frozen=True)
class Completion:
    """The ranked readings of a drawing, best first, and the strokes as the pipeline used
    them for the first reading (joined where their ends meet, in their inferred directions):
    ``reversed_strokes`` the input strokes run against their drawn direction, ``joined_strokes``
    the groups of input strokes joined into one, each in order along it."""

    alternatives: List[Alternative]
    strokes: List[Stroke] = field(repr=False)
    reversed_strokes: List[int] = field(default_factory=list)
    joined_strokes: List[List[int]] = field(default_factory=list)

    @property
    def best(self) -> Alternative:
        return self.alternatives[0]


def complete(strokes: Any, *, orient: str = OPTIONS["orient"]["default"],
             time_limit: float = OPTIONS["time_limit"]["default"]) -> Completion:
    """Infers the hidden contours of a drawing: its ranked readings (see :class:`Alternative`).

    ``strokes``, ``orient`` and ``time_limit`` as for :func:`mesh`; ``mesh(strokes,
    alternative=k)`` meshes ``complete(strokes).alternatives[k]``. Releases the GIL while
    completing."""
    alternatives, used, changes = _core.complete(as_strokes(strokes), orient, time_limit)
    return Completion([Alternative(**a) for a in alternatives],
                      [Stroke(points, closed) for points, closed in used],
                      changes["reversed_strokes"], changes["joined_strokes"])
