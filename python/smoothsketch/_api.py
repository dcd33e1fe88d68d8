# SPDX-License-Identifier: GPL-3.0-or-later
"""mesh() and complete(): a drawing in, a closed mesh or the ranked completions out."""

import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

from . import _core
from ._strokes import Stroke, as_strokes


class Mesh:
    """A closed triangle mesh: ``vertices`` (V, 3) float64 in drawing units with y = -y_screen
    and the viewer at +z; ``faces`` (F, 3) int32, counter-clockwise seen from outside;
    ``report`` the run report (counts, topology, per-stage times), as ``smoothsketch mesh
    --report`` writes it, without the fit figures. The arrays view the library's own mesh (no
    copy); the report is made on first use."""

    __slots__ = ("_run", "_report", "vertices", "faces")

    def __init__(self, run: Any):
        self._run = run
        self._report: Optional[Dict[str, Any]] = None
        self.vertices: np.ndarray = run.vertices
        self.faces: np.ndarray = run.faces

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


def mesh(strokes: Any, *, resolution: float = 1.0, inflation: float = 1.0,
         alternative: int = 0, orient: str = "infer", smoothing: float = 1.0,
         subdivisions: int = 1, surface: str = "smooth", time_limit: float = 5.0,
         max_points: int = 2_000_000, max_strokes: int = 10_000, max_endpoints: int = 200,
         max_triangles: int = 2_000_000) -> Mesh:
    """Meshes a drawing of visible contours into a smooth closed surface.

    ``strokes``: a path to a .json or .svg drawing, a smoothsketch-strokes dict, or a list of
    strokes, each an (N, 2) array of screen coordinates (y down; an open stroke), a
    ``(points, closed)`` pair, a :class:`Stroke` or a ``{"points": ..., "closed": ...}`` dict.

    ``resolution`` (larger is finer), ``inflation`` (1 = round), ``smoothing`` (0 = none) and
    ``subdivisions`` (Loop levels) shape the surface; ``alternative`` picks the K-th ranked
    completion (see :func:`complete`); ``orient`` is ``"infer"`` (join pieces, infer every
    stroke's direction) or ``"keep"`` (as drawn); ``surface`` is ``"smooth"`` or ``"paper"``
    (the paper's chain). The run stops with :class:`LimitError` after ``time_limit`` seconds
    or past a ``max_*`` limit. Raises :class:`InputError` or :class:`NotCompletableError` for
    drawings it cannot mesh. Releases the GIL while meshing, so threads mesh in parallel.
    """
    options = _core.MeshOptions(
        resolution=resolution, inflation=inflation, smoothing=smoothing,
        subdivisions=subdivisions, alternative=alternative, orient=orient, surface=surface,
        time_limit=time_limit, max_points=max_points, max_strokes=max_strokes,
        max_endpoints=max_endpoints, max_triangles=max_triangles)
    return Mesh(_core.mesh(as_strokes(strokes), options))


@dataclass(frozen=True)
class Alternative:
    """One reading of the drawing: its hidden contours and the surface they imply.

    ``energy`` is the sum of the hidden paths' energies (likelihood exp(-energy)); ``score``
    adds the topology prior and ranks the readings (lower first). ``hidden_curves`` are
    (K, 2) arrays and ``hidden_cusps`` an (H, 2) array, in the drawing's coordinates."""

    energy: float
    score: float
    genus: int
    components: int
    euler_characteristic: int
    hidden_curves: List[np.ndarray] = field(repr=False)
    hidden_cusps: np.ndarray = field(repr=False)


@dataclass(frozen=True)
class Completion:
    """The ranked readings of a drawing, best first, and the strokes as the pipeline used
    them (joined where their ends meet, in their inferred directions)."""

    alternatives: List[Alternative]
    strokes: List[Stroke] = field(repr=False)

    @property
    def best(self) -> Alternative:
        return self.alternatives[0]


def complete(strokes: Any, *, orient: str = "infer", time_limit: float = 5.0) -> Completion:
    """Infers the hidden contours of a drawing: its ranked readings (see :class:`Alternative`).

    ``strokes`` and ``orient`` as for :func:`mesh`; ``mesh(strokes, alternative=k)`` meshes
    ``complete(strokes).alternatives[k]``. Releases the GIL while completing."""
    alternatives, used = _core.complete(as_strokes(strokes), orient, time_limit)
    return Completion([Alternative(**a) for a in alternatives],
                      [Stroke(points, closed) for points, closed in used])
