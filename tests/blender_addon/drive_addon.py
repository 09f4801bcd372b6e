"""Run inside Blender (``blender -b --factory-startup --python THIS -- REQUEST.json``): install the add-on zip,
import a BVH clip with Blender's defaults, run each task of REQUEST through the add-on's operator and write what
came of it to the JSON file REQUEST names. Used by tests/blender_addon/test_addon.py; needs nothing but Blender.

REQUEST: {"zip", "clip", "out", "command", "tasks": [{"name", "task", "settings", "keys", "bones"}],
"failures": [{"name", "command", "settings"}]}. For every task the record holds the new actions (names, frame
ranges, every bone's armature-space head at every frame), the operator's report, the original action's keys
before and after, and the scene's frame rate.
"""

import builtins
import json
import os
import sys
import traceback

import addon_utils
import bpy


def install(zip_path: str) -> None:
    bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
    addon_utils.enable("motionsynth_blender", default_set=True, handle_error=_raise)
    addon_utils.enable("io_anim_bvh", default_set=True, handle_error=_raise)


def _raise(e: Exception) -> None:
    raise e


def import_clip(path: str) -> bpy.types.Object:
    """The clip as an animator imports it: Blender's defaults (Y-up file turned Z up, scene rate set)."""
    from motionsynth_blender import blender_io

    blender_io.patch_bvh_importer()
    bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
    return bpy.context.view_layer.objects.active


def keys_of(action: bpy.types.Action) -> list:
    return [[fc.data_path, fc.array_index, [list(kp.co) for kp in fc.keyframe_points]] for fc in action.fcurves]


def heads(obj: bpy.types.Object, action: bpy.types.Action) -> dict:
    """Every bone's armature-space head at every frame of ``action`` played on ``obj``."""
    first, last = (int(round(f)) for f in action.frame_range)
    kept = obj.animation_data.action
    obj.animation_data.action = action
    frames = []
    for f in range(first, last + 1):
        bpy.context.scene.frame_set(f)
        frames.append([list(b.head) for b in obj.pose.bones])
    obj.animation_data.action = kept
    return {"first": first, "last": last, "names": [b.name for b in obj.pose.bones], "heads": frames}


def select(obj: bpy.types.Object, keys: list, bones: list) -> None:
    """Select the keys on ``keys`` frames (every channel) and the ``bones``; nothing else."""
    for fc in obj.animation_data.action.fcurves:
        for kp in fc.keyframe_points:
            kp.select_control_point = int(round(kp.co[0])) in keys
    for b in obj.data.bones:
        b.select = b.name in bones


def run_operator(obj: bpy.types.Object, settings: dict, command: str) -> dict:
    """Set the panel's settings and the command preference, run the operator; its result or error message."""
    scene_settings = bpy.context.scene.motionsynth
    for key, value in settings.items():
        setattr(scene_settings, key, value)
    bpy.context.preferences.addons["motionsynth_blender"].preferences.command = command
    bpy.context.view_layer.objects.active = obj
    before = set(bpy.data.actions)
    try:
        result = bpy.ops.motionsynth.synthesize()
        error = None
    except RuntimeError as e:  # the operator's ERROR report
        result, error = None, str(e)
    new = [a for a in bpy.data.actions if a not in before]
    return {"result": sorted(result) if result else None, "error": error, "new": new}


def main() -> None:
    request = json.loads(open(sys.argv[sys.argv.index("--") + 1]).read())
    install(request["zip"])
    obj = import_clip(request["clip"])
    original = obj.animation_data.action
    record = {"blender": bpy.app.version_string, "fps": bpy.context.scene.render.fps,
              "fps_base": bpy.context.scene.render.fps_base, "original": heads(obj, original), "tasks": {},
              "failures": {}}
    for t in request["tasks"]:
        keys_before = keys_of(original)
        select(obj, t.get("keys", []), t.get("bones", []))
        ran = run_operator(obj, {"task": t["task"], **t["settings"]}, request["command"])
        record["tasks"][t["name"]] = {
            "result": ran["result"], "error": ran["error"],
            "actions": {a.name: {**heads(obj, a), "fake_user": a.use_fake_user} for a in ran["new"]},
            "nla_tracks": [tr.name for tr in obj.animation_data.nla_tracks],
            "keys_unchanged": keys_of(original) == keys_before,
            "active_action": obj.animation_data.action.name,
            "fps": [bpy.context.scene.render.fps, bpy.context.scene.render.fps_base],
            "objects": len(bpy.data.objects)}
    for f in request.get("failures", []):
        select(obj, f.get("keys", []), [])
        if "path" in f:  # a PATH without the command
            os.environ["PATH"] = f["path"]
        ran = run_operator(obj, f["settings"], f["command"])
        record["failures"][f["name"]] = {"error": ran["error"], "new": len(ran["new"])}
    with builtins.open(request["out"], "w") as f:
        json.dump(record, f)


try:
    main()
except Exception:
    traceback.print_exc()
    sys.exit(1)
