"""``python -m hapf``: the command line."""

from __future__ import annotations

import sys

from hapf.cli import main

sys.exit(main())
