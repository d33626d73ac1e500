# biwi_eth, episode 2 (seed 0, reactive orca): t0 = 79.5 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [1.4030239969910374, -2.17, 1.299562]
goal: [5.401925937441471, 12.21]
dt: 0.1
time_limit: 44.777
seed: 2
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [3.2950000000000257, 2.955000000000001]
  motion:
    type: orca
    goal: [-1.74, 1.01]
    speed: 3.3397229359061065
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.805000000000025, 5.222500000000001]
  motion:
    type: orca
    goal: [-0.55, 4.5]
    speed: 3.256071563434135
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-2.030000000000009, 0.1099999999999865]
  motion:
    type: orca
    goal: [12.78, 4.47]
    speed: 2.5600745205869724
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.61, 5.88]
  motion:
    type: orca
    goal: [-3.12, 3.39]
    speed: 2.249447721598922
    start_time: 4.900000000000006
- shape: disc
  radius: 0.3
  position: [12.54, 5.16]
  motion:
    type: orca
    goal: [-1.74, 3.15]
    speed: 2.1640222019609685
    start_time: 5.299999999999997
- shape: disc
  radius: 0.3
  position: [13.18, 5.2]
  motion:
    type: orca
    goal: [-1.73, 2.2]
    speed: 2.4120055156747138
    start_time: 5.700000000000003
- shape: disc
  radius: 0.3
  position: [12.92, 6.06]
  motion:
    type: orca
    goal: [-2.04, 4.48]
    speed: 2.3797134427959636
    start_time: 5.700000000000003
- shape: disc
  radius: 0.3
  position: [12.38, 5.2]
  motion:
    type: orca
    goal: [-0.3, 3.4]
    speed: 2.6721714812903765
    start_time: 7.700000000000003
- shape: disc
  radius: 0.3
  position: [11.93, 5.31]
  motion:
    type: orca
    goal: [2.49, 3.74]
    speed: 2.3981890063467617
    start_time: 8.5
- shape: disc
  radius: 0.3
  position: [12.84, 5.19]
  motion:
    type: orca
    goal: [2.72, 2.4]
    speed: 2.92374218197502
    start_time: 8.900000000000006
- shape: disc
  radius: 0.3
  position: [-4.44, 4.62]
  motion:
    type: orca
    goal: [11.29, 5.57]
    speed: 2.659527270832026
    start_time: 10.100000000000009
- shape: disc
  radius: 0.3
  position: [11.67, 6.02]
  motion:
    type: orca
    goal: [4.26, 6.41]
    speed: 3.1004955199235043
    start_time: 11.299999999999997
- shape: disc
  radius: 0.3
  position: [7.5, 7.25]
  motion:
    type: orca
    goal: [0.12, 9.62]
    speed: 2.774555418235108
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [7.05, 8.44]
  motion:
    type: orca
    goal: [6.4, 8.49]
    speed: 0.1548132867397673
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [8.09, 8.84]
  motion:
    type: orca
    goal: [7.96, 8.77]
    speed: 0.011499150437249396
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [4.66, 6.69]
  motion:
    type: orca
    goal: [12.24, 6.7]
    speed: 3.1648364103382605
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [4.71, 6.09]
  motion:
    type: orca
    goal: [12.11, 5.97]
    speed: 3.1022134031547104
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [2.09, 3.92]
  motion:
    type: orca
    goal: [12.49, 5.52]
    speed: 2.9518919041322347
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [12.32, 3.35]
  motion:
    type: orca
    goal: [12.6, 3.23]
    speed: 0.15833396053250615
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [1.25, 7.97]
  motion:
    type: orca
    goal: [11.69, 6.38]
    speed: 2.997781656809229
    start_time: 34.900000000000006
- shape: disc
  radius: 0.3
  position: [12.56, 5.46]
  motion:
    type: orca
    goal: [-0.46, 5.54]
    speed: 3.2709683494133177
    start_time: 36.900000000000006
- shape: disc
  radius: 0.3
  position: [-1.06, 1.16]
  motion:
    type: orca
    goal: [12.03, 4.74]
    speed: 2.6247692099586692
    start_time: 40.900000000000006
- shape: disc
  radius: 0.3
  position: [-1.16, 1.71]
  motion:
    type: orca
    goal: [11.89, 5.22]
    speed: 2.6104471862229954
    start_time: 40.900000000000006
- shape: disc
  radius: 0.3
  position: [12.65, 5.17]
  motion:
    type: orca
    goal: [-1.24, 1.33]
    speed: 2.468273292731944
    start_time: 44.5
- shape: disc
  radius: 0.3
  position: [13.26, 6.28]
  motion:
    type: orca
    goal: [-1.82, 2.14]
    speed: 2.6415002804045717
    start_time: 44.5
