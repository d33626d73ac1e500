"""hapf: path planning on occupancy grids with artificial potential fields.

Convention (the one grid convention of hapf): arrays are row-major, cells are
addressed ``(row, col)``, and distances are in cells unless a name says metres.
The compiled core is the module :mod:`hapf_cpp`; everything it exports is
re-exported here next to the Python helpers (maps, plots, the command line).
"""

from __future__ import annotations

from hapf_cpp import (
    FieldParams,
    Fields,
    GridMap,
    PaperMap,
    compute_fields,
    distance_transform,
    paper_map,
)
from hapf_cpp import __version__ as __version__

__all__ = [
    "FieldParams",
    "Fields",
    "GridMap",
    "PaperMap",
    "compute_fields",
    "distance_transform",
    "paper_map",
]
