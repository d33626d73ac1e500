# biwi_hotel, episode 3 (seed 0, reactive orca): t0 = 216.9 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [2.761847348423096, -9.31, 1.58613]
goal: [2.56832084593965, 3.3099999999999996]
dt: 0.1
time_limit: 37.864
seed: 3
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [2.39, -0.56]
  motion:
    type: orca
    goal: [2.79, 2.46]
    speed: 1.5329441241456423
    start_time: 10.300000000000011
- shape: disc
  radius: 0.3
  position: [1.3, 3.75]
  motion:
    type: orca
    goal: [3.13, -9.2]
    speed: 1.4967254456593728
    start_time: 10.300000000000011
- shape: disc
  radius: 0.3
  position: [0.59, 3.3]
  motion:
    type: orca
    goal: [2.24, -9.24]
    speed: 1.4495867396121798
    start_time: 10.300000000000011
- shape: disc
  radius: 0.3
  position: [2.7, -8.14]
  motion:
    type: orca
    goal: [2.68, 2.15]
    speed: 1.9821162966086956
    start_time: 10.300000000000011
- shape: disc
  radius: 0.3
  position: [1.34, -8.38]
  motion:
    type: orca
    goal: [1.42, -8.3]
    speed: 0.06882038119471233
    start_time: 15.900000000000006
- shape: disc
  radius: 0.3
  position: [2.72, -5.63]
  motion:
    type: orca
    goal: [3.31, -2.27]
    speed: 1.2423303624985242
    start_time: 35.900000000000006
- shape: disc
  radius: 0.3
  position: [3.79, -4.9]
  motion:
    type: orca
    goal: [3.99, -1.39]
    speed: 1.7650613320295874
    start_time: 35.900000000000006
- shape: disc
  radius: 0.3
  position: [2.68, -1.36]
  motion:
    type: orca
    goal: [1.09, 0.55]
    speed: 0.5275643337271274
    start_time: 35.900000000000006
