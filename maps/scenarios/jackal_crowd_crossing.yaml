# A Jackal (held to 1 m/s) crosses an open hall (hall_map.yaml, 14 x 10 m) from west to
# east while a crowd of eight walks north and south across its way, each turning back at
# the walls.
map: hall_map.yaml
robot: {preset: jackal, max_speed: 1.0}
start: [1.5, 5.0, 0.0]
goal: [12.5, 5.0]
dt: 0.1
time_limit: 120
seed: 0
goal_tolerance: 0.4
sensor: {type: lidar, beams: 720, fov: 4.71238898038469, range_min: 0.1, range_max: 30,
         noise_std: 0.001, offset: [-0.065, 0.0]}
obstacles:
  - {shape: disc, position: [4.0, 1.0], radius: 0.25, motion: {type: linear, velocity: [0.0, 0.6]}}
  - {shape: disc, position: [5.2, 9.0], radius: 0.25, motion: {type: linear, velocity: [0.0, -0.7]}}
  - {shape: disc, position: [6.4, 2.5], radius: 0.25, motion: {type: linear, velocity: [0.0, 0.5]}}
  - {shape: disc, position: [7.6, 7.5], radius: 0.25, motion: {type: linear, velocity: [0.0, -0.6]}}
  - {shape: disc, position: [8.8, 0.8], radius: 0.25, motion: {type: linear, velocity: [0.0, 0.8]}}
  - {shape: disc, position: [10.0, 8.8], radius: 0.25, motion: {type: linear, velocity: [0.0, -0.5]}}
  - {shape: disc, position: [11.0, 4.0], radius: 0.25, motion: {type: random_walk, speed: 0.4}}
  - {shape: disc, position: [3.0, 8.0], radius: 0.25, motion: {type: random_walk, speed: 0.4}}
