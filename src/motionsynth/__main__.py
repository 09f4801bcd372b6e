from motionsynth.cli import main

raise SystemExit(main())
