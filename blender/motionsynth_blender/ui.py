"""The panel (Dope Sheet and NLA sidebar, tab "Motionsynth"), its settings, the add-on preferences and the
operator that runs a request: modal with a timer from the panel (status-bar progress, Esc cancels), blocking when
called from a script or in background mode."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import bpy
from bpy.props import EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import blender_io, tasks
from .job import CommandError, Job, find_command

ADDON = __package__
TASK_ITEMS = [
    ("inbetween", "In-between", "Fill the frames between the first and last selected keys"),
    ("extend_forward", "Extend forwards", "Add N frames after the action's last frame (prediction)"),
    ("extend_backward", "Extend backwards", "Add N frames before the action's first frame"),
    ("limb_repair", "Limb repair", "Re-synthesise the selected bones over the selected keys' frames"),
    ("keyframes", "Key frames", "Keep only the selected (else all) keyed frames and synthesise the rest"),
    ("generate", "Generate", "N new frames from the action label alone, on this rig"),
]
MODEL_ITEMS = [("cmu", "CMU", "Shipped model trained on CMU Mocap"),
               ("bandai", "Bandai-Namco", "Shipped model trained on Bandai-Namco Research Motiondataset 2"),
               ("PATH", "Checkpoint", "A checkpoint file or run folder")]
OUTPUT_ITEMS = [("ACTIONS", "Actions", "K new actions (kept with a fake user), the active action unchanged"),
                ("NLA", "NLA strips", "K new actions, each also on a muted NLA track of the armature")]
TIMEOUT_S = 3600.0  # blocking runs only (scripts, background mode): the modal run has Esc


class MotionsynthPreferences(bpy.types.AddonPreferences):
    bl_idname = ADDON

    command: StringProperty(name="motionsynth command", subtype="FILE_PATH", default="",
                            description="Path of the motionsynth executable; empty: the one on PATH")

    def draw(self, context):
        self.layout.prop(self, "command")
        try:
            self.layout.label(text=f"Uses: {find_command(self.command)}")
        except CommandError as e:
            self.layout.label(text=str(e)[:120], icon="ERROR")


class MotionsynthSettings(bpy.types.PropertyGroup):
    task: EnumProperty(name="Task", items=TASK_ITEMS, default="inbetween")
    frames: IntProperty(name="Frames", default=30, min=1, max=100000,
                        description="Frames to add (extend) or to generate")
    samples: IntProperty(name="Samples", default=3, min=1, max=100, description="Alternatives: one action each")
    seed: IntProperty(name="Seed", default=0, min=0, description="Same seed, same samples")
    temperature: FloatProperty(name="Temperature", default=1.0, min=0.0, max=3.0,
                               description="0: the most likely motion; 1: the trained spread")
    model: EnumProperty(name="Model", items=MODEL_ITEMS, default="bandai")
    checkpoint: StringProperty(name="Checkpoint", subtype="FILE_PATH", default="",
                               description="Checkpoint file or run folder (model: Checkpoint)")
    action_label: StringProperty(name="Action", default="", description="Action label (empty: none)")
    style_label: StringProperty(name="Style", default="", description="Style label (empty: none)")
    output: EnumProperty(name="Output", items=OUTPUT_ITEMS, default="ACTIONS")

    def checkpoint_argument(self) -> str:
        return bpy.path.abspath(self.checkpoint) if self.model == "PATH" else self.model


def _active_armature(context) -> bpy.types.Object:
    obj = context.active_object
    if obj is None or obj.type != "ARMATURE":
        raise tasks.RequestError("select an armature (the active object) whose action to work on")
    if obj.animation_data is None or obj.animation_data.action is None:
        raise tasks.RequestError(f"{obj.name} has no active action")
    return obj


def build_request(obj: bpy.types.Object, settings: MotionsynthSettings) -> tasks.Request:
    """The request of the chosen task on ``obj``'s active action and the Dope Sheet selection."""
    action = obj.animation_data.action
    start, end = blender_io.action_frames(action)
    selected = blender_io.keyed_frames(action, selected_only=True)
    if settings.task == "inbetween":
        return tasks.inbetween(start, end, selected)
    if settings.task in ("extend_forward", "extend_backward"):
        return tasks.extend(start, end, settings.frames, backward=settings.task == "extend_backward")
    if settings.task == "limb_repair":
        return tasks.limb_repair(start, end, blender_io.selected_bones(obj), selected)
    if settings.task == "keyframes":
        return tasks.keyframes(start, end, selected or blender_io.keyed_frames(action, selected_only=False))
    return tasks.generate(start, settings.frames)


