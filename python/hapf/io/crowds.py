"""Real pedestrians: the ETH and UCY datasets' trajectories as tracks a scenario replays.

The files are the standard text format of trajectory-forecasting work: one sample a line,
``frame  pedestrian_id  x  y`` (tab- or space-separated, metres in the scene's ground
plane). A pedestrian is sampled every 10 frames, ``frame_step_s`` (0.4 s) apart, so a
sample at frame f is at time ``f * frame_step_s / 10`` seconds (0.04 f at the default):
a time names the same instant in the file, in a benchmark's ``episodes.csv`` and in a
scenario.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: Frames between two samples of a pedestrian in the ETH/UCY files.
FRAMES_PER_SAMPLE = 10


@dataclass(frozen=True)
class Pedestrian:
    """One pedestrian's recorded track: (K, 3) of (t, x, y), seconds and metres, the
    times increasing; a disc of ``radius`` metres. ``id`` is the file's (the pieces of a
    track split at a gap share it)."""

    id: int
    track: np.ndarray
    radius: float

    @property
    def start(self) -> float:
        """When it enters the recording, seconds."""
        return float(self.track[0, 0])

    @property
    def end(self) -> float:
        """When it leaves, seconds."""
        return float(self.track[-1, 0])

    def position(self, t: float) -> np.ndarray | None:
        """(x, y) at time ``t`` (linearly interpolated), or None outside its track."""
        if not self.start <= t <= self.end:
            return None
        return np.array([np.interp(t, self.track[:, 0], self.track[:, 1]),
                         np.interp(t, self.track[:, 0], self.track[:, 2])])

    def mean_speed(self) -> float:
        """Path length over duration, m/s (0 for a single sample)."""
        if len(self.track) < 2:
            return 0.0
        steps = np.diff(self.track[:, 1:], axis=0)
        return float(np.linalg.norm(steps, axis=1).sum() / (self.end - self.start))


@dataclass(frozen=True)
class Crowd:
    """The pedestrians of one recorded scene."""

    name: str
    pedestrians: tuple[Pedestrian, ...]
    frame_step_s: float

    def extent(self) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) of every sample, metres."""
        xy = np.vstack([p.track[:, 1:] for p in self.pedestrians])
        return (float(xy[:, 0].min()), float(xy[:, 1].min()),
                float(xy[:, 0].max()), float(xy[:, 1].max()))

    def duration(self) -> tuple[float, float]:
        """(first, last) sample time, seconds."""
        return (min(p.start for p in self.pedestrians), max(p.end for p in self.pedestrians))

    def positions(self, t: float) -> np.ndarray:
        """(N, 2) positions of the pedestrians present at ``t``."""
        out = [p.position(t) for p in self.pedestrians]
        return np.array([q for q in out if q is not None], dtype=float).reshape(-1, 2)


def load_eth_ucy(path: str | os.PathLike[str], *, frame_step_s: float = 0.4,
                 radius: float = 0.3) -> Crowd:
    """The pedestrians of an ETH/UCY text file, each a :class:`Pedestrian` disc of
    ``radius`` metres whose samples are at ``frame * frame_step_s / 10`` seconds.

    A pedestrian's samples are sorted by time; where its track skips a sample (a gap of
    more than 1.5 sample steps), it is split there, as it left the recording and came
    back, rather than interpolated through the gap. A malformed line or a repeated
    (frame, pedestrian) raises ValueError naming the file and the line.
    """
    path = Path(path)
    for name, value in (("frame_step_s", frame_step_s), ("radius", radius)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    if not path.is_file():
        raise ValueError(f"{path}: no such crowd file")
    rows: list[tuple[float, float, float, float]] = []
    with path.open() as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if not fields:
                continue
            try:
                values = tuple(float(v) for v in fields)
            except ValueError:
                raise ValueError(f"{path}:{number}: expected numbers 'frame id x y', got "
                                 f"{line.strip()!r}") from None
            if len(values) != 4 or not all(math.isfinite(v) for v in values) \
                    or not values[1].is_integer():
                raise ValueError(f"{path}:{number}: expected four finite numbers "
                                 f"'frame id x y' (an integer id), got {line.strip()!r}")
            rows.append(values)  # type: ignore[arg-type]
    if not rows:
        raise ValueError(f"{path}: no samples")
    data = np.array(rows, dtype=float)
    per_frame = frame_step_s / FRAMES_PER_SAMPLE
    pedestrians: list[Pedestrian] = []
    for pid in np.unique(data[:, 1]):
        own = data[data[:, 1] == pid]
        own = own[np.argsort(own[:, 0], kind="stable")]
        if np.any(np.diff(own[:, 0]) == 0):
            frame = own[1:][np.diff(own[:, 0]) == 0][0, 0]
            raise ValueError(f"{path}: pedestrian {pid:g} has two samples at frame {frame:g}")
        track = np.column_stack([own[:, 0] * per_frame, own[:, 2], own[:, 3]])
        gaps = np.flatnonzero(np.diff(own[:, 0]) > 1.5 * FRAMES_PER_SAMPLE) + 1
        for piece in np.split(track, gaps):
            pedestrians.append(Pedestrian(int(pid), piece, float(radius)))
    return Crowd(path.stem, tuple(pedestrians), float(frame_step_s))


__all__ = ["FRAMES_PER_SAMPLE", "Crowd", "Pedestrian", "load_eth_ucy"]
