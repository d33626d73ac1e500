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
