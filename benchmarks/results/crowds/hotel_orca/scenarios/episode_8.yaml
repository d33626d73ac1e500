# biwi_hotel, episode 8 (seed 0, reactive orca): t0 = 53.0 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [2.004245811554868, -9.31, 1.563603]
goal: [2.095027017519109, 3.3099999999999996]
dt: 0.1
time_limit: 37.861
seed: 8
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [-1.3100000000000005, -7.409999999999999]
  motion:
    type: orca
    goal: [-1.52, -7.27]
    speed: 0.03757384005912933
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.2399999999999989, -2.104999999999994]
  motion:
    type: orca
    goal: [1.63, -5.78]
    speed: 1.5902911736744845
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.19, -1.87]
  motion:
    type: orca
    goal: [1.82, 3.04]
    speed: 1.7682038937581774
    start_time: 6.200000000000003
- shape: disc
  radius: 0.3
  position: [3.02, -1.86]
  motion:
    type: orca
    goal: [2.55, 2.99]
    speed: 1.7458244976967097
    start_time: 6.200000000000003
- shape: disc
  radius: 0.3
  position: [3.82, -1.39]
  motion:
    type: orca
    goal: [3.21, 3.45]
    speed: 1.7477886236016746
    start_time: 6.200000000000003
- shape: disc
  radius: 0.3
  position: [-0.6, 2.73]
  motion:
    type: orca
    goal: [0.62, 0.55]
    speed: 0.514568106442052
    start_time: 6.600000000000001
- shape: disc
  radius: 0.3
  position: [1.48, 0.55]
  motion:
    type: orca
    goal: [3.86, 1.73]
    speed: 0.8398081747907596
    start_time: 13.799999999999997
- shape: disc
  radius: 0.3
  position: [3.14, -3.22]
  motion:
    type: orca
    goal: [2.57, 1.34]
    speed: 1.441395227260118
    start_time: 13.799999999999997
- shape: disc
  radius: 0.3
  position: [2.43, -4.16]
  motion:
    type: orca
    goal: [2.72, 2.94]
    speed: 2.2215884817095923
    start_time: 18.60000000000001
- shape: disc
  radius: 0.3
  position: [1.76, 3.8]
  motion:
    type: orca
    goal: [1.11, -1.02]
    speed: 0.8639806726441903
    start_time: 20.60000000000001
- shape: disc
  radius: 0.3
  position: [1.04, 4.06]
  motion:
    type: orca
    goal: [0.83, -0.74]
    speed: 0.8144451200912376
    start_time: 20.60000000000001
- shape: disc
  radius: 0.3
  position: [2.86, -5.31]
  motion:
    type: orca
    goal: [2.35, 2.59]
    speed: 1.6606859344253742
    start_time: 21.0
- shape: disc
  radius: 0.3
  position: [3.24, -3.68]
  motion:
    type: orca
    goal: [3.63, 2.93]
    speed: 1.3839588389149025
    start_time: 21.0
- shape: disc
  radius: 0.3
  position: [1.18, 3.75]
  motion:
    type: orca
    goal: [2.61, -1.41]
    speed: 1.5039202204785076
    start_time: 23.0
- shape: disc
  radius: 0.3
  position: [1.02, -1.18]
  motion:
    type: orca
    goal: [0.17, -2.29]
    speed: 0.6115648527932122
    start_time: 27.0
- shape: disc
  radius: 0.3
  position: [0.7, -0.86]
  motion:
    type: orca
    goal: [0.49, -1.5]
    speed: 0.3086986422223748
    start_time: 27.0
- shape: disc
  radius: 0.3
  position: [2.63, -2.22]
  motion:
    type: orca
    goal: [2.33, -6.47]
    speed: 1.7790545381862735
    start_time: 27.0
- shape: disc
  radius: 0.3
  position: [3.13, -7.14]
  motion:
    type: orca
    goal: [2.36, 2.12]
    speed: 1.941936894919808
    start_time: 31.0
- shape: disc
  radius: 0.3
  position: [3.05, -7.32]
  motion:
    type: orca
    goal: [3.45, -0.05]
    speed: 1.8283843080276911
    start_time: 32.2
- shape: disc
  radius: 0.3
  position: [3.07, -9.21]
  motion:
    type: orca
    goal: [1.98, -0.45]
    speed: 2.0244952315530926
    start_time: 32.2
