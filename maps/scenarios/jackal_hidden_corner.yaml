# A Jackal (held to 0.8 m/s) drives an L-shaped corridor (corner_map.yaml). Round the
# corner a crate (hidden: not in the robot's map) blocks half the way, and a bin stands beyond it: the lidar sees it
# only once it is in line of sight, and the robot must plan round it.
map: corner_map.yaml
robot: {preset: jackal, max_speed: 0.8}
start: [1.0, 2.0, 0.0]
goal: [7.0, 9.0]
dt: 0.1
time_limit: 90
seed: 0
goal_tolerance: 0.4
sensor: {type: lidar, beams: 720, fov: 4.71238898038469, range_min: 0.1, range_max: 30,
         noise_std: 0.001, offset: [-0.065, 0.0]}
obstacles:
  - {shape: rect, position: [7.45, 5.0], size: [0.9, 0.6], hidden: true}
  - {shape: disc, position: [6.3, 7.2], radius: 0.2, hidden: true}
