"""Figures: occupancy maps and potential fields as the paper draws them.

matplotlib is imported inside each function, so ``import hapf`` works without it.
Axes follow the grid convention: x is the column, y the row, row 0 at the top.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

import hapf_cpp

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

Cell = Sequence[int]

#: The paper's captions for the field figures of map 1 (Figs. 1-3).
FIELD_CAPTIONS = {
    "repulsive": "Fig. 1: Repulsive Potential Field - Map 1",
    "attractive": "Fig. 2: Attractive Potential Field - Map 1",
    "total": "Fig. 3: Total Potential Field - Map 1",
}


def _finite_for_display(field: np.ndarray) -> np.ndarray:
    """The field with +inf (obstacles at rho = 0) clipped to its largest finite value."""
    finite = np.isfinite(field)
    if finite.all():
        return field
    top = field[finite].max() if finite.any() else 0.0
    return np.where(finite, field, top)


def plot_map(
    occupancy: np.ndarray,
    start: Cell | None = None,
    goal: Cell | None = None,
    *,
    ax: Axes | None = None,
    title: str | None = None,
) -> Axes:
    """Draw an occupancy grid (obstacles dark) with optional start and goal markers."""
    import matplotlib.pyplot as plt

    occupancy = np.asarray(occupancy)
    if occupancy.ndim != 2:
        raise ValueError(f"occupancy must be a 2-D array, got shape {occupancy.shape}")
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.8))
    ax.imshow(occupancy.astype(bool), cmap="gray_r", origin="upper", interpolation="nearest")
    if start is not None:
        ax.plot(start[1], start[0], "o", color="tab:green", markersize=9, label="start")
    if goal is not None:
        ax.plot(goal[1], goal[0], "*", color="tab:red", markersize=14, label="goal")
    if start is not None or goal is not None:
        ax.legend(loc="upper right")
    ax.set_xlabel("col")
    ax.set_ylabel("row")
    if title:
        ax.set_title(title)
    return ax


def grid_extent(grid: hapf_cpp.GridMap) -> tuple[float, float, float, float]:
    """(left, right, bottom, top) of a grid in metres, for imshow's extent."""
    ox, oy = grid.origin
    return (ox, ox + grid.cols * grid.resolution, oy, oy + grid.rows * grid.resolution)


def plot_grid(
    grid: hapf_cpp.GridMap,
    start: Cell | None = None,
    goal: Cell | None = None,
    *,
    ax: Axes | None = None,
    crop: bool = True,
    title: str | None = None,
) -> Axes:
    """Draw a map in metres (the ROS map frame): free white, obstacles black, unknown grey.

    With ``crop`` (the default) the view is the known area, with a margin of 5 cells.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.8))
    shade = np.where(np.asarray(grid.occupancy), 0.0, 1.0)
    unknown = grid.unknown
    if unknown is not None:
        shade[np.asarray(unknown)] = 0.62
    # Row 0 is the top row: imshow's "upper" origin with the map's extent puts it at the top.
    ax.imshow(shade, cmap="gray", vmin=0.0, vmax=1.0, origin="upper", extent=grid_extent(grid),
              interpolation="nearest")
    if crop and unknown is not None and not np.asarray(unknown).all():
        rows, cols = np.nonzero(~np.asarray(unknown))
        r0, r1 = max(rows.min() - 5, 0), min(rows.max() + 5, grid.rows - 1)
        c0, c1 = max(cols.min() - 5, 0), min(cols.max() + 5, grid.cols - 1)
        corners = grid.cells_to_world(np.array([[r1 + 0.5, c0 - 0.5], [r0 - 0.5, c1 + 0.5]]))
        ax.set_xlim(corners[0, 0], corners[1, 0])
        ax.set_ylim(corners[0, 1], corners[1, 1])
    for cell, style, name in ((start, dict(marker="o", color="tab:green", markersize=9), "start"),
                              (goal, dict(marker="*", color="tab:red", markersize=14), "goal")):
        if cell is not None:
            x, y = grid.cell_to_world(tuple(cell))
            ax.plot(x, y, linestyle="none", label=name, **style)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    if title:
        ax.set_title(title)
    return ax


def plot_path_xy(
    path_xy: np.ndarray, *, ax: Axes, color: str = "tab:blue", label: str | None = None
) -> Axes:
    """Draw an (N, 2) path of world (x, y) points in metres over a :func:`plot_grid` map."""
    path_xy = np.asarray(path_xy, dtype=float)
    if path_xy.ndim != 2 or path_xy.shape[1] != 2:
        raise ValueError(f"path_xy must have shape (N, 2), got {path_xy.shape}")
    ax.plot(path_xy[:, 0], path_xy[:, 1], "-", color=color, linewidth=2, label=label)
    return ax


def legend_outside(ax: Axes) -> None:
    """The legend to the right of the drawing, where it covers nothing."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)


