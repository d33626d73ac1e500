# biwi_hotel, episode 7 (seed 0, reactive orca): t0 = 325.2 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [2.101913872096448, 3.3099999999999996, -1.887377]
goal: [-2.03237805225391, -9.31]
dt: 0.1
time_limit: 39.84
seed: 7
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [2.1299999999999986, -3.069999999999916]
  motion:
    type: orca
    goal: [2.18, -1.88]
    speed: 1.5298388865998127
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.8200000000000114, -3.3699999999999064]
  motion:
    type: orca
    goal: [2.89, -2.06]
    speed: 1.5649556373622304
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.0700000000000025, -0.37999999999991046]
  motion:
    type: orca
    goal: [3.02, 0.91]
    speed: 1.5149389258360049
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.1500000000000083, -4.480000000000104]
  motion:
    type: orca
    goal: [1.21, -5.21]
    speed: 1.7360152164030942
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.9499999999999985, 0.22999999999994175]
  motion:
    type: orca
    goal: [0.94, -0.18]
    speed: 1.027146954811524
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-0.56, -0.41]
  motion:
    type: orca
    goal: [-0.56, -0.41]
    speed: 0.03362944921610647
    start_time: 0.0
