"""Motionsynth for Blender: in-between, extend, repair, interpolate and generate the active armature's action with
motionsynth's models, through the ``motionsynth`` command (no PyTorch inside Blender). See docs/blender.md.

Only ``register`` imports ``bpy``: ``tasks`` and ``job`` load in any Python (the tests import them without Blender).
"""

bl_info = {
    "name": "Motionsynth",
    "author": "motionsynth",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Dope Sheet / NLA Editor > Sidebar (N) > Motionsynth",
    "description": "In-betweening, prediction, limb repair, key-frame interpolation and generation by label "
                   "through the motionsynth command",
    "category": "Animation",
}


def register() -> None:
    from . import ui

    ui.register()


def unregister() -> None:
    from . import ui

    ui.unregister()
