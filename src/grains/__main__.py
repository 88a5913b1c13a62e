from grains.cli import main

raise SystemExit(main())
