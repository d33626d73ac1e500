"""File formats in and out: ROS map_server YAML and images (:mod:`hapf.io.map_files`), ROS
bags and OccupancyGrid messages (:mod:`hapf.io.ros_maps`), MovingAI maps and scenarios
(:mod:`hapf.io.movingai`), Gazebo worlds (:mod:`hapf.io.worlds`), ETH/UCY pedestrian
tracks (:mod:`hapf.io.crowds`) and atomic writes (:mod:`hapf.io.files`)."""

from __future__ import annotations
