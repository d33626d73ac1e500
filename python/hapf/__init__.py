"""hapf: path planning on occupancy grids with artificial potential fields.

Convention (the one grid convention of hapf): arrays are row-major, cells are
addressed ``(row, col)``, and distances are in cells unless a name says metres.
The compiled core is the module :mod:`hapf_cpp`; everything it exports is
re-exported here next to the Python helpers (maps, plots, the command line).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

from hapf.io.worlds import WorldMap, WorldShapes, load_world
from hapf.maps import load_map, load_scenarios, save_map
from hapf.planning import Plan, plan
from hapf_cpp import (
    NAV2_INSCRIBED_COST,
    NAV2_LETHAL_COST,
    ApfParams,
    ApfResult,
    AStarParams,
    AStarPlanner,
    AStarResult,
    DiffDriveLimits,
    Dwa,
    DwaParams,
    DynamicFields,
    DynamicMap,
    FieldParams,
    Fields,
    Footprint,
    GridMap,
    HybridResult,
    LidarParams,
    LocalCostmapParams,
    LocalPlan,
    MapUpdate,
    Mppi,
    MppiParams,
    NavfnParams,
    NavfnResult,
    ObstacleLayer,
    ObstacleLayerParams,
    ObstacleMotion,
    PaperMap,
    PathMetrics,
    PlanStatus,
    Replanner,
    ReplanResult,
    RppParams,
    Scene,
    SmoothParams,
    SmoothResult,
    clip_to_window,
    compute_fields,
    configuration_space,
    disc_cells,
    distance_transform,
    dynamic_window,
    fill_disc,
    follow_configuration_space,
    get_memory_limit,
    get_num_threads,
    guard_command,
    integrate_arc,
    kept_buffer_bytes,
    lidar_scan,
    local_collision,
    nav2_inflation,
    paper_map,
    path_collision_free,
    path_metrics,
    plan_apf,
    plan_astar,
    plan_hybrid,
    plan_navfn,
    potential_field,
    reachable,
    regulated_linear_velocity,
    release_kept_buffers,
    rpp_compute,
    set_memory_limit,
    set_num_threads,
    smooth_path,
    step_diff_drive,
    summed_repulsion,
    wrap_angle,
)
from hapf_cpp import __version__ as __version__

#: The names the statuses had before one PlanStatus served every planner: the same enum.
AStarStatus = ApfStatus = PlanStatus

__all__ = [
    "NAV2_INSCRIBED_COST",
    "NAV2_LETHAL_COST",
    "AStarParams",
    "AStarPlanner",
    "AStarResult",
    "AStarStatus",
    "ApfParams",
    "ApfResult",
    "ApfStatus",
    "DiffDriveLimits",
    "Dwa",
    "DwaParams",
    "DynamicFields",
    "DynamicMap",
    "FieldParams",
    "Fields",
    "Footprint",
    "GridMap",
    "HybridResult",
    "LidarParams",
    "LocalCostmapParams",
    "LocalPlan",
    "MapUpdate",
    "Mppi",
    "MppiParams",
    "NavfnParams",
    "NavfnResult",
    "ObstacleLayer",
    "ObstacleLayerParams",
    "ObstacleMotion",
    "PaperMap",
    "PathMetrics",
    "Plan",
    "PlanStatus",
    "ReplanResult",
    "Replanner",
    "RppParams",
    "Scene",
    "SmoothParams",
    "SmoothResult",
    "WorldMap",
    "WorldShapes",
    "clip_to_window",
    "compute_fields",
    "configuration_space",
    "disc_cells",
    "distance_transform",
    "dynamic_window",
    "fill_disc",
    "follow_configuration_space",
    "get_memory_limit",
    "get_num_threads",
    "guard_command",
    "integrate_arc",
    "kept_buffer_bytes",
    "lidar_scan",
    "load_map",
    "load_scenarios",
    "load_world",
    "local_collision",
    "nav2_inflation",
    "paper_map",
    "path_collision_free",
    "path_metrics",
    "plan",
    "plan_apf",
    "plan_astar",
    "plan_hybrid",
    "plan_navfn",
    "potential_field",
    "reachable",
    "regulated_linear_velocity",
    "release_kept_buffers",
    "rpp_compute",
    "save_map",
    "set_memory_limit",
    "set_num_threads",
    "smooth_path",
    "step_diff_drive",
    "summed_repulsion",
    "wrap_angle",
]


#: The modules that moved into subpackages, by their old path: ``import hapf.runs`` (and
#: ``from hapf import runs``) still gives the module, now ``hapf.experiments.runs``.
MOVED_MODULES = {
    "hapf.files": "hapf.io.files",
    "hapf.movingai": "hapf.io.movingai",
    "hapf.ros_maps": "hapf.io.ros_maps",
    "hapf.worlds": "hapf.io.worlds",
    "hapf.crowds": "hapf.io.crowds",
    "hapf.builtin_maps": "hapf.maps.builtin",
    "hapf.trap_maps": "hapf.maps.traps",
    "hapf.obstacles": "hapf.sim.obstacles",
    "hapf.runs": "hapf.experiments.runs",
    "hapf.reproduction": "hapf.experiments.reproduction",
    "hapf.sweeps": "hapf.experiments.sweeps",
    "hapf.study": "hapf.experiments.study",
    "hapf.tables": "hapf.experiments.tables",
    "hapf.movingai_check": "hapf.experiments.movingai_check",
    "hapf.barn": "hapf.experiments.barn",
    "hapf.crowd_benchmark": "hapf.experiments.crowd_benchmark",
}


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Imports a moved module under its old name as the very module of its new one."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname in MOVED_MODULES:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        module = importlib.import_module(MOVED_MODULES[spec.name])
        sys.modules[spec.name] = module
        return module

    def exec_module(self, module):
        pass  # already executed under its new name


if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
    sys.meta_path.insert(0, _MovedModuleFinder())


def __getattr__(name: str):
    """``hapf.runs`` and the other moved modules as attributes, imported when first read."""
    moved = MOVED_MODULES.get(f"hapf.{name}")
    if moved is None:
        raise AttributeError(f"module 'hapf' has no attribute {name!r}")
    return importlib.import_module(moved)