class MOTIONSYNTH_OT_synthesize(bpy.types.Operator):
    """Run the chosen task through the motionsynth command and add the samples as new actions"""

    bl_idname = "motionsynth.synthesize"
    bl_label = "Synthesise"
    bl_options = {"REGISTER"}

    _timer = None

    def _start(self, context) -> None:
        """Export the clip and start ``motionsynth complete`` on it."""
        settings = context.scene.motionsynth
        exe = find_command(context.preferences.addons[ADDON].preferences.command)  # the first thing to set up
        self.target = _active_armature(context)
        self.request = build_request(self.target, settings)
        self.folder = Path(tempfile.mkdtemp(prefix="motionsynth-blender-"))
        clip = self.folder / "clip.bvh"
        blender_io.export_clip(self.target, self.request.first, self.request.last, clip)
        argv = tasks.command_line(exe, self.request, str(clip), str(self.folder / "samples"),
                                  up=blender_io.armature_up_axis(self.target),
                                  checkpoint=settings.checkpoint_argument(), samples=settings.samples,
                                  seed=settings.seed, temperature=settings.temperature,
                                  action=settings.action_label.strip(), style=settings.style_label.strip())
        self.settings = {"seed": settings.seed, "samples": settings.samples, "output": settings.output}
        self.job = Job(argv, self.folder)

    def _try_start(self, context) -> bool:
        """`_start`, reporting why it failed (and removing what it made) instead of raising."""
        self.folder = None
        try:
            self._start(context)
        except (tasks.RequestError, CommandError, ValueError, RuntimeError) as e:
            if self.folder is not None:
                shutil.rmtree(self.folder, ignore_errors=True)
            self.report({"ERROR"}, str(e))
            return False
        return True

    def _finish(self, context, code: int) -> set[str]:
        """Import the samples as new actions (or report why there are none), then remove the temporary files."""
        try:
            if code != 0:
                raise self.job.failure(code)
            names = self._add_samples()
        except (CommandError, RuntimeError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        finally:
            shutil.rmtree(self.folder, ignore_errors=True)
        notes = "".join(f"; {n}" for n in self.request.notes)
        self.report({"INFO"}, f"motionsynth {self.request.task} ({self.request.spec}): {len(names)} new actions "
                              f"{', '.join(names)} in {self.job.seconds:.1f} s{notes}")
        return {"FINISHED"}

    def _add_samples(self) -> list[str]:
        base = self.target.animation_data.action.name
        names = []
        for k in range(1, self.settings["samples"] + 1):
            path = self.folder / "samples" / f"sample_{k}.bvh"
            if not path.is_file():
                raise CommandError(f"motionsynth wrote no {path.name} in {path.parent}: {self.job.stdout()[-300:]}")
            sample = blender_io.import_sample(path)
            try:
                name = tasks.action_name(base, self.request.task, self.settings["seed"], k)
                action = blender_io.bake_onto(self.target, sample, self.request.first, self.request.last, name)
            finally:
                blender_io.remove_armature(sample)
            action.use_fake_user = True  # kept in the file though no object plays it
            if self.settings["output"] == "NLA":
                track = self.target.animation_data.nla_tracks.new()
                track.name, track.mute = action.name, True
                track.strips.new(action.name, self.request.first, action)
            names.append(action.name)
        _make_active(self.target)
        return names

    def execute(self, context):
        """Blocking run (scripts, ``blender -b``): no timer runs there, so wait for the command."""
        if not self._try_start(context):
            return {"CANCELLED"}
        try:
            code = self.job.wait(TIMEOUT_S)
        except CommandError as e:  # it ran past the time limit and was stopped
            shutil.rmtree(self.folder, ignore_errors=True)
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return self._finish(context, code)

    def invoke(self, context, event):
        if not self._try_start(context):
            return {"CANCELLED"}
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.25, window=context.window)
        wm.progress_begin(0, 100)
        wm.modal_handler_add(self)
        self._status(context)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self.job.cancel()
            self._stop(context)
            shutil.rmtree(self.folder, ignore_errors=True)
            self.report({"WARNING"}, f"motionsynth {self.request.task}: cancelled after {self.job.seconds:.1f} s")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        code = self.job.poll()
        if code is None:
            self._status(context)
            return {"RUNNING_MODAL"}
        self._stop(context)
        return self._finish(context, code)

    def cancel(self, context) -> None:
        """Blender ends the operator itself (a file loaded, the window closed): stop the command too."""
        self.job.cancel()
        self._stop(context)
        shutil.rmtree(self.folder, ignore_errors=True)

    def _status(self, context) -> None:
        """The status bar line (and the cursor's progress): elapsed time, windows done when the command says."""
        done = self.job.progress()
        part = f", window {done[0]} of {done[1]}" if done else ""
        context.workspace.status_text_set(f"motionsynth {self.request.task} ({self.request.spec}): "
                                          f"{self.job.seconds:.0f} s{part}. Esc to cancel")
        if done:
            context.window_manager.progress_update(int(100 * done[0] / max(done[1], 1)))

    def _stop(self, context) -> None:
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        context.workspace.status_text_set(None)


