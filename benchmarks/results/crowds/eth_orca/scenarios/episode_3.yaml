# biwi_eth, episode 3 (seed 0, reactive orca): t0 = 153.8 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [10.612934323543993, -2.17, 2.216745]
goal: [-0.2271523227926071, 12.21]
dt: 0.1
time_limit: 54.024
seed: 3
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [9.85, 4.8]
  motion:
    type: orca
    goal: [-1.19, 2.66]
    speed: 2.8170942547997955
    start_time: 12.599999999999994
- shape: disc
  radius: 0.3
  position: [-2.66, 4.51]
  motion:
    type: orca
    goal: [11.04, 5.84]
    speed: 2.177910775573814
    start_time: 14.199999999999989
- shape: disc
  radius: 0.3
  position: [-2.31, 5.3]
  motion:
    type: orca
    goal: [10.91, 6.06]
    speed: 2.0792582146953245
    start_time: 14.199999999999989
- shape: disc
  radius: 0.3
  position: [-2.46, 6.05]
  motion:
    type: orca
    goal: [12.52, 5.51]
    speed: 2.3596311952815276
    start_time: 14.199999999999989
- shape: disc
  radius: 0.3
  position: [-2.45, 6.8]
  motion:
    type: orca
    goal: [12.66, 6.2]
    speed: 2.374385518312551
    start_time: 14.199999999999989
- shape: disc
  radius: 0.3
  position: [12.45, 4.92]
  motion:
    type: orca
    goal: [-0.96, 0.92]
    speed: 2.3428753177109596
    start_time: 15.0
- shape: disc
  radius: 0.3
  position: [12.7, 5.68]
  motion:
    type: orca
    goal: [-0.84, 1.71]
    speed: 2.365232598786566
    start_time: 15.0
- shape: disc
  radius: 0.3
  position: [11.93, 5.99]
  motion:
    type: orca
    goal: [-1.65, 2.03]
    speed: 2.377493009439061
    start_time: 15.0
- shape: disc
  radius: 0.3
  position: [12.07, 4.37]
  motion:
    type: orca
    goal: [-3.16, 2.63]
    speed: 2.955898839146584
    start_time: 18.599999999999994
- shape: disc
  radius: 0.3
  position: [-2.19, 5.0]
  motion:
    type: orca
    goal: [12.0, 5.64]
    speed: 2.743691190604706
    start_time: 18.599999999999994
- shape: disc
  radius: 0.3
  position: [-3.78, 5.15]
  motion:
    type: orca
    goal: [11.33, 5.98]
    speed: 2.0009116618597096
    start_time: 19.400000000000006
- shape: disc
  radius: 0.3
  position: [-2.27, 5.91]
  motion:
    type: orca
    goal: [11.69, 5.87]
    speed: 2.927384611005
    start_time: 20.599999999999994
- shape: disc
  radius: 0.3
  position: [-4.98, 5.09]
  motion:
    type: orca
    goal: [12.43, 5.45]
    speed: 2.9051181119231746
    start_time: 23.0
- shape: disc
  radius: 0.3
  position: [-3.79, 6.99]
  motion:
    type: orca
    goal: [11.99, 5.62]
    speed: 2.647889793677111
    start_time: 24.599999999999994
- shape: disc
  radius: 0.3
  position: [11.39, 4.7]
  motion:
    type: orca
    goal: [-1.5, 3.48]
    speed: 2.4947370273127496
    start_time: 30.19999999999999
- shape: disc
  radius: 0.3
  position: [-0.73, 9.29]
  motion:
    type: orca
    goal: [11.67, 5.1]
    speed: 2.2102662351684255
    start_time: 31.400000000000006
- shape: disc
  radius: 0.3
  position: [-0.45, 9.88]
  motion:
    type: orca
    goal: [11.99, 6.24]
    speed: 2.1810938623106586
    start_time: 31.400000000000006
- shape: disc
  radius: 0.3
  position: [12.34, 4.79]
  motion:
    type: orca
    goal: [-4.16, -3.17]
    speed: 2.8004554362422325
    start_time: 34.19999999999999
- shape: disc
  radius: 0.3
  position: [11.99, 5.08]
  motion:
    type: orca
    goal: [-3.89, -0.7]
    speed: 2.7082990377202543
    start_time: 35.0
