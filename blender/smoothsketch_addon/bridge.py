# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's link to smoothsketch: the Python package when Blender's Python can import it
(docs/python.md), else the smoothsketch command, with the strokes as sketch JSON.

Kept free of bpy apart from reading strokes, so that it can be tested outside Blender.
"""

import json
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field


class SmoothsketchError(RuntimeError):
    """What smoothsketch said when it could not mesh the drawing."""


@dataclass
class Result:
    vertices: list = field(default_factory=list)
    faces: list = field(default_factory=list)
    report: dict = field(default_factory=dict)


def package():
    """The smoothsketch Python package, or None when Blender's Python cannot import it."""
    try:
        import smoothsketch
    except ImportError:
        return None
    return smoothsketch


def backend(configured=""):
    """What meshes: the executable set in the preferences, else the package, else the
    smoothsketch command (SMOOTHSKETCH_EXE, then PATH). None stands for the package."""
    if configured or package() is None:
        return find_executable(configured)
    return None


def find_executable(configured=""):
    for candidate in (configured, os.environ.get("SMOOTHSKETCH_EXE", ""),
                      shutil.which("smoothsketch") or ""):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    raise SmoothsketchError("smoothsketch executable not found: set it in the add-on's "
                            "preferences, or SMOOTHSKETCH_EXE, or put it on PATH")


def strokes_of(gp_object):
    """The strokes of the active frame of every visible layer, in the object's X-Z plane, as
    drawing coordinates (x right, y down)."""
    strokes = []
    for layer in gp_object.data.layers:
        if layer.hide or layer.active_frame is None:
            continue
        for s in layer.active_frame.strokes:
            points = [(p.co.x, -p.co.z) for p in s.points]
            if len(points) >= 2:
                strokes.append({"points": points, "closed": bool(s.use_cyclic)})
    return strokes


def to_drawing_plane(v):
    """A smoothsketch vertex (x, y, z; the drawing point is (x, -y), the viewer at +z) in the
    Grease Pencil object's frame: the drawing in its X-Z plane, the viewer at -Y."""
    x, y, z = v
    return (x, -z, y)


def sketch_json(strokes):
    return {"format": "smoothsketch-strokes", "version": 1,
            "strokes": [{"points": [list(p) for p in s["points"]], "closed": s["closed"]}
                        for s in strokes]}


def _run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        message = (r.stderr or r.stdout).strip().splitlines()
        raise SmoothsketchError(message[-1] if message else "smoothsketch failed (exit %d)"
                                % r.returncode)
    return r


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append(tuple(float(t) for t in line.split()[1:4]))
            elif line.startswith("f "):
                faces.append(tuple(int(t.split("/")[0]) - 1 for t in line.split()[1:]))
    return vertices, faces


def mesh(executable, strokes, alternative=0, resolution=1.0, inflation=1.0):
    """executable None: through the package."""
    if not strokes:
        raise SmoothsketchError("the Grease Pencil object has no strokes in its active frames")
    if executable is None:
        ss = package()
        try:
            m = ss.mesh(strokes, alternative=alternative, resolution=resolution,
                        inflation=inflation)
        except ss.Error as e:
            raise SmoothsketchError(str(e)) from None
        return Result(m.vertices.tolist(), m.faces.tolist(), m.report)
    with tempfile.TemporaryDirectory(prefix="smoothsketch-") as d:
        sketch, out, report = (os.path.join(d, n) for n in ("sketch.json", "mesh.obj", "r.json"))
        with open(sketch, "w") as f:
            json.dump(sketch_json(strokes), f)
        _run([executable, "mesh", sketch, "-o", out, "--report", report,
              "--alternative", str(alternative), "--resolution", str(resolution),
              "--inflation", str(inflation)])
        vertices, faces = read_obj(out)
        with open(report) as f:
            return Result(vertices, faces, json.load(f))


def readings(executable, strokes):
    """The ranked completions of the drawing: genus, components and energy of each."""
    if executable is None:
        ss = package()
        try:
            c = ss.complete(strokes)
        except ss.Error as e:
            raise SmoothsketchError(str(e)) from None
        return [{"genus": a.genus, "components": a.components, "energy": a.energy}
                for a in c.alternatives]
    with tempfile.TemporaryDirectory(prefix="smoothsketch-") as d:
        sketch, svg, out = (os.path.join(d, n) for n in ("sketch.json", "c.svg", "c.json"))
        with open(sketch, "w") as f:
            json.dump(sketch_json(strokes), f)
        _run([executable, "complete", sketch, "-o", svg, "--json", out])
        with open(out) as f:
            return json.load(f).get("alternatives", [])


def describe(reading):
    n, g = reading.get("components", 0), reading.get("genus", 0)
    bodies = "one body" if n == 1 else f"{n} bodies"
    holes = "" if g == 0 else (", with a hole" if g == 1 else f", with {g} holes")
    return bodies + holes
