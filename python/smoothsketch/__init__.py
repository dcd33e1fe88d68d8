# SPDX-License-Identifier: GPL-3.0-or-later
"""smoothsketch: a drawing of visible contours becomes a smooth, closed 3D surface.

Karpenko & Hughes, "SmoothSketch" (SIGGRAPH 2006). ``mesh(strokes)`` infers the hidden
contours and returns a closed triangle mesh as NumPy arrays; ``complete(strokes)`` returns the
ranked readings of the drawing; ``read_sketch(path)`` reads a .json or .svg drawing.
"""

from ._core import __version__
from ._errors import Error, FileError, InputError, LimitError, NotCompletableError
from ._strokes import Stroke, read_sketch
from ._api import Alternative, Completion, Mesh, complete, mesh

__all__ = ["Alternative", "Completion", "Error", "FileError", "InputError", "LimitError", "Mesh",
           "NotCompletableError", "Stroke", "__version__", "complete", "mesh", "read_sketch"]
