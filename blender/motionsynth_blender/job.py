"""Run the ``motionsynth`` command as a child process that the add-on polls, reads progress from and can cancel.

Pure Python (no ``bpy``): Blender's modal operator calls :meth:`Job.poll` from a timer, so Blender's interface stays
live while the model runs, and :meth:`Job.cancel` on Esc.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

COMMAND = "motionsynth"
# tqdm's bar over windows (only long requests print one): "synthesising:  50%|#####     | 2/4 [...]".
#: Popen arguments that start the command in a process group of its own.
_NEW_GROUP = ({"start_new_session": True} if os.name == "posix"
              else {"creationflags": getattr(subprocess, "CREATE_NEW_PROCESS_GROUP", 0)})
_BAR = re.compile(r"(\d+)/(\d+) \[")


class CommandError(RuntimeError):
    """The ``motionsynth`` command is missing, or it ran and failed; the message says which and why."""


def find_command(configured: str = "") -> str:
    """The ``motionsynth`` executable: ``configured`` (the add-on preference) when set, else the one on PATH."""
    if configured:
        path = Path(os.path.expanduser(configured))
        if not path.is_file() or not os.access(path, os.X_OK):
            raise CommandError(f"the motionsynth command set in the add-on preferences, {configured}, is not an "
                               "executable file (Edit > Preferences > Add-ons > Motionsynth: the path of "
                               "motionsynth, e.g. .venv/bin/motionsynth in a checkout)")
        return str(path)
    found = shutil.which(COMMAND)
    if found is None:
        raise CommandError("the motionsynth command is not on PATH (Blender's PATH is "
                           f"{os.environ.get('PATH', '')!r}); install motionsynth (pip install motionsynth) or set "
                           "its path in Edit > Preferences > Add-ons > Motionsynth")
    return found


class Job:
    """``argv`` running in the background, its output in ``log_dir/stdout.txt`` and ``stderr.txt`` (files, not
    pipes: a full pipe would stall the child while Blender waits on a timer)."""

    def __init__(self, argv: list[str], log_dir: str | Path):
        self.argv = list(argv)
        self.log_dir = Path(log_dir)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.started = time.monotonic()
        self.cancelled = False
        self._out = open(self.log_dir / "stdout.txt", "wb")
        self._err = open(self.log_dir / "stderr.txt", "wb")
        try:
            # Its own process group: a wrapper script's children are stopped with it (`cancel`)
            self.process = subprocess.Popen(self.argv, stdout=self._out, stderr=self._err, stdin=subprocess.DEVNULL,
                                            **_NEW_GROUP)
        except OSError as e:
            self._close()
            raise CommandError(f"could not start {self.argv[0]}: {e.strerror or e}") from None

    def poll(self) -> int | None:
        """The exit status once the command has ended, else None."""
        code = self.process.poll()
        if code is not None:
            self._close()
        return code

    def wait(self, timeout: float | None = None) -> int:
        """Block until the command ends (Blender's background mode and scripts, where no timer runs)."""
        try:
            code = self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.cancel()
            raise CommandError(f"{self.argv[0]} {self.argv[1]} did not finish within {timeout:g} s; stopped") from None
        self._close()
        return code

    def cancel(self) -> None:
        """Stop the command (Esc): terminate, and kill it if it has not gone within 5 s."""
        self.cancelled = True
        if self.process.poll() is None:
            self._signal(signal.SIGTERM)
            try:
                self.process.wait(2)
            except subprocess.TimeoutExpired:
                self._signal(signal.SIGKILL if hasattr(signal, "SIGKILL") else signal.SIGTERM)
                self.process.wait()
        self._close()

    def _signal(self, sig: int) -> None:
        """Send ``sig`` to the command's process group (POSIX), or to the command alone (Windows)."""
        if os.name == "posix":
            try:
                os.killpg(self.process.pid, sig)
            except ProcessLookupError:  # already gone
                pass
        elif sig == signal.SIGTERM:
            self.process.terminate()
        else:
            self.process.kill()

    @property
    def seconds(self) -> float:
        return time.monotonic() - self.started

    def progress(self) -> tuple[int, int] | None:
        """(windows done, windows in all) from the command's progress bar, when it has printed one."""
        found = _BAR.findall(self.stderr()[-400:])
        return (int(found[-1][0]), int(found[-1][1])) if found else None

    def stdout(self) -> str:
        return _read(self.log_dir / "stdout.txt")

    def stderr(self) -> str:
        return _read(self.log_dir / "stderr.txt")

    def failure(self, code: int) -> CommandError:
        """The error for exit status ``code``: the command's own last error lines, which name what it refused."""
        lines = [line for line in self.stderr().replace("\r", "\n").splitlines() if line.strip()]
        said = " | ".join(lines[-3:]) if lines else "(it printed nothing on stderr)"
        return CommandError(f"motionsynth {self.argv[1]} failed (exit status {code}): {said}")

    def _close(self) -> None:
        for f in (self._out, self._err):
            if not f.closed:
                f.close()


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return ""
