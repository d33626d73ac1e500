# biwi_hotel, episode 0 (seed 0, reactive orca): t0 = 11.3 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [1.316985449000144, -9.31, 1.732307]
goal: [-0.7391944029223263, 3.3099999999999996]
dt: 0.1
time_limit: 38.359
seed: 0
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.2575, -5.62]
  motion:
    type: orca
    goal: [1.3, -8.48]
    speed: 1.5781584677222307
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.6875, -5.2924999999999995]
  motion:
    type: orca
    goal: [0.79, -8.19]
    speed: 1.6748843086320178
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.0075, -4.0175]
  motion:
    type: orca
    goal: [1.98, 1.56]
    speed: 2.060782088436357
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.2675, -3.0725000000000002]
  motion:
    type: orca
    goal: [3.44, 1.44]
    speed: 1.7149340550280618
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.36, 1.64]
  motion:
    type: orca
    goal: [0.61, 2.96]
    speed: 1.1234081763595218
    start_time: 1.5
- shape: disc
  radius: 0.3
  position: [1.56, 2.44]
  motion:
    type: orca
    goal: [1.66, -9.65]
    speed: 1.6898095318624675
    start_time: 5.099999999999998
- shape: disc
  radius: 0.3
  position: [2.59, -6.3]
  motion:
    type: orca
    goal: [2.2, 2.44]
    speed: 1.8263342747424431
    start_time: 5.899999999999999
- shape: disc
  radius: 0.3
  position: [2.24, -7.48]
  motion:
    type: orca
    goal: [2.23, 2.33]
    speed: 1.8985324926036136
    start_time: 7.5
- shape: disc
  radius: 0.3
  position: [0.27, 2.65]
  motion:
    type: orca
    goal: [1.85, -7.96]
    speed: 0.905717387462353
    start_time: 8.7
- shape: disc
  radius: 0.3
  position: [-0.67, 2.78]
  motion:
    type: orca
    goal: [1.22, -7.67]
    speed: 0.9042346646713969
    start_time: 8.7
- shape: disc
  radius: 0.3
  position: [3.53, -4.1]
  motion:
    type: orca
    goal: [3.18, 1.84]
    speed: 1.2440558765986602
    start_time: 8.7
- shape: disc
  radius: 0.3
  position: [2.38, -7.98]
  motion:
    type: orca
    goal: [3.04, -1.23]
    speed: 1.442038581665666
    start_time: 9.899999999999999
- shape: disc
  radius: 0.3
  position: [0.74, 3.69]
  motion:
    type: orca
    goal: [1.04, -5.4]
    speed: 1.0418573301811462
    start_time: 12.3
- shape: disc
  radius: 0.3
  position: [-1.07, -5.69]
  motion:
    type: orca
    goal: [0.28, -8.13]
    speed: 0.8914418617466965
    start_time: 17.5
- shape: disc
  radius: 0.3
  position: [3.3, -2.46]
  motion:
    type: orca
    goal: [3.45, 2.64]
    speed: 1.5953436354462527
    start_time: 23.500000000000004
- shape: disc
  radius: 0.3
  position: [2.22, 3.7]
  motion:
    type: orca
    goal: [2.27, -3.64]
    speed: 1.6733193883273016
    start_time: 23.500000000000004
- shape: disc
  radius: 0.3
  position: [0.78, -7.34]
  motion:
    type: orca
    goal: [0.25, -5.17]
    speed: 1.4023640480814397
    start_time: 26.7
- shape: disc
  radius: 0.3
  position: [0.55, 1.93]
  motion:
    type: orca
    goal: [0.27, -0.01]
    speed: 1.6347548755611132
    start_time: 27.099999999999998
- shape: disc
  radius: 0.3
  position: [0.19, -0.63]
  motion:
    type: orca
    goal: [-3.25, -6.55]
    speed: 1.4810240548641322
    start_time: 28.7
- shape: disc
  radius: 0.3
  position: [0.05, -4.68]
  motion:
    type: orca
    goal: [-1.66, -2.54]
    speed: 0.8820125009148664
    start_time: 28.7
- shape: disc
  radius: 0.3
  position: [-1.4, -7.32]
  motion:
    type: orca
    goal: [-1.52, -7.27]
    speed: 0.03757384005912933
    start_time: 28.7
- shape: disc
  radius: 0.3
  position: [-2.74, -3.22]
  motion:
    type: orca
    goal: [-2.59, -2.01]
    speed: 0.4828035549553759
    start_time: 29.099999999999998
- shape: disc
  radius: 0.3
  position: [-2.17, -8.63]
  motion:
    type: orca
    goal: [-1.63, -4.78]
    speed: 1.1551277632990877
    start_time: 31.900000000000002
- shape: disc
  radius: 0.3
  position: [1.27, 1.88]
  motion:
    type: orca
    goal: [2.26, -8.06]
    speed: 1.9272945577115743
    start_time: 34.3
- shape: disc
  radius: 0.3
  position: [2.94, -5.77]
  motion:
    type: orca
    goal: [1.92, 2.38]
    speed: 1.583087835971294
    start_time: 35.099999999999994
- shape: disc
  radius: 0.3
  position: [-1.09, -3.64]
  motion:
    type: orca
    goal: [0.77, -8.64]
    speed: 1.3749132312358443
    start_time: 37.099999999999994
- shape: disc
  radius: 0.3
  position: [0.92, 3.06]
  motion:
    type: orca
    goal: [1.63, -5.78]
    speed: 1.5902911736744845
    start_time: 38.3
