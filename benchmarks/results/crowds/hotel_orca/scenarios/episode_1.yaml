# biwi_hotel, episode 1 (seed 0, reactive orca): t0 = 0.2 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-0.9261561063223474, 3.3099999999999996, -1.649524]
goal: [-1.9217551031636153, -9.31]
dt: 0.1
time_limit: 37.978
seed: 1
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.345, -6.015]
  motion:
    type: orca
    goal: [1.28, -6.35]
    speed: 1.7062385530751552
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.53, -7.265000000000001]
  motion:
    type: orca
    goal: [0.55, -7.59]
    speed: 1.6280740155164923
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.12, -4.355]
  motion:
    type: orca
    goal: [-1.46, 2.17]
    speed: 1.4985795767270602
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.75, -2.135]
  motion:
    type: orca
    goal: [2.53, 2.24]
    speed: 1.6967052999858647
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-1.59, 0.93]
  motion:
    type: orca
    goal: [-1.61, 0.93]
    speed: 0.0020000000000000018
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-1.72, 1.32]
  motion:
    type: orca
    goal: [-1.72, 1.32]
    speed: 0.0040000000000000036
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-2.4400000000000004, 2.36]
  motion:
    type: orca
    goal: [-2.41, 3.76]
    speed: 0.753608967970347
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-1.45, -0.76]
  motion:
    type: orca
    goal: [-1.45, -0.76]
    speed: 0.06197750972008557
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.17, -8.855]
  motion:
    type: orca
    goal: [1.18, -9.17]
    speed: 1.5757934509319442
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-0.10500000000000001, -9.89]
  motion:
    type: orca
    goal: [-0.1, -9.88]
    speed: 0.05590169943749378
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.4, 2.98]
  motion:
    type: orca
    goal: [0.83, -9.02]
    speed: 2.147290457282621
    start_time: 5.4
- shape: disc
  radius: 0.3
  position: [1.25, 2.85]
  motion:
    type: orca
    goal: [1.3, -8.48]
    speed: 1.5781584677222307
    start_time: 5.4
- shape: disc
  radius: 0.3
  position: [1.01, 3.82]
  motion:
    type: orca
    goal: [0.79, -8.19]
    speed: 1.6748843086320178
    start_time: 5.4
- shape: disc
  radius: 0.3
  position: [4.0, -2.41]
  motion:
    type: orca
    goal: [3.7, 2.92]
    speed: 1.2148629540537004
    start_time: 6.6
- shape: disc
  radius: 0.3
  position: [3.13, -2.31]
  motion:
    type: orca
    goal: [3.12, 2.91]
    speed: 1.1876054727628653
    start_time: 6.6
- shape: disc
  radius: 0.3
  position: [3.58, -5.93]
  motion:
    type: orca
    goal: [2.27, 2.56]
    speed: 1.955757865231032
    start_time: 6.6
- shape: disc
  radius: 0.3
  position: [1.42, -8.27]
  motion:
    type: orca
    goal: [1.98, 1.56]
    speed: 2.060782088436357
    start_time: 9.000000000000002
- shape: disc
  radius: 0.3
  position: [3.29, -6.77]
  motion:
    type: orca
    goal: [3.44, 1.44]
    speed: 1.7149340550280618
    start_time: 9.000000000000002
- shape: disc
  radius: 0.3
  position: [0.36, 1.64]
  motion:
    type: orca
    goal: [0.61, 2.96]
    speed: 1.1234081763595218
    start_time: 12.600000000000001
- shape: disc
  radius: 0.3
  position: [1.56, 2.44]
  motion:
    type: orca
    goal: [1.66, -9.65]
    speed: 1.6898095318624675
    start_time: 16.2
- shape: disc
  radius: 0.3
  position: [2.59, -6.3]
  motion:
    type: orca
    goal: [2.2, 2.44]
    speed: 1.8263342747424431
    start_time: 17.0
- shape: disc
  radius: 0.3
  position: [2.24, -7.48]
  motion:
    type: orca
    goal: [2.23, 2.33]
    speed: 1.8985324926036136
    start_time: 18.6
- shape: disc
  radius: 0.3
  position: [0.27, 2.65]
  motion:
    type: orca
    goal: [1.85, -7.96]
    speed: 0.905717387462353
    start_time: 19.8
- shape: disc
  radius: 0.3
  position: [-0.67, 2.78]
  motion:
    type: orca
    goal: [1.22, -7.67]
    speed: 0.9042346646713969
    start_time: 19.8
- shape: disc
  radius: 0.3
  position: [3.53, -4.1]
  motion:
    type: orca
    goal: [3.18, 1.84]
    speed: 1.2440558765986602
    start_time: 19.8
- shape: disc
  radius: 0.3
  position: [2.38, -7.98]
  motion:
    type: orca
    goal: [3.04, -1.23]
    speed: 1.442038581665666
    start_time: 21.0
- shape: disc
  radius: 0.3
  position: [0.74, 3.69]
  motion:
    type: orca
    goal: [1.04, -5.4]
    speed: 1.0418573301811462
    start_time: 23.400000000000002
- shape: disc
  radius: 0.3
  position: [-1.07, -5.69]
  motion:
    type: orca
    goal: [0.28, -8.13]
    speed: 0.8914418617466965
    start_time: 28.6
- shape: disc
  radius: 0.3
  position: [3.3, -2.46]
  motion:
    type: orca
    goal: [3.45, 2.64]
    speed: 1.5953436354462527
    start_time: 34.6
- shape: disc
  radius: 0.3
  position: [2.22, 3.7]
  motion:
    type: orca
    goal: [2.27, -3.64]
    speed: 1.6733193883273016
    start_time: 34.6
- shape: disc
  radius: 0.3
  position: [0.78, -7.34]
  motion:
    type: orca
    goal: [0.25, -5.17]
    speed: 1.4023640480814397
    start_time: 37.8