def plot_field_surface(
    field: np.ndarray,
    *,
    ax: Any = None,
    title: str | None = None,
    stride: int | None = None,
    cmap: str = "viridis",
) -> Any:
    """Draw a field as a 3-D surface (the paper's mesh plots); +inf is clipped for display."""
    import matplotlib.pyplot as plt

    field = np.asarray(field, dtype=float)
    if field.ndim != 2 or field.size == 0:
        raise ValueError(f"field must be a non-empty 2-D array, got shape {field.shape}")
    if stride is None:
        # About 100 samples along the longer side keeps the mesh readable and fast.
        stride = max(1, max(field.shape) // 100)
    if stride < 1:
        raise ValueError(f"stride must be >= 1, got {stride}")
    if ax is None:
        fig = plt.figure(figsize=(8, 6))
        ax = fig.add_subplot(projection="3d")
    z = _finite_for_display(field)[::stride, ::stride]
    rows = np.arange(0, field.shape[0], stride)
    cols = np.arange(0, field.shape[1], stride)
    x, y = np.meshgrid(cols, rows)
    ax.plot_surface(x, y, z, cmap=cmap, linewidth=0, antialiased=False, rstride=1, cstride=1)
    ax.set_xlabel("col")
    ax.set_ylabel("row")
    ax.set_zlabel("U")
    # Row 0 at the back, as in the map view where row 0 is at the top.
    ax.invert_yaxis()
    if title:
        ax.set_title(title)
    return ax


def save_figure(fig: Figure, path: str | Path, *, dpi: int = 110) -> Path:
    """Write a figure as PNG (atomically: a reader never sees half a file) and close it."""
    import io

    import matplotlib.pyplot as plt

    from hapf.io.files import atomic_write

    path = Path(path)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    atomic_write(path, lambda f: f.write(buffer.getvalue()))
    return path


def paper_field_figures(
    out_dir: str | Path,
    *,
    number: int = 1,
    params: hapf_cpp.FieldParams | None = None,
) -> list[Path]:
    """Write a paper map and its repulsive, attractive and total fields (Figs. 1-3) as PNG.

    ``params`` defaults to the paper's Table 1, the APF parameters the figures were drawn with.
    """
    import matplotlib.pyplot as plt

    paper = hapf_cpp.paper_map(number)
    fields = hapf_cpp.compute_fields(
        paper.occupancy, paper.goal, params or hapf_cpp.FieldParams.paper_table1()
    )
    out_dir = Path(out_dir)
    written = []
    fig, ax = plt.subplots(figsize=(7, 4.8))
    plot_map(paper.occupancy, paper.start, paper.goal, ax=ax, title=f"Map {number}")
    written.append(save_figure(fig, out_dir / f"map{number}.png"))
    for index, name in enumerate(("repulsive", "attractive", "total"), start=1):
        fig = plt.figure(figsize=(8, 6))
        ax = fig.add_subplot(projection="3d")
        caption = FIELD_CAPTIONS[name].replace("Map 1", f"Map {number}")
        plot_field_surface(getattr(fields, name), ax=ax, title=caption)
        written.append(save_figure(fig, out_dir / f"fig{index}_{name}_map{number}.png"))
    return written


def outcome_caption(caption: str, status: str) -> str:
    """The paper's caption with the outcome as it happened: Successful, or why not."""
    if status == "REACHED":
        return f"{caption}: Successful"
    if status in ("LOCAL_MINIMUM", "OSCILLATION"):
        return f"{caption}: Stuck in Local Minima ({status})"
    return f"{caption}: Failed ({status})"


def plot_path(
    path: np.ndarray, *, ax: Axes, color: str = "tab:blue", label: str | None = None
) -> Axes:
    """Draw an (N, 2) path of (row, col) points over a map drawn by :func:`plot_map`."""
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[1] != 2:
        raise ValueError(f"path must have shape (N, 2), got {path.shape}")
    # plot_map's axes are x = col and y = row: the path's columns swapped.
    return plot_path_xy(path[:, ::-1], ax=ax, color=color, label=label)


def trajectory_figure(
    paper: hapf_cpp.PaperMap,
    outcome: Any,
    path: str | Path,
    *,
    caption: str,
    method_text: str,
    show_expanded: bool = False,
) -> Path:
    """Write one trajectory figure (the paper's Figs. 4-8): the map, start, goal, the path,
    the trap marked where a run stopped short, and optionally A*'s expanded cells."""
    import matplotlib.pyplot as plt

    result = outcome.result
    status = outcome.row["status"]
    fig, ax = plt.subplots(figsize=(7, 4.8))
    plot_map(paper.occupancy, paper.start, paper.goal, ax=ax)
    expanded = result.expanded
    if show_expanded and expanded is not None:
        overlay = np.ma.masked_where(~expanded, np.ones(expanded.shape))
        ax.imshow(overlay, cmap="Blues", alpha=0.25, vmin=0, vmax=1.5, interpolation="nearest")
    plot_path(result.path, ax=ax, label=method_text)
    if status != "REACHED" and len(result.path):
        row, col = result.path[-1]
        ax.plot(col, row, "X", color="tab:red", markersize=14, label=f"stopped: {status}")
    ax.set_title(outcome_caption(caption, status), fontsize=10)
    ax.legend(loc="best", fontsize=8)
    return save_figure(fig, path)
