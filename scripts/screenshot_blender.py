"""The screenshots of docs/blender.md: Blender's Animation workspace with the add-on's panel in the Dope Sheet
sidebar, before and after an in-betweening request (three samples as muted NLA tracks).

    xvfb-run -s "-screen 0 1600x1000x24" blender --factory-startup --python scripts/screenshot_blender.py -- \\
        CLIP.bvh MOTIONSYNTH_COMMAND OUT_DIR

Installs the add-on from blender/motionsynth_blender into Blender's user scripts (set BLENDER_USER_SCRIPTS to a
scratch folder to keep yours clean), imports CLIP.bvh with Blender's defaults, selects the keys at frames 11 and
41, and writes OUT_DIR/blender_panel.png and OUT_DIR/blender_samples.png.
"""

import sys
from pathlib import Path

import addon_utils
import bpy

REPO = Path(__file__).resolve().parents[1]
CLIP, COMMAND, OUT = sys.argv[sys.argv.index("--") + 1:]


def setup() -> None:
    bpy.ops.preferences.addon_install(filepath=_zip(), overwrite=True)
    addon_utils.enable("motionsynth_blender", default_set=True)
    # Blender 3.4 shows a sidebar's first tab and a script cannot pick another: the tabs before ours go
    addon_utils.disable("pose_library")
    bpy.utils.unregister_class(bpy.types.DOPESHEET_PT_action)
    from motionsynth_blender import blender_io

    bpy.context.preferences.addons["motionsynth_blender"].preferences.command = COMMAND
    blender_io.patch_bvh_importer()
    bpy.data.objects.remove(bpy.data.objects["Cube"])
    bpy.ops.import_anim.bvh(filepath=CLIP, update_scene_fps=True, update_scene_duration=True, global_scale=0.01)
    arm = bpy.context.view_layer.objects.active
    for fc in arm.animation_data.action.fcurves:
        for kp in fc.keyframe_points:
            kp.select_control_point = int(round(kp.co[0])) in (11, 41)
    for bone in arm.data.bones:  # all but the static root (a long bone from the origin): the view frames them
        bone.select = bone.name != "joint_Root"
    bpy.context.scene.frame_start, bpy.context.scene.frame_end = 1, 64
    settings = bpy.context.scene.motionsynth
    settings.model, settings.action_label, settings.style_label, settings.output = "bandai", "walk", "elderly", "NLA"
    bpy.context.scene.frame_set(26)


def _zip() -> str:
    sys.path.insert(0, str(REPO / "scripts"))
    from build_blender_addon import build

    return str(build(Path(bpy.app.tempdir or "/tmp")))


def show(space_type: str) -> None:
    """The Animation workspace's main editor as ``space_type``, sidebar open on the Motionsynth tab."""
    window = bpy.context.window_manager.windows[0]
    # the editor goes to the big 3D view's place, so that the whole panel shows; the 3D view to its
    area = max((a for a in window.screen.areas if a.type in ("VIEW_3D", space_type)), key=lambda a: a.height)
    for other in window.screen.areas:  # ... to the bottom editor's place
        if other.type in ("DOPESHEET_EDITOR", "NLA_EDITOR") and other != area:
            other.type = "VIEW_3D"
    area.type = space_type
    space = area.spaces.active
    space.show_region_ui = True
    if space_type == "DOPESHEET_EDITOR":
        space.ui_mode = "ACTION"
    space.dopesheet.show_only_selected = False


def frame_views() -> None:
    """Both editors on the clip (once they have drawn: a changed area has no regions before)."""
    window = bpy.context.window_manager.windows[0]
    for area in window.screen.areas:
        if area.type == "DOPESHEET_EDITOR":
            _in(window, area, "WINDOW", bpy.ops.action.view_all)
        elif area.type == "NLA_EDITOR":
            _in(window, area, "WINDOW", bpy.ops.nla.view_all)
        elif area.type == "VIEW_3D":
            arm = bpy.context.view_layer.objects.active
            view = area.spaces.active.region_3d
            view.view_location = arm.matrix_world @ arm.pose.bones["Hips"].head
            view.view_distance = 3.5


def _in(window, area, region_type: str, op) -> None:
    region = next(r for r in area.regions if r.type == region_type)
    with bpy.context.temp_override(window=window, screen=window.screen, area=area, region=region):
        op()


def shoot(name: str) -> None:
    window = bpy.context.window_manager.windows[0]
    with bpy.context.temp_override(window=window, screen=window.screen, area=window.screen.areas[0]):
        bpy.ops.screen.screenshot(filepath=str(Path(OUT) / name))


def step(state=[0]):  # noqa: B006 (the timer's own counter)
    """Timer steps with a redraw between them (a window must draw before its screenshot)."""
    state[0] += 1
    if state[0] == 1:  # the workspace's screen is the window's from the next redraw on
        setup()
        bpy.context.window_manager.windows[0].workspace = bpy.data.workspaces["Animation"]
    elif state[0] == 2:
        show("DOPESHEET_EDITOR")
    elif state[0] in (3, 6):
        frame_views()
    elif state[0] == 4:
        shoot("blender_panel.png")
    elif state[0] == 5:
        bpy.ops.motionsynth.synthesize()
        show("NLA_EDITOR")
    elif state[0] == 7:
        shoot("blender_samples.png")
        bpy.ops.wm.quit_blender()
        return None
    return 2.0


bpy.app.timers.register(step, first_interval=2.0)