def _make_active(obj: bpy.types.Object) -> None:
    """Leave the armature the active, selected object again (the importer selected each sample)."""
    for o in bpy.context.selected_objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


class MotionsynthPanelMixin:
    bl_region_type = "UI"
    bl_category = "Motionsynth"
    bl_label = "Motionsynth"

    def draw(self, context):
        layout, settings = self.layout, context.scene.motionsynth
        obj = context.active_object
        action = obj.animation_data.action if obj and obj.type == "ARMATURE" and obj.animation_data else None
        layout.label(text=f"{obj.name}: {action.name}" if action else "Select an armature with an action",
                     icon="ARMATURE_DATA" if action else "ERROR")
        layout.prop(settings, "task")
        if settings.task in ("extend_forward", "extend_backward", "generate"):
            layout.prop(settings, "frames")
        layout.label(text=_hint(settings.task), icon="INFO")
        col = layout.column(align=True)
        col.prop(settings, "model")
        if settings.model == "PATH":
            col.prop(settings, "checkpoint", text="")
        col.prop(settings, "action_label")
        col.prop(settings, "style_label")
        col = layout.column(align=True)
        col.prop(settings, "samples")
        col.prop(settings, "seed")
        col.prop(settings, "temperature")
        layout.prop(settings, "output", expand=True)
        layout.operator(MOTIONSYNTH_OT_synthesize.bl_idname, icon="PLAY")


def _hint(task: str) -> str:
    return {"inbetween": "Fills between 2 selected keys",
            "extend_forward": "Adds frames after the last",
            "extend_backward": "Adds frames before the first",
            "limb_repair": "Selected bones, keys' span",
            "keyframes": "Keeps the selected keys only",
            "generate": "From the labels alone"}[task]


class MOTIONSYNTH_PT_dopesheet(MotionsynthPanelMixin, bpy.types.Panel):
    bl_idname = "MOTIONSYNTH_PT_dopesheet"
    bl_space_type = "DOPESHEET_EDITOR"


class MOTIONSYNTH_PT_nla(MotionsynthPanelMixin, bpy.types.Panel):
    bl_idname = "MOTIONSYNTH_PT_nla"
    bl_space_type = "NLA_EDITOR"


CLASSES = (MotionsynthPreferences, MotionsynthSettings, MOTIONSYNTH_OT_synthesize, MOTIONSYNTH_PT_dopesheet,
           MOTIONSYNTH_PT_nla)


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.motionsynth = PointerProperty(type=MotionsynthSettings)


def unregister() -> None:
    del bpy.types.Scene.motionsynth
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
