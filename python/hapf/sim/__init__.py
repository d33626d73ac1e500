"""A time-stepped simulator for obstacle avoidance in a changing world.

:func:`load_scenario` reads a scenario file (:mod:`hapf.sim.scenario` documents the
format), :func:`run_episode` runs a method on it (:mod:`hapf.sim.controllers`), and
:func:`write_episode` writes its summary, its steps, its obstacles and an animation.

It is split as a robot's software is: the world's truth (:mod:`hapf.sim.world`), the
robot and its motion model (:mod:`hapf.sim.robot`), its sensors
(:mod:`hapf.sim.sensors`), its belief (:mod:`hapf.sim.robot_map`) and its controllers,
which take an :class:`Observation` and return a :class:`Command`.
"""

from __future__ import annotations

from hapf.sim import study
from hapf.sim.controllers import METHODS, Controller, Observation, make_controller
from hapf.sim.episode import Episode, Simulation, run_episode, summarize, write_episode
from hapf.sim.robot import Command, Robot
from hapf.sim.scenario import (
    PRESETS,
    RobotSpec,
    Scenario,
    SensorSpec,
    load_scenario,
    parse_scenario,
)

__all__ = [
           "METHODS",
           "PRESETS",
           "Command",
           "Controller",
           "Episode",
           "Observation",
           "Robot",
           "RobotSpec",
           "Scenario",
           "SensorSpec",
           "Simulation",
           "load_scenario",
           "make_controller",
           "parse_scenario",
           "run_episode",
           "study",
           "summarize",
           "write_episode",
]
