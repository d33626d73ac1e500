# biwi_hotel, episode 5 (seed 0, reactive orca): t0 = 252.5 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-0.11003783273048251, -9.31, 1.497439]
goal: [0.8173947369347316, 3.3099999999999996]
dt: 0.1
time_limit: 37.962
seed: 5
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [2.72, -5.63]
  motion:
    type: orca
    goal: [3.31, -2.27]
    speed: 1.2423303624985242
    start_time: 0.30000000000001137
- shape: disc
  radius: 0.3
  position: [3.79, -4.9]
  motion:
    type: orca
    goal: [3.99, -1.39]
    speed: 1.7650613320295874
    start_time: 0.30000000000001137
- shape: disc
  radius: 0.3
  position: [2.68, -1.36]
  motion:
    type: orca
    goal: [1.09, 0.55]
    speed: 0.5275643337271274
    start_time: 0.30000000000001137
- shape: disc
  radius: 0.3
  position: [1.86, 0.38]
  motion:
    type: orca
    goal: [2.29, -4.75]
    speed: 1.8421660916589608
    start_time: 14.699999999999989
- shape: disc
  radius: 0.3
  position: [3.7, -2.88]
  motion:
    type: orca
    goal: [3.1, -1.43]
    speed: 0.5644347534928885
    start_time: 15.899999999999977
- shape: disc
  radius: 0.3
  position: [3.59, -4.85]
  motion:
    type: orca
    goal: [0.98, 1.56]
    speed: 1.7554346801057132
    start_time: 15.899999999999977
- shape: disc
  radius: 0.3
  position: [0.3, 1.67]
  motion:
    type: orca
    goal: [-1.39, -3.32]
    speed: 0.8621232223220497
    start_time: 15.899999999999977
- shape: disc
  radius: 0.3
  position: [1.83, 2.08]
  motion:
    type: orca
    goal: [3.48, -9.63]
    speed: 1.7494018201015258
    start_time: 17.899999999999977
- shape: disc
  radius: 0.3
  position: [-1.35, -1.09]
  motion:
    type: orca
    goal: [-1.06, 0.17]
    speed: 0.4442435879624837
    start_time: 18.69999999999999
- shape: disc
  radius: 0.3
  position: [-1.94, 0.5]
  motion:
    type: orca
    goal: [-1.54, 2.21]
    speed: 1.1016790459260026
    start_time: 18.69999999999999
- shape: disc
  radius: 0.3
  position: [3.14, -1.41]
  motion:
    type: orca
    goal: [3.1, -1.62]
    speed: 0.06753532480102499
    start_time: 19.100000000000023
- shape: disc
  radius: 0.3
  position: [3.29, -3.01]
  motion:
    type: orca
    goal: [2.32, -8.87]
    speed: 1.1814278846780366
    start_time: 19.5
- shape: disc
  radius: 0.3
  position: [1.4, -8.32]
  motion:
    type: orca
    goal: [1.28, -8.19]
    speed: 0.08289049205024847
    start_time: 21.100000000000023
- shape: disc
  radius: 0.3
  position: [1.23, -9.32]
  motion:
    type: orca
    goal: [1.31, -9.28]
    speed: 0.015724696118015528
    start_time: 21.100000000000023
- shape: disc
  radius: 0.3
  position: [2.0, 2.07]
  motion:
    type: orca
    goal: [2.98, -9.59]
    speed: 1.7310497663134237
    start_time: 22.30000000000001
- shape: disc
  radius: 0.3
  position: [2.61, 3.32]
  motion:
    type: orca
    goal: [3.03, -8.29]
    speed: 1.6240749543249726
    start_time: 22.30000000000001
- shape: disc
  radius: 0.3
  position: [0.6, -9.34]
  motion:
    type: orca
    goal: [1.51, 3.59]
    speed: 1.311501501925321
    start_time: 23.100000000000023
- shape: disc
  radius: 0.3
  position: [0.09, -9.2]
  motion:
    type: orca
    goal: [0.89, 3.31]
    speed: 1.2627610429912468
    start_time: 23.100000000000023
- shape: disc
  radius: 0.3
  position: [0.01, -6.93]
  motion:
    type: orca
    goal: [-0.24, -6.91]
    speed: 0.06880098621489501
    start_time: 23.100000000000023
- shape: disc
  radius: 0.3
  position: [2.46, 2.98]
  motion:
    type: orca
    goal: [2.53, -9.4]
    speed: 1.4363519139980367
    start_time: 26.30000000000001
- shape: disc
  radius: 0.3
  position: [2.21, -9.27]
  motion:
    type: orca
    goal: [1.68, 1.74]
    speed: 1.5482353334412011
    start_time: 26.30000000000001
- shape: disc
  radius: 0.3
  position: [3.73, -6.76]
  motion:
    type: orca
    goal: [3.67, -6.47]
    speed: 0.4636234134253119
    start_time: 26.69999999999999
- shape: disc
  radius: 0.3
  position: [2.08, -9.65]
  motion:
    type: orca
    goal: [1.27, -0.3]
    speed: 1.8246966597743786
    start_time: 28.30000000000001
- shape: disc
  radius: 0.3
  position: [3.73, -6.03]
  motion:
    type: orca
    goal: [3.53, -0.03]
    speed: 1.3774673473754377
    start_time: 28.30000000000001
- shape: disc
  radius: 0.3
  position: [2.97, -1.62]
  motion:
    type: orca
    goal: [-1.27, -5.29]
    speed: 0.5579307566471667
    start_time: 28.69999999999999
- shape: disc
  radius: 0.3
  position: [-1.94, -9.65]
  motion:
    type: orca
    goal: [-1.83, -8.62]
    speed: 0.37418745109182217
    start_time: 34.69999999999999
- shape: disc
  radius: 0.3
  position: [-1.83, -8.62]
  motion:
    type: orca
    goal: [-1.78, -8.64]
    speed: 0.0566530943890387
    start_time: 37.900000000000034
