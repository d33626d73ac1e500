# A TurtleBot3 Burger (0.22 m/s) crosses a house (house_map.yaml, 12 x 9 m at 0.05 m):
# out of the room below left, along the hallway, into the room above right. Two people
# walk: one up and down the west half of the hallway (the robot meets them in it), one
# round the room above right. An LDS-01-like
# 360-degree lidar (360 beams, 0.12 to 3.5 m).
map: house_map.yaml
robot: {preset: turtlebot3_burger}
start: [1.0, 1.5, 1.5708]
goal: [9.5, 8.0]
dt: 0.1
time_limit: 240
seed: 0
goal_tolerance: 0.25
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.12, range_max: 3.5,
         noise_std: 0.005}
obstacles:
  - {shape: disc, position: [6.5, 4.6], radius: 0.22,
     motion: {type: patrol, waypoints: [[6.5, 4.6], [0.8, 4.6]], speed: 0.5}}
  - {shape: disc, position: [7.0, 6.0], radius: 0.22,
     motion: {type: patrol, waypoints: [[7.0, 6.0], [7.0, 8.3], [9.0, 8.5], [11.3, 8.5],
                                         [11.3, 6.0]], speed: 0.4}}
