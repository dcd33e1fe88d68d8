# SPDX-License-Identifier: GPL-3.0-or-later
"""smoothsketch for Blender: a closed mesh from the active Grease Pencil object's strokes.

The strokes are read in the Grease Pencil object's drawing plane (its local X-Z plane, the one
Blender's front view draws on), handed to the smoothsketch Python package (or, where Blender's
Python cannot import it, to the command-line tool as a sketch JSON file), and the mesh is added as a new object in the same place, bulging towards the
viewer of the front view (-Y).
"""

bl_info = {
    "name": "smoothsketch",
    "author": "smoothsketch developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > smoothsketch",
    "description": "A smooth closed mesh from Grease Pencil contour strokes (Karpenko & Hughes 2006)",
    "category": "Add Mesh",
}

import bpy

from . import bridge


def _preferences(context):
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon else None


def _executable(context):
    """The smoothsketch command to run, or None to call the Python package."""
    prefs = _preferences(context)
    return bridge.backend(prefs.executable if prefs else "")


class SMOOTHSKETCH_Preferences(bpy.types.AddonPreferences):
    bl_idname = __package__
    executable: bpy.props.StringProperty(
        name="smoothsketch executable",
        description="Path of the smoothsketch command; empty: the smoothsketch Python package "
                    "when Blender's Python imports it, else SMOOTHSKETCH_EXE, then PATH",
        subtype="FILE_PATH",
        default="",
    )

    def draw(self, context):
        self.layout.prop(self, "executable")


class SMOOTHSKETCH_Settings(bpy.types.PropertyGroup):
    alternative: bpy.props.IntProperty(
        name="Reading", description="Which completion of the drawing to mesh (0 = the most likely)",
        default=0, min=0, max=9)
    resolution: bpy.props.FloatProperty(
        name="Resolution", description="Mesh resolution, 1 = default, larger is finer",
        default=1.0, min=0.1, max=8.0)
    inflation: bpy.props.FloatProperty(
        name="Inflation", description="1 = round", default=1.0, min=0.0, max=4.0)
    readings: bpy.props.StringProperty(name="Readings", default="")


def _gp_object(context):
    obj = context.active_object
    if obj is None or obj.type != "GPENCIL":
        return None
    return obj


class SMOOTHSKETCH_OT_readings(bpy.types.Operator):
    """List the completions (readings) of the active Grease Pencil drawing"""
    bl_idname = "smoothsketch.readings"
    bl_label = "List readings"

    def execute(self, context):
        obj = _gp_object(context)
        if obj is None:
            self.report({"ERROR"}, "Select a Grease Pencil object with the contour strokes")
            return {"CANCELLED"}
        try:
            readings = bridge.readings(_executable(context), bridge.strokes_of(obj))
        except bridge.SmoothsketchError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        context.scene.smoothsketch.readings = "; ".join(
            f"{i}: {bridge.describe(r)}" for i, r in enumerate(readings))
        return {"FINISHED"}


class SMOOTHSKETCH_OT_mesh(bpy.types.Operator):
    """Add a smooth closed mesh made from the active Grease Pencil object's contour strokes"""
    bl_idname = "smoothsketch.mesh_from_strokes"
    bl_label = "Mesh from strokes"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = _gp_object(context)
        if obj is None:
            self.report({"ERROR"}, "Select a Grease Pencil object with the contour strokes")
            return {"CANCELLED"}
        settings = context.scene.smoothsketch
        try:
            result = bridge.mesh(_executable(context), bridge.strokes_of(obj),
                                 alternative=settings.alternative,
                                 resolution=settings.resolution, inflation=settings.inflation)
        except bridge.SmoothsketchError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        mesh = bpy.data.meshes.new(obj.name + "_mesh")
        mesh.from_pydata([bridge.to_drawing_plane(v) for v in result.vertices], [],
                         result.faces)
        mesh.update()
        new = bpy.data.objects.new(obj.name + "_mesh", mesh)
        new.matrix_world = obj.matrix_world.copy()
        context.collection.objects.link(new)
        for o in context.selected_objects:
            o.select_set(False)
        new.select_set(True)
        context.view_layer.objects.active = new
        self.report({"INFO"}, "smoothsketch: %d faces, genus %s, %s component(s)" % (
            len(result.faces), result.report.get("genus", "?"),
            result.report.get("components", "?")))
        return {"FINISHED"}


class SMOOTHSKETCH_PT_panel(bpy.types.Panel):
    bl_label = "smoothsketch"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "smoothsketch"

    def draw(self, context):
        settings = context.scene.smoothsketch
        col = self.layout.column()
        col.prop(settings, "alternative")
        col.prop(settings, "resolution")
        col.prop(settings, "inflation")
        col.operator(SMOOTHSKETCH_OT_readings.bl_idname)
        if settings.readings:
            for line in settings.readings.split("; "):
                col.label(text=line)
        col.operator(SMOOTHSKETCH_OT_mesh.bl_idname)


_classes = (SMOOTHSKETCH_Preferences, SMOOTHSKETCH_Settings, SMOOTHSKETCH_OT_readings,
            SMOOTHSKETCH_OT_mesh, SMOOTHSKETCH_PT_panel)


def register():
    for c in _classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.smoothsketch = bpy.props.PointerProperty(type=SMOOTHSKETCH_Settings)


def unregister():
    del bpy.types.Scene.smoothsketch
    for c in reversed(_classes):
        bpy.utils.unregister_class(c)
