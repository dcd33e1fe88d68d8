# SPDX-License-Identifier: GPL-3.0-or-later
# Run by ctest as: blender -b --factory-startup --python test_addon.py -- ADDON_DIR EXE DATA_DIR
#   [VENV]
# Draws the bean and the torus as Grease Pencil strokes, runs "Mesh from strokes" on each and
# checks the new object: closed, and of the drawing's genus and components.
import glob
import json
import os
import sys

import bmesh
import bpy

args = sys.argv[sys.argv.index("--") + 1:]
addon_dir, exe, data = args[:3]
# Optional: a virtual environment with the Python package (tests/python/run_tests.sh makes
# one), which the add-on then meshes through instead of the CLI.
venv = args[3] if len(args) > 3 else None
if venv:
    sys.path[:0] = glob.glob(os.path.join(venv, "lib", "python3*", "site-packages"))
    try:
        import smoothsketch  # noqa: F401
    except ImportError as e:
        print(f"skipped: no smoothsketch package in {venv} ({e})")
        sys.exit(77)  # ctest: skipped (python_package did not install it)
sys.path.insert(0, addon_dir)
os.environ["SMOOTHSKETCH_EXE"] = exe
import smoothsketch_addon  # noqa: E402

smoothsketch_addon.register()
failures = []


def check(what, ok):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


uses_package = smoothsketch_addon.bridge.backend("") is None
check(f"meshes through the {'package' if venv else 'CLI'}", uses_package == bool(venv))


def grease_pencil_from(sketch_path, scale):
    """A Grease Pencil object whose strokes, in its X-Z plane, are the sketch's (y down)."""
    sketch = json.load(open(sketch_path))
    gp = bpy.data.grease_pencils.new(os.path.basename(sketch_path))
    frame = gp.layers.new("contours").frames.new(1)
    for s in sketch["strokes"]:
        stroke = frame.strokes.new()
        stroke.points.add(len(s["points"]))
        for p, (x, y) in zip(stroke.points, s["points"]):
            p.co = (x * scale, 0.0, -y * scale)
        stroke.use_cyclic = s["closed"]
    obj = bpy.data.objects.new(gp.name, gp)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    return obj


def topology(obj):
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    closed = all(len(e.link_faces) == 2 for e in bm.edges)
    seen, components = set(), 0
    for v in bm.verts:
        if v.index in seen:
            continue
        components += 1
        stack = [v]
        while stack:
            u = stack.pop()
            if u.index in seen:
                continue
            seen.add(u.index)
            stack.extend(e.other_vert(u) for e in u.link_edges)
    chi = len(bm.verts) - len(bm.edges) + len(bm.faces)
    bm.free()
    return closed, components, (2 * components - chi) // 2


for name, genus, components in (("bean.json", 0, 1), ("torus_front.json", 1, 1)):
    gp = grease_pencil_from(os.path.join(data, name), 0.01)
    result = bpy.ops.smoothsketch.mesh_from_strokes()
    check(f"{name}: operator finished", result == {"FINISHED"})
    new = bpy.context.view_layer.objects.active
    check(f"{name}: a new mesh object", new is not gp and new.type == "MESH")
    if new.type != "MESH":
        continue
    closed, n, g = topology(new)
    check(f"{name}: closed", closed)
    check(f"{name}: genus {genus} (got {g}), components {components} (got {n})",
          g == genus and n == components)
    # Aligned with the drawing: the mesh spans the strokes' extent in X and Z, bulging in Y.
    xs = [v.co.x for v in new.data.vertices]
    zs = [v.co.z for v in new.data.vertices]
    px = [p.co.x for l in gp.data.layers for s in l.active_frame.strokes for p in s.points]
    pz = [p.co.z for l in gp.data.layers for s in l.active_frame.strokes for p in s.points]
    check(f"{name}: spans the drawing",
          abs(min(xs) - min(px)) < 0.05 * (max(px) - min(px)) and
          abs(max(zs) - max(pz)) < 0.05 * (max(pz) - min(pz)))

# A drawing that cannot be completed: the error reaches Blender, no object is added.
gp = bpy.data.grease_pencils.new("open")
frame = gp.layers.new("contours").frames.new(1)
stroke = frame.strokes.new()
stroke.points.add(3)
for p, co in zip(stroke.points, ((0, 0, 0), (1, 0, 0), (1, 0, 1))):
    p.co = co
obj = bpy.data.objects.new("open", gp)
bpy.context.scene.collection.objects.link(obj)
bpy.context.view_layer.objects.active = obj
before = len(bpy.data.objects)
try:
    result = bpy.ops.smoothsketch.mesh_from_strokes()
except RuntimeError as e:  # operators that report an error raise in background mode
    result = {"CANCELLED"}
    print("reported:", e)
check("a lone open stroke is refused", result == {"CANCELLED"})
check("nothing added on refusal", len(bpy.data.objects) == before)

sys.exit(1 if failures else 0)
