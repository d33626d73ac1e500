# A TurtleBot3 Waffle (its polygon footprint, 0.26 m/s) must pass a 1 m doorway
# (doorway_map.yaml) that a person comes through from the far side on a diagonal, and
# later back: the robot has to see them come and give way.
map: doorway_map.yaml
robot: {preset: turtlebot3_waffle}
start: [1.5, 3.0, 0.0]
goal: [8.5, 3.0]
dt: 0.1
time_limit: 150
seed: 0
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.12, range_max: 3.5,
         noise_std: 0.005}
obstacles:
  - {shape: disc, position: [8.5, 0.4], radius: 0.22,
     motion: {type: patrol, waypoints: [[8.5, 0.4], [5.0, 3.0], [2.0, 5.6], [0.8, 5.6], [2.0, 5.6], [5.0, 3.0]],
             speed: 0.45}}
