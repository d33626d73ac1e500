# biwi_hotel, episode 2 (seed 0, reactive orca): t0 = 99.3 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [0.003651635164088063, 3.3099999999999996, -1.712552]
goal: [-1.79738538063015, -9.31]
dt: 0.1
time_limit: 38.244
seed: 2
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [2.66, 3.27]
  motion:
    type: orca
    goal: [2.45, -9.73]
    speed: 1.557861876754986
    start_time: 11.499999999999986
- shape: disc
  radius: 0.3
  position: [1.95, 3.46]
  motion:
    type: orca
    goal: [0.85, -9.9]
    speed: 1.6046049794400972
    start_time: 11.499999999999986
- shape: disc
  radius: 0.3
  position: [3.66, 0.82]
  motion:
    type: orca
    goal: [3.59, 2.57]
    speed: 1.4595629180341294
    start_time: 11.499999999999986
- shape: disc
  radius: 0.3
  position: [2.29, -6.96]
  motion:
    type: orca
    goal: [2.79, -3.36]
    speed: 1.1499870543543782
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [2.88, -7.74]
  motion:
    type: orca
    goal: [3.39, -4.04]
    speed: 1.1839285480006765
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [3.45, -7.48]
  motion:
    type: orca
    goal: [3.35, -7.08]
    speed: 1.030776406404438
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [3.59, -6.43]
  motion:
    type: orca
    goal: [3.85, -2.46]
    speed: 1.2460591972762627
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [1.23, -8.16]
  motion:
    type: orca
    goal: [1.23, -8.14]
    speed: 0.005050762722761008
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [1.48, -9.33]
  motion:
    type: orca
    goal: [1.5, -9.33]
    speed: 0.0035714285714285783
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [3.84, -6.31]
  motion:
    type: orca
    goal: [4.12, -3.99]
    speed: 1.1728065460070314
    start_time: 15.499999999999986
- shape: disc
  radius: 0.3
  position: [3.09, -9.65]
  motion:
    type: orca
    goal: [3.53, -6.75]
    speed: 1.47393452335444
    start_time: 16.69999999999999
- shape: disc
  radius: 0.3
  position: [1.65, 2.7]
  motion:
    type: orca
    goal: [0.33, -9.13]
    speed: 1.5052297798468326
    start_time: 24.69999999999999
- shape: disc
  radius: 0.3
  position: [3.39, -0.92]
  motion:
    type: orca
    goal: [3.55, 0.77]
    speed: 1.4168599767795265
    start_time: 25.099999999999994
- shape: disc
  radius: 0.3
  position: [1.41, -9.28]
  motion:
    type: orca
    goal: [1.41, -9.26]
    speed: 0.0038461538461537622
    start_time: 27.499999999999986
- shape: disc
  radius: 0.3
  position: [3.36, -8.77]
  motion:
    type: orca
    goal: [3.22, -5.88]
    speed: 1.8114667694946305
    start_time: 28.69999999999999
- shape: disc
  radius: 0.3
  position: [1.83, -0.49]
  motion:
    type: orca
    goal: [2.86, -9.35]
    speed: 1.3183086028717097
    start_time: 37.099999999999994
- shape: disc
  radius: 0.3
  position: [1.28, -0.65]
  motion:
    type: orca
    goal: [2.16, -9.65]
    speed: 1.342072721076308
    start_time: 37.099999999999994
- shape: disc
  radius: 0.3
  position: [1.97, -3.91]
  motion:
    type: orca
    goal: [2.25, -9.99]
    speed: 1.28559964738464
    start_time: 37.099999999999994
- shape: disc
  radius: 0.3
  position: [1.28, -8.29]
  motion:
    type: orca
    goal: [1.24, -8.21]
    speed: 0.0190356939852925
    start_time: 37.099999999999994
- shape: disc
  radius: 0.3
  position: [1.41, -9.2]
  motion:
    type: orca
    goal: [1.38, -9.14]
    speed: 0.025189691477193916
    start_time: 37.099999999999994
