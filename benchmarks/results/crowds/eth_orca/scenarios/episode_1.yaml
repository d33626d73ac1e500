# biwi_eth, episode 1 (seed 0, reactive orca): t0 = 55.7 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [9.416261627397557, 12.21, -1.899346]
goal: [4.5140461896472095, -2.17]
dt: 0.1
time_limit: 45.578
seed: 1
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [10.02, 4.29]
  motion:
    type: orca
    goal: [-1.79, 3.53]
    speed: 2.470991136967415
    start_time: 2.299999999999997
- shape: disc
  radius: 0.3
  position: [9.75, 5.33]
  motion:
    type: orca
    goal: [-1.7, 5.02]
    speed: 2.3934740494732387
    start_time: 2.299999999999997
- shape: disc
  radius: 0.3
  position: [3.08, 2.76]
  motion:
    type: orca
    goal: [12.22, 4.83]
    speed: 1.9628530038799756
    start_time: 2.299999999999997
- shape: disc
  radius: 0.3
  position: [11.2, 5.57]
  motion:
    type: orca
    goal: [2.26, 5.33]
    speed: 2.819719204779648
    start_time: 3.8999999999999986
- shape: disc
  radius: 0.3
  position: [13.1, 6.2]
  motion:
    type: orca
    goal: [0.19, 9.45]
    speed: 2.23552788961746
    start_time: 5.5
- shape: disc
  radius: 0.3
  position: [12.56, 5.64]
  motion:
    type: orca
    goal: [0.01, 8.48]
    speed: 2.3288114293622417
    start_time: 5.899999999999999
- shape: disc
  radius: 0.3
  position: [3.03, 2.72]
  motion:
    type: orca
    goal: [11.88, 4.87]
    speed: 2.2805588902236917
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [12.14, 6.1]
  motion:
    type: orca
    goal: [-1.31, 10.3]
    speed: 2.7233643085415253
    start_time: 16.299999999999997
- shape: disc
  radius: 0.3
  position: [13.06, 5.51]
  motion:
    type: orca
    goal: [-0.55, 6.21]
    speed: 2.8455529307374237
    start_time: 16.700000000000003
- shape: disc
  radius: 0.3
  position: [10.9, 4.26]
  motion:
    type: orca
    goal: [-1.74, 1.01]
    speed: 3.3397229359061065
    start_time: 21.5
- shape: disc
  radius: 0.3
  position: [11.13, 5.34]
  motion:
    type: orca
    goal: [-0.55, 4.5]
    speed: 3.256071563434135
    start_time: 23.099999999999994
- shape: disc
  radius: 0.3
  position: [-2.42, -0.46]
  motion:
    type: orca
    goal: [12.78, 4.47]
    speed: 2.5600745205869724
    start_time: 23.5
- shape: disc
  radius: 0.3
  position: [12.61, 5.88]
  motion:
    type: orca
    goal: [-3.12, 3.39]
    speed: 2.249447721598922
    start_time: 28.700000000000003
- shape: disc
  radius: 0.3
  position: [12.54, 5.16]
  motion:
    type: orca
    goal: [-1.74, 3.15]
    speed: 2.1640222019609685
    start_time: 29.099999999999994
- shape: disc
  radius: 0.3
  position: [13.18, 5.2]
  motion:
    type: orca
    goal: [-1.73, 2.2]
    speed: 2.4120055156747138
    start_time: 29.5
- shape: disc
  radius: 0.3
  position: [12.92, 6.06]
  motion:
    type: orca
    goal: [-2.04, 4.48]
    speed: 2.3797134427959636
    start_time: 29.5
- shape: disc
  radius: 0.3
  position: [12.38, 5.2]
  motion:
    type: orca
    goal: [-0.3, 3.4]
    speed: 2.6721714812903765
    start_time: 31.5
- shape: disc
  radius: 0.3
  position: [11.93, 5.31]
  motion:
    type: orca
    goal: [2.49, 3.74]
    speed: 2.3981890063467617
    start_time: 32.3
- shape: disc
  radius: 0.3
  position: [12.84, 5.19]
  motion:
    type: orca
    goal: [2.72, 2.4]
    speed: 2.92374218197502
    start_time: 32.7
- shape: disc
  radius: 0.3
  position: [-4.44, 4.62]
  motion:
    type: orca
    goal: [11.29, 5.57]
    speed: 2.659527270832026
    start_time: 33.900000000000006
- shape: disc
  radius: 0.3
  position: [11.67, 6.02]
  motion:
    type: orca
    goal: [4.26, 6.41]
    speed: 3.1004955199235043
    start_time: 35.099999999999994
