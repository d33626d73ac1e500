"""Write the README's pictures into docs/images/: the paper's APF trapped on map 2 beside
the hybrid, and a frame of a simulated TurtleBot3 among walkers.

    .venv/bin/python scripts/readme_figures.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "docs" / "images"


def apf_beside_hybrid(path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import hapf
    from hapf.plotting import plot_map

    m = hapf.paper_map(2)
    apf = hapf.plan_apf(hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table1()),
                        m.start, m.goal)
    hybrid = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.9))
    for ax, result, name, colour in ((axes[0], apf, "APF", "tab:red"),
                                     (axes[1], hybrid, "hybrid", "tab:blue")):
        plot_map(m.occupancy, m.start, m.goal, ax=ax)
        ax.plot(result.path[:, 1], result.path[:, 0], "-", color=colour, linewidth=2.5)
        if name == "APF":
            row, col = result.path[-1]
            ax.plot(col, row, "X", color="tab:red", markersize=13)
        ax.set_title(f"{name} on the paper's map 2: {result.status.name}")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def robot_among_walkers(path: Path) -> None:
    from PIL import Image

    from hapf import sim
    from hapf.sim.animation import animate

    scenario = sim.load_scenario(REPO / "maps" / "scenarios" / "tb3_house_walkers.yaml")
    episode = sim.run_episode(scenario, "hybrid+apf", record_plans=True)
    with tempfile.TemporaryDirectory() as tmp:
        gif = animate(episode, scenario, Path(tmp) / "episode.gif")
        with Image.open(gif) as image:
            image.seek(image.n_frames // 2)
            image.convert("RGB").save(path)


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    apf_beside_hybrid(OUT / "apf_beside_hybrid.png")
    robot_among_walkers(OUT / "robot_among_walkers.png")
    print(*sorted(OUT.glob("*.png")), sep="\n")
