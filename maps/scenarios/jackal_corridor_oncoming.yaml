# A Jackal (BARN's footprint and limits, held to 1 m/s here) in the corridor of
# corridor_map.yaml (4 m wide, 30 m long, 0.1 m cells), sensing with a 270-degree lidar.
# A person walks down the corridor toward it; the robot must see them and pass on one side.
map: corridor_map.yaml
robot: {preset: jackal, max_speed: 1.0}
start: [1.5, 2.5, 0.0]
goal: [28.5, 2.5]
dt: 0.1
time_limit: 90
seed: 0
goal_tolerance: 0.5
sensor: {type: lidar, beams: 720, fov: 4.71238898038469, range_min: 0.1, range_max: 30,
         noise_std: 0.001, offset: [-0.065, 0.0]}
costmap: {obstacle_max_range: 2.5, raytrace_max_range: 3.0}
obstacles:
  - {shape: disc, position: [22.0, 2.3], radius: 0.25,
     motion: {type: linear, velocity: [-0.9, 0.0]}}
