# biwi_hotel, episode 4 (seed 0, reactive orca): t0 = 305.1 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [2.695202839403283, -9.31, 1.85344]
goal: [-0.9698810379503442, 3.3099999999999996]
dt: 0.1
time_limit: 39.424
seed: 4
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.3275000000000008, 0.5675000000000434]
  motion:
    type: orca
    goal: [1.01, 3.19]
    speed: 1.6620133151107441
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.8875000000000006, 0.5950000000000442]
  motion:
    type: orca
    goal: [1.69, 3.27]
    speed: 1.6630123287558933
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.817500000000001, 0.8700000000000427]
  motion:
    type: orca
    goal: [3.19, 2.91]
    speed: 1.7159220200896252
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.3475000000000006, -2.082499999999948]
  motion:
    type: orca
    goal: [2.35, 0.66]
    speed: 1.73084999651201
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-0.06, 2.33]
  motion:
    type: orca
    goal: [-0.0, 2.32]
    speed: 0.025837718727731475
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.9525000000000023, -0.2125000000000419]
  motion:
    type: orca
    goal: [3.99, -0.79]
    speed: 1.2193594366535987
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.6924999999999994, -1.2050000000000327]
  motion:
    type: orca
    goal: [3.7, -1.83]
    speed: 1.2000049339674148
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.18, -7.98]
  motion:
    type: orca
    goal: [2.18, -1.88]
    speed: 1.5298388865998127
    start_time: 16.899999999999977
- shape: disc
  radius: 0.3
  position: [2.78, -8.31]
  motion:
    type: orca
    goal: [2.89, -2.06]
    speed: 1.5649556373622304
    start_time: 16.899999999999977
- shape: disc
  radius: 0.3
  position: [2.52, -5.1]
  motion:
    type: orca
    goal: [3.02, 0.91]
    speed: 1.5149389258360049
    start_time: 16.899999999999977
- shape: disc
  radius: 0.3
  position: [1.12, 1.03]
  motion:
    type: orca
    goal: [1.21, -5.21]
    speed: 1.7360152164030942
    start_time: 16.899999999999977
- shape: disc
  radius: 0.3
  position: [0.9, 1.86]
  motion:
    type: orca
    goal: [0.94, -0.18]
    speed: 1.027146954811524
    start_time: 18.5
- shape: disc
  radius: 0.3
  position: [-0.55, -0.49]
  motion:
    type: orca
    goal: [-0.56, -0.41]
    speed: 0.03362944921610647
    start_time: 18.5
