from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

import hapf
from hapf import plotting


def test_paper_field_figures_are_written(tmp_path):
    paths = plotting.paper_field_figures(tmp_path)
    names = [p.name for p in paths]
    assert names == [
        "map1.png",
        "fig1_repulsive_map1.png",
        "fig2_attractive_map1.png",
        "fig3_total_map1.png",
    ]
    for path in paths:
        with Image.open(path) as image:
            assert image.format == "PNG"
            width, height = image.size
            assert width > 300 and height > 300
            # Not a blank canvas: a drawn figure has many distinct colours.
            assert len(np.unique(np.asarray(image.convert("RGB")).reshape(-1, 3), axis=0)) > 50
    assert plt.get_fignums() == []  # every figure was closed


def test_surface_clips_infinite_values():
    f = hapf.compute_fields(np.eye(20, dtype=bool), (0, 19), hapf.FieldParams.paper_table2())
    assert np.isinf(f.total).any()
    ax = plotting.plot_field_surface(f.total, title="total")
    z_top = ax.get_zlim()[1]
    assert np.isfinite(z_top) and z_top >= f.total[np.isfinite(f.total)].max() * 0.99
    plt.close("all")


def test_plot_map_marks_start_and_goal():
    m = hapf.paper_map(1)
    ax = plotting.plot_map(m.occupancy, m.start, m.goal, title="Map 1")
    xs = [tuple(line.get_xydata()[0]) for line in ax.get_lines()]
    assert (50.0, 350.0) in xs and (350.0, 50.0) in xs  # (col, row) of start and goal
    plt.close("all")


def test_bad_field_shapes():
    with pytest.raises(ValueError, match="2-D"):
        plotting.plot_field_surface(np.zeros(4))
    with pytest.raises(ValueError, match="stride"):
        plotting.plot_field_surface(np.zeros((4, 4)), stride=0)
    with pytest.raises(ValueError, match="2-D"):
        plotting.plot_map(np.zeros(4))


def test_a_file_map_is_drawn_in_metres_cropped_with_unknown_grey():
    import matplotlib.pyplot as plt

    from hapf import plotting

    occ = np.zeros((40, 60), bool)
    unknown = np.ones((40, 60), bool)
    unknown[10:20, 20:35] = False  # the known area
    occ |= unknown
    occ[15, 25] = True
    grid = hapf.GridMap(occ, resolution=0.05, origin=(-10.0, -10.0), unknown=unknown)
    fig, ax = plt.subplots()
    plotting.plot_grid(grid, (12, 22), (18, 30), ax=ax)
    plotting.legend_outside(ax)
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    image = ax.get_images()[0].get_array()
    assert image[0, 0] == 0.62 and image[15, 25] == 0.0 and image[12, 22] == 1.0
    # Cropped to the known rows 10-19 and columns 20-34, with 5 cells of margin.
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert (x0, x1) == pytest.approx((-10.0 + 15 * 0.05, -10.0 + 40 * 0.05))
    assert (y0, y1) == pytest.approx((-10.0 + (40 - 25) * 0.05, -10.0 + (40 - 5) * 0.05))
    start = ax.get_lines()[0].get_xydata()[0]
    assert tuple(start) == pytest.approx(grid.cell_to_world((12, 22)))
    fig.canvas.draw()
    legend = ax.get_legend().get_window_extent()
    assert legend.x0 >= ax.get_window_extent().x1  # outside the drawing
    plt.close(fig)
