# biwi_hotel, episode 9 (seed 0, reactive orca): t0 = 457.8 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [0.9257151601480076, -9.31, 1.387408]
goal: [3.2663795155597413, 3.3099999999999996]
dt: 0.1
time_limit: 38.506
seed: 9
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [0.84, -2.2]
  motion:
    type: orca
    goal: [0.47, -7.82]
    speed: 1.429345780827248
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.93, -2.06]
  motion:
    type: orca
    goal: [2.13, -8.67]
    speed: 1.694671050220343
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.475, -1.8599999999999999]
  motion:
    type: orca
    goal: [2.95, -8.57]
    speed: 1.7261594574523427
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.9400000000000004, -1.56]
  motion:
    type: orca
    goal: [3.74, -8.27]
    speed: 1.7109552832871506
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.765, -0.51]
  motion:
    type: orca
    goal: [3.78, 1.74]
    speed: 1.596009501394882
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.58, -2.885]
  motion:
    type: orca
    goal: [3.59, -0.57]
    speed: 1.674545969965219
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.57, 2.8]
  motion:
    type: orca
    goal: [1.54, -3.41]
    speed: 1.2977338318525133
    start_time: 6.600000000000023
- shape: disc
  radius: 0.3
  position: [1.24, -9.96]
  motion:
    type: orca
    goal: [2.06, -2.07]
    speed: 1.6597295663632265
    start_time: 6.600000000000023
- shape: disc
  radius: 0.3
  position: [3.75, -8.15]
  motion:
    type: orca
    goal: [3.22, 0.69]
    speed: 1.708453766131428
    start_time: 6.600000000000023
- shape: disc
  radius: 0.3
  position: [3.07, 2.55]
  motion:
    type: orca
    goal: [2.86, 3.75]
    speed: 1.5383128469468759
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [2.12, 0.66]
  motion:
    type: orca
    goal: [2.1, 3.66]
    speed: 1.508376415795388
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [0.28, 1.49]
  motion:
    type: orca
    goal: [0.17, -9.49]
    speed: 1.4548783724032848
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [1.34, 4.05]
  motion:
    type: orca
    goal: [1.28, -8.85]
    speed: 1.7011368383220942
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [1.4, -5.65]
  motion:
    type: orca
    goal: [2.02, -9.34]
    speed: 1.34048437691572
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [2.89, -5.16]
  motion:
    type: orca
    goal: [2.54, 2.51]
    speed: 1.4777689183997071
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [3.44, -5.51]
  motion:
    type: orca
    goal: [3.22, 2.96]
    speed: 1.5156953025895956
    start_time: 13.0
- shape: disc
  radius: 0.3
  position: [3.5, -8.7]
  motion:
    type: orca
    goal: [3.09, 3.3]
    speed: 1.508235820898391
    start_time: 13.800000000000011
- shape: disc
  radius: 0.3
  position: [3.6, -9.28]
  motion:
    type: orca
    goal: [3.37, -4.96]
    speed: 1.5472121042449394
    start_time: 19.0
