"""A sweep runner whose tasks wait at a gate, for the resume test (importable by the
sweep's worker processes)."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

#: Tasks below this number run at once; the others wait until the gate file exists.
OPEN = 5


def gated_row(task: int) -> dict[str, Any]:
    """The row of task ``task``: its number and the process that ran it. A task at or
    above OPEN waits (up to a minute) for the file named by $HAPF_TEST_GATE."""
    if task >= OPEN:
        gate = Path(os.environ["HAPF_TEST_GATE"])
        deadline = time.monotonic() + 60.0
        while not gate.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
    return {"task": task, "pid": os.getpid()}
