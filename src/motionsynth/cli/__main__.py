"""``python -m motionsynth.cli``, the same as ``python -m motionsynth`` and the ``motionsynth`` script."""

from motionsynth.cli import main

raise SystemExit(main())
