"""Type stub for hapf_cpp, the compiled core of hapf (cells are (row, col))."""

from __future__ import annotations

from typing import Any, ClassVar, Dict, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

Cell = Tuple[int, int]

class PlanStatus:
    REACHED: ClassVar[PlanStatus]
    NO_PATH: ClassVar[PlanStatus]
    START_BLOCKED: ClassVar[PlanStatus]
    GOAL_BLOCKED: ClassVar[PlanStatus]
    LOCAL_MINIMUM: ClassVar[PlanStatus]
    OSCILLATION: ClassVar[PlanStatus]
    COLLISION: ClassVar[PlanStatus]
    MAX_ITERATIONS: ClassVar[PlanStatus]
    EXPANSION_LIMIT: ClassVar[PlanStatus]
    TIME_LIMIT: ClassVar[PlanStatus]
    START_IN_INFLATION: ClassVar[PlanStatus]
    GOAL_IN_INFLATION: ClassVar[PlanStatus]
    __members__: ClassVar[Dict[str, PlanStatus]]
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class _PlanResult:
    """Stub only: the result core that every planner's result has."""

    @property
    def status(self) -> PlanStatus: ...
    @property
    def metrics(self) -> PathMetrics: ...
    @property
    def iterations(self) -> Optional[int]: ...
    @property
    def expansions(self) -> Optional[int]: ...
    @property
    def expanded(self) -> Optional[npt.NDArray[np.bool_]]: ...