- shape: disc
  radius: 0.3
  position: [-1.99, 5.65]
  motion:
    type: orca
    goal: [12.14, 4.83]
    speed: 2.542731533709996
    start_time: 35.400000000000006
- shape: disc
  radius: 0.3
  position: [-1.74, 6.64]
  motion:
    type: orca
    goal: [13.03, 5.61]
    speed: 2.6519843744999663
    start_time: 35.400000000000006
- shape: disc
  radius: 0.3
  position: [0.43, 9.54]
  motion:
    type: orca
    goal: [12.31, 5.85]
    speed: 3.1248528552163704
    start_time: 35.400000000000006
- shape: disc
  radius: 0.3
  position: [12.18, 5.35]
  motion:
    type: orca
    goal: [-0.7, 1.82]
    speed: 2.582996282327244
    start_time: 36.19999999999999
- shape: disc
  radius: 0.3
  position: [-1.3, 4.98]
  motion:
    type: orca
    goal: [12.57, 4.81]
    speed: 2.3190963540648557
    start_time: 38.599999999999994
- shape: disc
  radius: 0.3
  position: [-1.39, 5.59]
  motion:
    type: orca
    goal: [12.85, 5.18]
    speed: 2.233917896951511
    start_time: 38.599999999999994
- shape: disc
  radius: 0.3
  position: [-1.99, 7.08]
  motion:
    type: orca
    goal: [12.21, 5.42]
    speed: 2.1049200969530952
    start_time: 38.599999999999994
- shape: disc
  radius: 0.3
  position: [-2.2, 0.33]
  motion:
    type: orca
    goal: [13.45, 4.9]
    speed: 2.9405807215814113
    start_time: 38.599999999999994
- shape: disc
  radius: 0.3
  position: [-2.79, 5.55]
  motion:
    type: orca
    goal: [7.99, 5.75]
    speed: 2.6992226041065295
    start_time: 41.79999999999998
- shape: disc
  radius: 0.3
  position: [12.76, 6.78]
  motion:
    type: orca
    goal: [5.3, 6.53]
    speed: 2.1034666519357303
    start_time: 42.19999999999999
- shape: disc
  radius: 0.3
  position: [12.71, 7.0]
  motion:
    type: orca
    goal: [9.01, 7.28]
    speed: 1.857841314673839
    start_time: 43.79999999999998
- shape: disc
  radius: 0.3
  position: [12.92, 6.28]
  motion:
    type: orca
    goal: [9.06, 6.47]
    speed: 1.9435163295861895
    start_time: 43.79999999999998
- shape: disc
  radius: 0.3
  position: [12.77, 6.74]
  motion:
    type: orca
    goal: [10.55, 7.25]
    speed: 1.926371015712077
    start_time: 44.599999999999994
- shape: disc
  radius: 0.3
  position: [12.72, 6.41]
  motion:
    type: orca
    goal: [10.72, 6.53]
    speed: 2.5045105062433093
    start_time: 45.0
- shape: disc
  radius: 0.3
  position: [3.76, 4.07]
  motion:
    type: orca
    goal: [-1.61, 0.91]
    speed: 2.2364448437709497
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [3.7, 5.02]
  motion:
    type: orca
    goal: [-1.77, 1.6]
    speed: 2.323543112027605
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [3.54, 6.15]
  motion:
    type: orca
    goal: [-2.14, 2.15]
    speed: 2.4916229710646784
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [5.26, 6.57]
  motion:
    type: orca
    goal: [0.2, 2.85]
    speed: 2.2978871840629003
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [5.02, 7.18]
  motion:
    type: orca
    goal: [-0.1, 3.27]
    speed: 2.3483201752982548
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [3.55, 8.86]
  motion:
    type: orca
    goal: [-1.64, 10.84]
    speed: 2.374212847139941
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [-3.07, 4.58]
  motion:
    type: orca
    goal: [13.01, 5.22]
    speed: 2.2593458775727653
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [-3.0, 5.3]
  motion:
    type: orca
    goal: [12.95, 5.87]
    speed: 2.2363811003644183
    start_time: 50.599999999999994
- shape: disc
  radius: 0.3
  position: [-2.12, -0.54]
  motion:
    type: orca
    goal: [11.61, 4.17]
    speed: 2.3204089628937195
    start_time: 52.19999999999999
