# biwi_eth, episode 8 (seed 0, reactive orca): t0 = 222.3 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-6.69, 8.987408662843713, -0.420432]
goal: [13.42, -0.003597274250346061]
dt: 0.1
time_limit: 66.085
seed: 8
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [-0.3050000000000138, 7.1800000000000015]
  motion:
    type: orca
    goal: [-1.23, 7.22]
    speed: 2.0196880169188973
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.17499999999998472, 1.3999999999999921]
  motion:
    type: orca
    goal: [-1.09, 0.73]
    speed: 2.192799703420727
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [5.412500000000019, 4.167500000000002]
  motion:
    type: orca
    goal: [13.25, 4.97]
    speed: 2.6446553226713925
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.2625000000000184, 3.3875000000000033]
  motion:
    type: orca
    goal: [10.71, 5.27]
    speed: 2.6441155092011788
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.10499999999998, 6.685000000000008]
  motion:
    type: orca
    goal: [5.76, 8.12]
    speed: 2.3603377296487023
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.13, 6.5]
  motion:
    type: orca
    goal: [11.31, 6.81]
    speed: 2.1916032943942807
    start_time: 2.5
- shape: disc
  radius: 0.3
  position: [10.73, 5.96]
  motion:
    type: orca
    goal: [-1.6, 9.7]
    speed: 2.3188425595033633
    start_time: 26.900000000000006
- shape: disc
  radius: 0.3
  position: [10.67, 6.71]
  motion:
    type: orca
    goal: [-1.27, 10.4]
    speed: 2.2579197984397843
    start_time: 26.900000000000006
- shape: disc
  radius: 0.3
  position: [-2.46, 5.21]
  motion:
    type: orca
    goal: [12.31, 5.24]
    speed: 2.3316031736940293
    start_time: 31.299999999999983
- shape: disc
  radius: 0.3
  position: [9.9, 6.58]
  motion:
    type: orca
    goal: [-2.33, 3.58]
    speed: 2.9314181153552945
    start_time: 31.299999999999983
- shape: disc
  radius: 0.3
  position: [-2.25, 4.53]
  motion:
    type: orca
    goal: [12.58, 5.08]
    speed: 2.6659182549870515
    start_time: 33.69999999999999
- shape: disc
  radius: 0.3
  position: [-5.19, 6.38]
  motion:
    type: orca
    goal: [11.57, 4.74]
    speed: 2.228213709477686
    start_time: 34.5
- shape: disc
  radius: 0.3
  position: [-5.45, 7.31]
  motion:
    type: orca
    goal: [12.02, 6.08]
    speed: 2.315933331056329
    start_time: 34.5
- shape: disc
  radius: 0.3
  position: [-1.72, 4.83]
  motion:
    type: orca
    goal: [13.11, 4.93]
    speed: 2.9058153197342267
    start_time: 36.89999999999998
- shape: disc
  radius: 0.3
  position: [13.16, 4.09]
  motion:
    type: orca
    goal: [13.2, 3.55]
    speed: 0.6768493185340826
    start_time: 41.30000000000001
- shape: disc
  radius: 0.3
  position: [10.45, 3.88]
  motion:
    type: orca
    goal: [-3.41, -0.17]
    speed: 2.498575305586997
    start_time: 49.69999999999999
- shape: disc
  radius: 0.3
  position: [10.84, 4.88]
  motion:
    type: orca
    goal: [-4.1, 0.5]
    speed: 2.6658550448605833
    start_time: 49.69999999999999
- shape: disc
  radius: 0.3
  position: [11.98, 5.84]
  motion:
    type: orca
    goal: [-4.13, 6.77]
    speed: 2.8886043290671233
    start_time: 50.099999999999966
- shape: disc
  radius: 0.3
  position: [12.27, 5.34]
  motion:
    type: orca
    goal: [-3.14, 2.56]
    speed: 3.034227741447834
    start_time: 50.5
- shape: disc
  radius: 0.3
  position: [-2.27, 11.61]
  motion:
    type: orca
    goal: [13.11, 5.88]
    speed: 2.963810832795795
    start_time: 50.89999999999998
- shape: disc
  radius: 0.3
  position: [-3.17, -1.27]
  motion:
    type: orca
    goal: [12.04, 5.07]
    speed: 2.494482184339641
    start_time: 50.89999999999998
- shape: disc
  radius: 0.3
  position: [12.44, 5.99]
  motion:
    type: orca
    goal: [-3.33, 12.05]
    speed: 2.6981301091173284
    start_time: 51.30000000000001
- shape: disc
  radius: 0.3
  position: [12.77, 5.14]
  motion:
    type: orca
    goal: [-4.0, 3.34]
    speed: 2.5060748828939845
    start_time: 52.5
- shape: disc
  radius: 0.3
  position: [11.95, 5.6]
  motion:
    type: orca
    goal: [-2.86, 7.01]
    speed: 2.492160105499483
    start_time: 53.30000000000001
- shape: disc
  radius: 0.3
  position: [12.58, 4.94]
  motion:
    type: orca
    goal: [-3.64, 5.62]
    speed: 2.7209328980328014
    start_time: 53.30000000000001
- shape: disc
  radius: 0.3
  position: [-3.83, -2.44]
  motion:
    type: orca
    goal: [12.51, 4.87]
    speed: 2.7316218544042634
    start_time: 54.5
- shape: disc
  radius: 0.3
  position: [-3.48, 11.52]
  motion:
    type: orca
    goal: [12.7, 5.68]
    speed: 3.149619442068527
    start_time: 56.5
- shape: disc
  radius: 0.3
  position: [-5.15, 4.12]
  motion:
    type: orca
    goal: [12.37, 5.33]
    speed: 2.4490077266532273
    start_time: 56.89999999999998
- shape: disc
  radius: 0.3
  position: [-4.93, 5.21]
  motion:
    type: orca
    goal: [11.72, 4.44]
    speed: 2.3646774070556873
    start_time: 56.89999999999998
- shape: disc
  radius: 0.3
  position: [-2.13, 4.6]
  motion:
    type: orca
    goal: [12.23, 5.43]
    speed: 3.27548917180889
    start_time: 61.69999999999999