class GridMap:
    def __init__(
        self,
        occupancy: npt.ArrayLike,
        *,
        resolution: float = 1.0,
        origin: Tuple[float, float] = (0.0, 0.0),
        unknown: Optional[npt.ArrayLike] = None,
    ) -> None: ...
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def shape(self) -> Tuple[int, int]: ...
    @property
    def occupancy(self) -> npt.NDArray[np.bool_]: ...
    @property
    def unknown(self) -> Optional[npt.NDArray[np.bool_]]: ...
    @property
    def resolution(self) -> float: ...
    @property
    def origin(self) -> Tuple[float, float]: ...
    def in_bounds(self, cell: Cell) -> bool: ...
    def is_free(self, cell: Cell) -> bool: ...
    def free_count(self) -> int: ...
    def cell_to_world(self, cell: Cell) -> Tuple[float, float]: ...
    def cells_to_world(self, cells: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def world_to_cells(self, points: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def world_to_cell(self, x: float, y: float) -> Cell: ...

def distance_transform(occupancy: npt.ArrayLike) -> npt.NDArray[np.float64]: ...

class FieldParams:
    attractive_gain: float
    repulsive_gain: float
    influence_distance: float
    distance_scale: float
    distance_offset: float
    def __init__(
        self,
        *,
        attractive_gain: float = 0.0025,
        repulsive_gain: float = 1000.0,
        influence_distance: float = 20.0,
        distance_scale: float = 1.0,
        distance_offset: float = 0.0,
    ) -> None: ...
    @staticmethod
    def paper_table1() -> FieldParams: ...
    @staticmethod
    def paper_table2() -> FieldParams: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...
    def rho(self, distance: float) -> float: ...

class Fields:
    @property
    def distance(self) -> npt.NDArray[np.float64]: ...
    @property
    def attractive(self) -> npt.NDArray[np.float64]: ...
    @property
    def repulsive(self) -> npt.NDArray[np.float64]: ...
    @property
    def total(self) -> npt.NDArray[np.float64]: ...
    @property
    def gradient_row(self) -> npt.NDArray[np.float64]: ...
    @property
    def gradient_col(self) -> npt.NDArray[np.float64]: ...
    @property
    def goal(self) -> Cell: ...
    @property
    def params(self) -> FieldParams: ...
    @property
    def shape(self) -> Tuple[int, int]: ...

def potential_field(
    distance: npt.ArrayLike,
    goal: Cell,
    params: Optional[FieldParams] = None,
    *,
    attractive: bool = True,
) -> npt.NDArray[np.float64]: ...
def compute_fields(
    occupancy: npt.ArrayLike, goal: Cell, params: Optional[FieldParams] = None
) -> Fields: ...

class PaperMap:
    @property
    def number(self) -> int: ...
    @property
    def grid(self) -> GridMap: ...
    @property
    def occupancy(self) -> npt.NDArray[np.bool_]: ...
    @property
    def start(self) -> Cell: ...
    @property
    def goal(self) -> Cell: ...

def paper_map(number: int) -> PaperMap: ...
# Private, for the tests only (not API).
def _occupancy_data_address(occupancy: npt.ArrayLike) -> int: ...

class PathMetrics:
    @property
    def length(self) -> float: ...
    @property
    def min_clearance(self) -> float: ...
    @property
    def mean_clearance(self) -> float: ...
    @property
    def smoothness(self) -> float: ...
    @property
    def potential_cost(self) -> float: ...
    @property
    def collision_free(self) -> bool: ...

def path_metrics(
    path: npt.ArrayLike, distance: npt.ArrayLike, potential: npt.ArrayLike
) -> PathMetrics: ...
def path_collision_free(path: npt.ArrayLike, distance: npt.ArrayLike) -> bool: ...

class ApfParams:
    step: float
    max_iterations: int
    goal_tolerance: float
    sampling: str
    gradient_tolerance: float
    oscillation_window: int
    oscillation_radius: float
    time_limit: float
    escape: str
    max_escapes: int
    escape_steps: int
    trap_radius: float
    seed: int
    wall_clearance: float
    subgoal_lookahead: float
    def __init__(
        self,
        *,
        step: float = 1.0,
        max_iterations: int = 1000,
        goal_tolerance: float = 2.0,
        sampling: str = "nearest",
        gradient_tolerance: float = 1e-9,
        oscillation_window: int = 20,
        oscillation_radius: float = 2.0,
        time_limit: float = 0.0,
        escape: str = "none",
        max_escapes: int = 20,
        escape_steps: int = 200,
        trap_radius: float = 5.0,
        seed: int = 0,
        wall_clearance: float = 3.0,
        subgoal_lookahead: float = 20.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class ApfResult(_PlanResult):
    @property
    def path(self) -> npt.NDArray[np.float64]: ...
    @property
    def stop_point(self) -> Tuple[float, float]: ...
    @property
    def escapes(self) -> int: ...
    @property
    def descent_steps(self) -> int: ...
    @property
    def escape_steps(self) -> int: ...
    @property
    def escape_points(self) -> npt.NDArray[np.float64]: ...

def plan_apf(
    fields: Fields, start: Cell, goal: Cell, params: Optional[ApfParams] = None
) -> ApfResult: ...

class AStarParams:
    cost_model: str
    potential_weight: float
    connectivity: int
    corner_cutting: bool
    heuristic_weight: float
    record_expanded: bool
    compute_metrics: bool
    max_expansions: int
    time_limit: float
    def __init__(
        self,
        *,
        cost_model: str = "length_weighted",
        potential_weight: float = 1.0,
        connectivity: int = 8,
        corner_cutting: bool = False,
        heuristic_weight: float = 1.0,
        record_expanded: bool = False,
        compute_metrics: bool = True,
        max_expansions: int = 0,
        time_limit: float = 0.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class AStarResult(_PlanResult):
    @property
    def path(self) -> npt.NDArray[np.int64]: ...
    @property
    def cost(self) -> float: ...
    @property
    def length(self) -> float: ...

class AStarPlanner:
    params: AStarParams
    def __init__(
        self,
        occupancy: npt.ArrayLike,
        potential: npt.ArrayLike,
        params: Optional[AStarParams] = None,
    ) -> None: ...
    def plan(self, start: Cell, goal: Cell, *, attractive_gain: float = 0.0) -> AStarResult: ...
    @property
    def shape(self) -> Tuple[int, int]: ...

def plan_astar(
    occupancy: npt.ArrayLike,
    potential: npt.ArrayLike,
    start: Cell,
    goal: Cell,
    params: Optional[AStarParams] = None,
    *,
    attractive_gain: float = 0.0,
) -> AStarResult: ...

class HybridResult(AStarResult):
    @property
    def distance(self) -> npt.NDArray[np.float64]: ...
    @property
    def potential_field(self) -> npt.NDArray[np.float64]: ...
    @property
    def field_params(self) -> FieldParams: ...
    @property
    def goal(self) -> Cell: ...
    @property
    def potential(self) -> str: ...

# The values plan_hybrid's potential= takes.
_HYBRID_POTENTIALS: Tuple[str, ...]

def plan_hybrid(
    occupancy: npt.ArrayLike,
    start: Cell,
    goal: Cell,
    field_params: Optional[FieldParams] = None,
    astar_params: Optional[AStarParams] = None,
    *,
    potential: str = "total",
) -> HybridResult: ...

def set_num_threads(threads: int) -> None: ...
def get_num_threads() -> int: ...
def set_contention_window(seconds: float) -> None: ...
def get_contention_window() -> float: ...
def clear_contention() -> None: ...
def set_memory_limit(bytes: int) -> None: ...
def get_memory_limit() -> int: ...
def kept_buffer_bytes() -> int: ...
def release_kept_buffers() -> None: ...
NAV2_LETHAL_COST: int
NAV2_INSCRIBED_COST: int

def nav2_inflation(
    distance: npt.ArrayLike,
    resolution: float,
    inscribed_radius: float,
    inflation_radius: float = 0.55,
    cost_scaling_factor: float = 10.0,
) -> npt.NDArray[np.uint8]: ...
def reachable(
    occupancy: npt.ArrayLike, start: Cell, *, connectivity: int = 8, corner_cutting: bool = False
) -> npt.NDArray[np.bool_]: ...

class NavfnParams:
    cost_model: str
    potential_weight: float
    connectivity: int
    corner_cutting: bool
    descent: str
    gradient_step: float
    max_expansions: int
    time_limit: float
    compute_metrics: bool
    def __init__(
        self,
        *,
        cost_model: str = 'length_weighted',
        potential_weight: float = 1.0,
        connectivity: int = 8,
        corner_cutting: bool = False,
        descent: str = 'neighbour',
        gradient_step: float = 0.5,
        max_expansions: int = 0,
        time_limit: float = 0.0,
        compute_metrics: bool = True,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class NavfnResult(_PlanResult):
    @property
    def path(self) -> npt.NDArray[np.float64]: ...
    @property
    def cost(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def cost_to_goal(self) -> Optional[npt.NDArray[np.float64]]: ...

def plan_navfn(
    occupancy: npt.ArrayLike,
    potential: npt.ArrayLike,
    start: Cell,
    goal: Cell,
    params: Optional[NavfnParams] = None,
) -> NavfnResult: ...

class SmoothParams:
    min_clearance: float
    spacing: float
    iterations: int
    smooth_weight: float
    data_weight: float
    def __init__(
        self,
        *,
        min_clearance: float = -1.0,
        spacing: float = 0.5,
        iterations: int = 100,
        smooth_weight: float = 0.3,
        data_weight: float = 0.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class SmoothResult:
    @property
    def path(self) -> npt.NDArray[np.float64]: ...
    @property
    def before(self) -> PathMetrics: ...
    @property
    def after(self) -> PathMetrics: ...
    @property
    def min_clearance(self) -> float: ...
    @property
    def shortcut_points(self) -> int: ...

def smooth_path(
    path: npt.ArrayLike,
    distance: npt.ArrayLike,
    *,
    potential: Optional[npt.ArrayLike] = None,
    params: Optional[SmoothParams] = None,
    min_clearance: Optional[float] = None,
    spacing: float = 0.5,
    iterations: int = 100,
    smooth_weight: float = 0.3,
    data_weight: float = 0.0,
) -> SmoothResult: ...

Box = Tuple[int, int, int, int]

class MapUpdate:
    @property
    def cells_flipped(self) -> int: ...
    @property
    def recomputed(self) -> Optional[Box]: ...
    @property
    def changed(self) -> Optional[Box]: ...
    @property
    def version(self) -> int: ...

class DynamicMap:
    def __init__(self, occupancy: npt.ArrayLike, *, distance_cap: float = ...) -> None: ...
    def set_occupied(self, cells: npt.ArrayLike) -> MapUpdate: ...
    def set_free(self, cells: npt.ArrayLike) -> MapUpdate: ...
    def update(
        self, *, occupied: Optional[npt.ArrayLike] = None, free: Optional[npt.ArrayLike] = None
    ) -> MapUpdate: ...
    @property
    def distance(self) -> npt.NDArray[np.float64]: ...
    @property
    def occupancy(self) -> npt.NDArray[np.bool_]: ...
    @property
    def distance_cap(self) -> float: ...
    @property
    def version(self) -> int: ...
    @property
    def shape(self) -> Tuple[int, int]: ...
    def changed_since(self, version: int) -> Optional[Box]: ...

class DynamicFields:
    def __init__(
        self,
        dynamic_map: DynamicMap,
        goal: Cell,
        params: Optional[FieldParams] = None,
        *,
        nav2: Optional[Dict[str, float]] = None,
    ) -> None: ...
    def update(self) -> Optional[Box]: ...
    @property
    def repulsive(self) -> npt.NDArray[np.float64]: ...
    @property
    def total(self) -> npt.NDArray[np.float64]: ...
    @property
    def nav2_costs(self) -> Optional[npt.NDArray[np.uint8]]: ...
    @property
    def goal(self) -> Cell: ...
    @property
    def params(self) -> FieldParams: ...

class ReplanResult(AStarResult):
    @property
    def repaired(self) -> bool: ...
    @property
    def updated_cells(self) -> int: ...

class Replanner:
    def __init__(
        self,
        dynamic_map: DynamicMap,
        goal: Cell,
        *,
        field_params: Optional[FieldParams] = None,
        astar_params: Optional[AStarParams] = None,
        potential: str = "total",
        search: str = "lpa_star",
    ) -> None: ...
    def plan(self, start: Cell) -> ReplanResult: ...
    @property
    def cost_to_goal(self) -> npt.NDArray[np.float64]: ...
    @property
    def search(self) -> str: ...
    @property
    def goal(self) -> Cell: ...

class DiffDriveLimits:
    max_speed: float
    min_speed: float
    max_angular_speed: float
    max_accel: float
    max_decel: float
    max_angular_accel: float
    def __init__(
        self,
        *,
        max_speed: float = 0.22,
        min_speed: float = 0.0,
        max_angular_speed: float = 2.84,
        max_accel: float = 2.5,
        max_decel: float = 2.5,
        max_angular_accel: float = 3.2,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class LidarParams:
    beams: int
    fov: float
    range_min: float
    range_max: float
    noise_std: float
    seed: int
    def __init__(
        self,
        *,
        beams: int = 720,
        fov: float = 4.71238898038469,
        range_min: float = 0.1,
        range_max: float = 30.0,
        noise_std: float = 0.0,
        seed: int = 0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class ObstacleLayerParams:
    obstacle_max_range: float
    raytrace_max_range: float
    def __init__(
        self,
        *,
        obstacle_max_range: float = 2.5,
        raytrace_max_range: float = 3.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

Pose = Tuple[float, float, float]

def clip_to_window(
    state: npt.ArrayLike, command: npt.ArrayLike, dt: float, limits: DiffDriveLimits
) -> Tuple[float, float]: ...
def integrate_arc(pose: npt.ArrayLike, velocity: npt.ArrayLike, t: float) -> Pose: ...
def step_diff_drive(
    state: npt.ArrayLike, command: npt.ArrayLike, dt: float, limits: DiffDriveLimits
) -> Tuple[float, float, float, float, float]: ...
def wrap_angle(angle: float) -> float: ...

class Footprint:
    @staticmethod
    def disc(radius: float) -> Footprint: ...
    @staticmethod
    def polygon(vertices: npt.ArrayLike) -> Footprint: ...
    @property
    def is_disc(self) -> bool: ...
    @property
    def radius(self) -> float: ...
    @property
    def inscribed_radius(self) -> float: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    def placed(self, pose: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def clearance_to_disc(self, pose: npt.ArrayLike, disc: npt.ArrayLike) -> float: ...
    def clearance_to_box(self, pose: npt.ArrayLike, box: npt.ArrayLike) -> float: ...

def lidar_scan(
    occupancy: npt.ArrayLike,
    pose: npt.ArrayLike,
    *,
    resolution: float = 1.0,
    origin: Tuple[float, float] = (0.0, 0.0),
    beams: int = 720,
    fov: float = 4.71238898038469,
    range_min: float = 0.1,
    range_max: float = 30.0,
    discs: Optional[npt.ArrayLike] = None,
    boxes: Optional[npt.ArrayLike] = None,
    noise_std: float = 0.0,
    seed: int = 0,
) -> npt.NDArray[np.float64]: ...

class ObstacleLayer:
    def __init__(
        self,
        static_occupancy: npt.ArrayLike,
        *,
        resolution: float = 1.0,
        origin: Tuple[float, float] = (0.0, 0.0),
        params: ObstacleLayerParams = ...,
    ) -> None: ...
    def update(
        self, map: DynamicMap, sensor: npt.ArrayLike, ranges: npt.ArrayLike, lidar: LidarParams
    ) -> MapUpdate: ...
    def clear_beyond(
        self, map: DynamicMap, point: npt.ArrayLike, reset_distance: float
    ) -> MapUpdate: ...
    @property
    def marks(self) -> npt.NDArray[np.bool_]: ...
    def young_marks(self, updates: int) -> npt.NDArray[np.bool_]: ...
    @property
    def updates(self) -> int: ...
    @property
    def params(self) -> ObstacleLayerParams: ...

class Scene:
    def __init__(self, map: GridMap) -> None: ...
    def set_shapes(
        self, discs: Optional[npt.ArrayLike] = None, boxes: Optional[npt.ArrayLike] = None
    ) -> None: ...
    @property
    def discs(self) -> npt.NDArray[np.float64]: ...
    @property
    def boxes(self) -> npt.NDArray[np.float64]: ...
    def clearance(self, footprint: Footprint, pose: npt.ArrayLike, *, reach: float = 1.0) -> float: ...
    def swept_clearance(
        self,
        footprint: Footprint,
        pose: npt.ArrayLike,
        velocity: npt.ArrayLike,
        dt: float,
        *,
        reach: float,
        max_step: float,
    ) -> float: ...
    def shapes_swept_clearance(
        self,
        footprint: Footprint,
        pose: npt.ArrayLike,
        discs_before: npt.ArrayLike,
        boxes_before: npt.ArrayLike,
        *,
        reach: float,
        max_step: float,
    ) -> float: ...
    def joint_swept_clearance(
        self,
        footprint: Footprint,
        pose: npt.ArrayLike,
        velocity: npt.ArrayLike,
        dt: float,
        discs_before: npt.ArrayLike,
        boxes_before: npt.ArrayLike,
        *,
        reach: float,
        max_step: float,
    ) -> float: ...
    def scan(self, sensor: npt.ArrayLike, params: LidarParams) -> npt.NDArray[np.float64]: ...
    def scan_hits(
        self, sensor: npt.ArrayLike, params: LidarParams
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]: ...
    def set_shapes_from(self, motion: ObstacleMotion) -> None: ...

class ObstacleMotion:
    def __init__(
        self, grid: GridMap, static_distance: npt.ArrayLike, obstacles: list[Dict[str, Any]]
    ) -> None: ...
    def step(self, dt: float, turns: npt.ArrayLike) -> None: ...
    @property
    def random_walks(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def present(self) -> npt.NDArray[np.bool_]: ...
    def set_scripted(self, index: int, x: float, y: float, vx: float, vy: float, present: bool) -> None: ...
    @property
    def positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocities(self) -> npt.NDArray[np.float64]: ...
    @property
    def legs(self) -> list[int]: ...

def configuration_space(distance: npt.ArrayLike, threshold: float) -> npt.NDArray[np.bool_]: ...
def follow_configuration_space(
    distance: npt.ArrayLike, threshold: float, box: Tuple[int, int, int, int], cspace: npt.NDArray[np.bool_]
) -> Tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]: ...
def guard_command(
    grid: GridMap,
    distance: npt.ArrayLike,
    threshold: float,
    state: npt.ArrayLike,
    command: npt.ArrayLike,
    dt: float,
    limits: DiffDriveLimits,
    *,
    layer: Optional[ObstacleLayer] = None,
    mark_age: int = 10,
    radius: float = 0.0,
    mark_speed: float = 0.0,
    movers: Optional[npt.ArrayLike] = None,
) -> Tuple[float, float, npt.NDArray[np.float64]]: ...
class TrackerParams:
    cluster_gap: float
    max_width: float
    min_radius: float
    gate: float
    max_missed: int
    min_hits: int
    window: int
    def __init__(
        self,
        *,
        cluster_gap: float = 0.25,
        max_width: float = 1.0,
        min_radius: float = 0.1,
        gate: float = 0.6,
        max_missed: int = 8,
        min_hits: int = 3,
        window: int = 6,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class EvasionParams:
    horizon: float
    safe_gap: float
    patience: float
    spread: float
    min_mover_speed: float
    speeds: int
    headings: int
    heading_gain: float
    def __init__(
        self,
        *,
        horizon: float = 2.0,
        safe_gap: float = 0.4,
        patience: float = 0.0,
        spread: float = 0.2,
        min_mover_speed: float = 0.2,
        speeds: int = 5,
        headings: int = 16,
        heading_gain: float = 4.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

def scan_clusters(
    sensor: npt.ArrayLike, ranges: npt.ArrayLike, lidar: LidarParams, *,
    params: TrackerParams = ..., background: Optional[GridMap] = None,
) -> npt.NDArray[np.float64]: ...

class PeopleTracker:
    def __init__(
        self, *, params: TrackerParams = ..., background: Optional[GridMap] = None
    ) -> None: ...
    def update(
        self, sensor: npt.ArrayLike, ranges: npt.ArrayLike, lidar: LidarParams, t: float
    ) -> None: ...
    def tracks(self) -> npt.NDArray[np.float64]: ...
    @property
    def updates(self) -> int: ...
    @property
    def params(self) -> TrackerParams: ...

def mover_gap(
    points: npt.ArrayLike, dt: float, radius: float, movers: npt.ArrayLike, *,
    patience: float = 0.0, spread: float = 0.0,
) -> float: ...
def evade_movers(
    grid: GridMap,
    distance: npt.ArrayLike,
    threshold: float,
    state: npt.ArrayLike,
    command: npt.ArrayLike,
    dt: float,
    limits: DiffDriveLimits,
    *,
    radius: float,
    movers: npt.ArrayLike,
    params: EvasionParams = ...,
    preferred: Optional[float] = None,
) -> Tuple[float, float, npt.NDArray[np.float64], float, Optional[float]]: ...
def summed_repulsion(
    grid: GridMap,
    occupancy: npt.ArrayLike,
    position: npt.ArrayLike,
    radius: float,
    influence: float,
    cap: float,
) -> Tuple[float, float]: ...

def disc_cells(
    center: npt.ArrayLike, radius: float, shape: Tuple[int, int], *, inclusive: bool
) -> npt.NDArray[np.int64]: ...
def fill_disc(
    occupancy: npt.NDArray[Any], center: npt.ArrayLike, radius: float, *, inclusive: bool
) -> None: ...
class LocalCostmapParams:
    inflation_radius: float
    cost_scaling_factor: float
    collision_margin: float
    def __init__(
        self,
        *,
        inflation_radius: float = 0.55,
        cost_scaling_factor: float = 3.0,
        collision_margin: float = 1.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class DwaParams:
    vx_samples: int
    vtheta_samples: int
    min_vel_x: float
    sim_time: float
    time_granularity: float
    forward_point_distance: float
    prune_distance: float
    base_obstacle_scale: float
    path_dist_scale: float
    path_align_scale: float
    goal_dist_scale: float
    goal_align_scale: float
    oscillation_scale: float
    oscillation_reset_dist: float
    oscillation_reset_angle: float
    def __init__(
        self,
        *,
        vx_samples: int = 20,
        vtheta_samples: int = 20,
        min_vel_x: float = 0.0,
        sim_time: float = 1.7,
        time_granularity: float = 0.1,
        forward_point_distance: float = 0.1,
        prune_distance: float = 2.0,
        base_obstacle_scale: float = 0.02,
        path_dist_scale: float = 32.0,
        path_align_scale: float = 32.0,
        goal_dist_scale: float = 24.0,
        goal_align_scale: float = 24.0,
        oscillation_scale: float = 1.0,
        oscillation_reset_dist: float = 0.05,
        oscillation_reset_angle: float = 0.2,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class MppiParams:
    batch_size: int
    time_steps: int
    model_dt: float
    iteration_count: int
    temperature: float
    gamma: float
    vx_std: float
    wz_std: float
    seed: int
    prune_distance: float
    constraint_weight: float
    cost_weight: float
    cost_critical_cost: float
    cost_collision_cost: float
    cost_near_goal_distance: float
    cost_trajectory_point_step: int
    goal_weight: float
    goal_threshold_to_consider: float
    goal_angle_weight: float
    goal_angle_threshold_to_consider: float
    path_align_weight: float
    path_align_threshold_to_consider: float
    path_align_offset_from_furthest: int
    path_align_trajectory_point_step: int
    path_align_max_path_occupancy_ratio: float
    path_follow_weight: float
    path_follow_offset_from_furthest: int
    path_follow_threshold_to_consider: float
    path_angle_weight: float
    path_angle_offset_from_furthest: int
    path_angle_threshold_to_consider: float
    path_angle_max_angle_to_furthest: float
    prefer_forward_weight: float
    prefer_forward_threshold_to_consider: float
    def __init__(
        self,
        *,
        batch_size: int = 2000,
        time_steps: int = 56,
        model_dt: float = 0.05,
        iteration_count: int = 1,
        temperature: float = 0.3,
        gamma: float = 0.015,
        vx_std: float = 0.2,
        wz_std: float = 0.4,
        seed: int = 0,
        prune_distance: float = 1.7,
        constraint_weight: float = 4.0,
        cost_weight: float = 3.81,
        cost_critical_cost: float = 300.0,
        cost_collision_cost: float = 1000000.0,
        cost_near_goal_distance: float = 0.5,
        cost_trajectory_point_step: int = 2,
        goal_weight: float = 5.0,
        goal_threshold_to_consider: float = 1.4,
        goal_angle_weight: float = 3.0,
        goal_angle_threshold_to_consider: float = 0.5,
        path_align_weight: float = 14.0,
        path_align_threshold_to_consider: float = 0.5,
        path_align_offset_from_furthest: int = 20,
        path_align_trajectory_point_step: int = 4,
        path_align_max_path_occupancy_ratio: float = 0.07,
        path_follow_weight: float = 5.0,
        path_follow_offset_from_furthest: int = 5,
        path_follow_threshold_to_consider: float = 1.4,
        path_angle_weight: float = 2.0,
        path_angle_offset_from_furthest: int = 4,
        path_angle_threshold_to_consider: float = 0.5,
        path_angle_max_angle_to_furthest: float = 1.0,
        prefer_forward_weight: float = 5.0,
        prefer_forward_threshold_to_consider: float = 0.5,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class RppParams:
    desired_linear_vel: float
    lookahead_dist: float
    min_lookahead_dist: float
    max_lookahead_dist: float
    lookahead_time: float
    use_velocity_scaled_lookahead_dist: bool
    min_approach_linear_velocity: float
    approach_velocity_scaling_dist: float
    use_regulated_linear_velocity_scaling: bool
    regulated_linear_scaling_min_radius: float
    regulated_linear_scaling_min_speed: float
    use_cost_regulated_linear_velocity_scaling: bool
    cost_scaling_dist: float
    cost_scaling_gain: float
    use_rotate_to_heading: bool
    rotate_to_heading_min_angle: float
    rotate_to_heading_angular_vel: float
    use_collision_detection: bool
    max_allowed_time_to_collision_up_to_carrot: float
    def __init__(
        self,
        *,
        desired_linear_vel: float = 0.5,
        lookahead_dist: float = 0.6,
        min_lookahead_dist: float = 0.3,
        max_lookahead_dist: float = 0.9,
        lookahead_time: float = 1.5,
        use_velocity_scaled_lookahead_dist: bool = False,
        min_approach_linear_velocity: float = 0.05,
        approach_velocity_scaling_dist: float = 0.6,
        use_regulated_linear_velocity_scaling: bool = True,
        regulated_linear_scaling_min_radius: float = 0.9,
        regulated_linear_scaling_min_speed: float = 0.25,
        use_cost_regulated_linear_velocity_scaling: bool = True,
        cost_scaling_dist: float = 0.3,
        cost_scaling_gain: float = 1.0,
        use_rotate_to_heading: bool = True,
        rotate_to_heading_min_angle: float = 0.785,
        rotate_to_heading_angular_vel: float = 1.8,
        use_collision_detection: bool = True,
        max_allowed_time_to_collision_up_to_carrot: float = 1.0,
    ) -> None: ...
    _parameters: ClassVar[Tuple[Tuple[Any, ...], ...]]
    def validate(self) -> None: ...
    def __eq__(self, other: object) -> bool: ...

class LocalPlan:
    @property
    def status(self) -> PlanStatus: ...
    @property
    def command(self) -> Tuple[float, float]: ...
    @property
    def trajectory(self) -> npt.NDArray[np.float64]: ...
    @property
    def score(self) -> float: ...
    @property
    def candidates(self) -> int: ...

def local_collision(
    grid: GridMap,
    distance: npt.ArrayLike,
    footprint: Footprint,
    pose: npt.ArrayLike,
    *,
    costmap: LocalCostmapParams = ...,
) -> bool: ...
def dynamic_window(
    state: npt.ArrayLike, dt: float, limits: DiffDriveLimits
) -> Tuple[float, float, float, float]: ...

class Dwa:
    def __init__(self, params: DwaParams = ...) -> None: ...
    @property
    def params(self) -> DwaParams: ...
    def compute(
        self,
        grid: GridMap,
        distance: npt.ArrayLike,
        footprint: Footprint,
        state: npt.ArrayLike,
        path: npt.ArrayLike,
        goal: npt.ArrayLike,
        dt: float,
        limits: DiffDriveLimits,
        *,
        costmap: LocalCostmapParams = ...,
    ) -> LocalPlan: ...
    def reset(self) -> None: ...

class Mppi:
    def __init__(self, params: MppiParams = ...) -> None: ...
    @property
    def params(self) -> MppiParams: ...
    def compute(
        self,
        grid: GridMap,
        distance: npt.ArrayLike,
        footprint: Footprint,
        state: npt.ArrayLike,
        path: npt.ArrayLike,
        goal: npt.ArrayLike,
        dt: float,
        limits: DiffDriveLimits,
        *,
        costmap: LocalCostmapParams = ...,
    ) -> LocalPlan: ...
    @property
    def control_sequence(self) -> npt.NDArray[np.float64]: ...
    def reset(self) -> None: ...

def rpp_compute(
    params: RppParams,
    grid: GridMap,
    distance: npt.ArrayLike,
    footprint: Footprint,
    state: npt.ArrayLike,
    path: npt.ArrayLike,
    goal: npt.ArrayLike,
    dt: float,
    limits: DiffDriveLimits,
    *,
    costmap: LocalCostmapParams = ...,
) -> LocalPlan: ...
def regulated_linear_velocity(
    params: RppParams, curvature: float, obstacle_distance: float, remaining: float
) -> float: ...
