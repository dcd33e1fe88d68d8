# SPDX-License-Identifier: GPL-3.0-or-later
"""The package's exceptions: what is wrong, where (stroke, point) and how to fix it (hint)."""

from typing import Optional


class Error(Exception):
    """Base class of every smoothsketch error.

    ``stroke`` and ``point`` are 0-based indices into the input (``None`` when the error is not
    about one stroke or point); ``hint`` says what would help (``None`` when nothing would).
    ``str(error)`` is the whole message, with the place and the hint.
    """

    def __init__(self, message: str, stroke: Optional[int] = None, point: Optional[int] = None,
                 hint: Optional[str] = None):
        super().__init__(message)
        self.stroke = stroke
        self.point = point
        self.hint = hint


class InputError(Error, ValueError):
    """The drawing or an argument is invalid (bad points, inconsistent strokes, unknown option)."""


class NotCompletableError(Error):
    """A valid drawing that no good surface has (the paper's figure 3), or one not supported."""


class LimitError(Error):
    """A limit was reached: points, strokes, open-stroke ends, triangles or the time limit."""


class FileError(Error, OSError):
    """A file could not be read or written."""
