"""Maps by name: the built-in maps (the paper's and a few more), the trap suite and the
catalogue that resolves a name or a file (:func:`resolve_map`). The file formats are
:mod:`hapf.io`; their loaders are re-exported here, where they have always been."""

from __future__ import annotations

from hapf.io.files import atomic_write
from hapf.io.map_files import UNKNOWN_CHOICES, load_costmap, load_map, load_scenarios, save_map
from hapf.maps.builtin import BUILTIN_NAMES, builtin_map
from hapf.maps.catalogue import resolve_map
from hapf.maps.traps import trap_map, trap_suite

__all__ = ["BUILTIN_NAMES", "UNKNOWN_CHOICES", "atomic_write", "builtin_map", "load_costmap",
           "load_map", "load_scenarios", "resolve_map", "save_map", "trap_map", "trap_suite"]
