"""The fuzz suite's hypothesis profiles and its tally.

Profiles (``HYPOTHESIS_PROFILE``, default ``ci``):

- ``ci``: derandomised (a fixed seed), some 2,300 generated cases in all, about a minute on one thread; this is
  what ``make test`` (and so CI) runs.
- ``long``: twenty times as many cases per test (some 43,000), random seeds; ``make fuzz`` runs it.

No example database is kept (hypothesis still caches its own constants in ``.hypothesis/``, which ignores
itself in git). Every case goes through
``fuzzlib.outcome``, which counts what happened; the totals are printed at the end of the run, and written as
JSON where ``FUZZ_REPORT`` names a file.
"""

from __future__ import annotations

import json
import os
import time

from hypothesis import HealthCheck, settings

import fuzzlib

_COMMON = dict(deadline=None, database=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much])
settings.register_profile("ci", derandomize=True, max_examples=fuzzlib.BASE_EXAMPLES, **_COMMON)
settings.register_profile("long", derandomize=False, max_examples=fuzzlib.BASE_EXAMPLES * fuzzlib.LONG_SCALE,
                          **_COMMON)
settings.load_profile(fuzzlib.PROFILE)

_seconds = {"total": 0.0}


def pytest_runtest_logreport(report) -> None:
    if report.when == "call" and "fuzz/" in report.nodeid.replace("\\", "/"):
        _seconds["total"] += report.duration


def pytest_terminal_summary(terminalreporter) -> None:
    tally = fuzzlib.TALLY
    if not tally:
        return
    totals = fuzzlib.totals()
    lines = [f"fuzz (profile {fuzzlib.PROFILE}): {totals['cases']} generated cases in {_seconds['total']:.1f} s of "
             f"fuzz tests: {totals['read']} read correctly, {totals['refused']} refused with the project's error; "
             f"{totals['uncaught']} uncaught exceptions, {totals['silent_accepts']} silent accepts, "
             f"{totals['valid_refused']} valid inputs refused"]
    for target in sorted(tally):
        t = tally[target]
        lines.append(f"  {target:<12} {t['cases']:>6} cases  ({t['read']} read, {t['refused']} refused"
                     + "".join(f", {t[k]} {k.replace('_', ' ')}" for k in ("uncaught", "silent_accepts",
                                                                          "valid_refused") if t[k]) + ")")
    terminalreporter.write_sep("-", "fuzz tally")
    for line in lines:
        terminalreporter.write_line(line)
    path = os.environ.get("FUZZ_REPORT")
    if path:
        with open(path, "w", encoding="utf-8") as f:
            json.dump({"profile": fuzzlib.PROFILE, "seconds": round(_seconds["total"], 1), "finished": time.time(),
                       **totals, "by_target": tally}, f, indent=1)
