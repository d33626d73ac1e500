# biwi_eth, episode 0 (seed 0, reactive orca): t0 = 371.7 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-1.2645891862085685, -2.17, 1.880489]
goal: [-5.866022433643125, 12.21]
dt: 0.1
time_limit: 45.295
seed: 0
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [2.912499999999924, 7.5150000000000015]
  motion:
    type: orca
    goal: [-3.61, 7.14]
    speed: 2.580370819500184
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.577499999999917, 6.180000000000006]
  motion:
    type: orca
    goal: [-4.07, 6.45]
    speed: 2.849768980806561
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.7624999999999154, 7.014999999999998]
  motion:
    type: orca
    goal: [-4.26, 7.54]
    speed: 2.970194238758823
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [10.78, 6.43]
  motion:
    type: orca
    goal: [-2.22, -0.28]
    speed: 2.64118202006444
    start_time: 0.2999999999999545
- shape: disc
  radius: 0.3
  position: [-4.26, 8.11]
  motion:
    type: orca
    goal: [-2.62, 9.95]
    speed: 0.5186652686510812
    start_time: 0.2999999999999545
- shape: disc
  radius: 0.3
  position: [-6.49, 5.93]
  motion:
    type: orca
    goal: [12.52, 6.05]
    speed: 2.9851369053891754
    start_time: 0.2999999999999545
- shape: disc
  radius: 0.3
  position: [-6.57, 4.94]
  motion:
    type: orca
    goal: [12.67, 5.2]
    speed: 3.021483565379239
    start_time: 0.2999999999999545
- shape: disc
  radius: 0.3
  position: [-2.37, 4.43]
  motion:
    type: orca
    goal: [13.57, 4.79]
    speed: 2.8689523662074374
    start_time: 4.2999999999999545
- shape: disc
  radius: 0.3
  position: [12.45, 4.75]
  motion:
    type: orca
    goal: [-3.16, 0.42]
    speed: 3.145449300272869
    start_time: 4.2999999999999545
- shape: disc
  radius: 0.3
  position: [-2.45, 0.24]
  motion:
    type: orca
    goal: [13.5, 5.21]
    speed: 2.8484484953167324
    start_time: 5.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.28, -2.0]
  motion:
    type: orca
    goal: [13.03, 5.0]
    speed: 3.2989986975210224
    start_time: 8.299999999999955
- shape: disc
  radius: 0.3
  position: [-0.71, 5.6]
  motion:
    type: orca
    goal: [12.72, 5.52]
    speed: 2.7998753237580334
    start_time: 9.499999999999943
- shape: disc
  radius: 0.3
  position: [-1.46, 6.86]
  motion:
    type: orca
    goal: [11.38, 5.91]
    speed: 2.6965590518306235
    start_time: 9.499999999999943
- shape: disc
  radius: 0.3
  position: [12.81, 6.56]
  motion:
    type: orca
    goal: [-0.83, 7.11]
    speed: 2.873234234777131
    start_time: 13.099999999999966
- shape: disc
  radius: 0.3
  position: [1.07, 6.45]
  motion:
    type: orca
    goal: [13.48, 5.38]
    speed: 3.124733678569359
    start_time: 13.499999999999943
- shape: disc
  radius: 0.3
  position: [0.95, 7.09]
  motion:
    type: orca
    goal: [13.48, 6.13]
    speed: 3.143042818122815
    start_time: 13.499999999999943
- shape: disc
  radius: 0.3
  position: [1.76, 2.48]
  motion:
    type: orca
    goal: [13.1, 5.24]
    speed: 2.9253908190714535
    start_time: 15.499999999999943
- shape: disc
  radius: 0.3
  position: [-3.11, 5.32]
  motion:
    type: orca
    goal: [13.18, 5.24]
    speed: 1.4863842315647584
    start_time: 15.499999999999943
- shape: disc
  radius: 0.3
  position: [-3.38, 4.31]
  motion:
    type: orca
    goal: [13.53, 5.0]
    speed: 1.4738643356153103
    start_time: 15.499999999999943
- shape: disc
  radius: 0.3
  position: [12.66, 6.61]
  motion:
    type: orca
    goal: [-2.96, 0.51]
    speed: 2.7520448495847156
    start_time: 18.299999999999955
- shape: disc
  radius: 0.3
  position: [0.08, 9.05]
  motion:
    type: orca
    goal: [12.99, 6.22]
    speed: 3.0092912039196995
    start_time: 19.499999999999943
- shape: disc
  radius: 0.3
  position: [-2.62, -0.32]
  motion:
    type: orca
    goal: [-1.67, 1.2]
    speed: 0.8809536346944037
    start_time: 21.499999999999943
- shape: disc
  radius: 0.3
  position: [-3.15, 0.11]
  motion:
    type: orca
    goal: [-3.17, 2.78]
    speed: 1.2524010922115025
    start_time: 21.499999999999943
- shape: disc
  radius: 0.3
  position: [12.83, 5.79]
  motion:
    type: orca
    goal: [0.15, 3.78]
    speed: 2.2455485363723278
    start_time: 23.099999999999966
- shape: disc
  radius: 0.3
  position: [-1.38, 7.43]
  motion:
    type: orca
    goal: [13.94, 6.24]
    speed: 2.152111339397377
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-2.36, 6.64]
  motion:
    type: orca
    goal: [12.86, 4.03]
    speed: 0.8284696527012398
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-1.57, 5.57]
  motion:
    type: orca
    goal: [13.43, 5.4]
    speed: 1.9854023109840102
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-1.36, 4.73]
  motion:
    type: orca
    goal: [13.46, 5.1]
    speed: 2.1865840665563656
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-1.38, 8.19]
  motion:
    type: orca
    goal: [13.98, 5.64]
    speed: 3.2586468743747337
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-0.92, 9.05]
  motion:
    type: orca
    goal: [13.9, 6.27]
    speed: 3.1477178964760224
    start_time: 25.099999999999966
- shape: disc
  radius: 0.3
  position: [-2.56, 5.74]
  motion:
    type: orca
    goal: [12.82, 6.72]
    speed: 2.81143960632545
    start_time: 25.499999999999943
- shape: disc
  radius: 0.3
  position: [-2.59, 5.75]
  motion:
    type: orca
    goal: [13.49, 6.73]
    speed: 2.889876750487788
    start_time: 27.099999999999966
- shape: disc
  radius: 0.3
  position: [4.12, 6.31]
  motion:
    type: orca
    goal: [13.23, 6.08]
    speed: 2.308005459304012
    start_time: 32.299999999999955
- shape: disc
  radius: 0.3
  position: [3.96, 5.35]
  motion:
    type: orca
    goal: [13.63, 5.39]
    speed: 2.427115730029815
    start_time: 32.299999999999955
- shape: disc
  radius: 0.3
  position: [2.31, 4.06]
  motion:
    type: orca
    goal: [13.41, 5.12]
    speed: 1.6195242505100902
    start_time: 32.299999999999955
- shape: disc
  radius: 0.3
  position: [2.11, 4.96]
  motion:
    type: orca
    goal: [13.44, 5.8]
    speed: 1.811763750964887
    start_time: 32.299999999999955
- shape: disc
  radius: 0.3
  position: [2.6, 5.47]
  motion:
    type: orca
    goal: [13.13, 5.87]
    speed: 2.0404092434791847
    start_time: 32.299999999999955
- shape: disc
  radius: 0.3
  position: [12.87, 7.34]
  motion:
    type: orca
    goal: [-1.88, 3.17]
    speed: 2.2277008136371554
    start_time: 36.299999999999955
- shape: disc
  radius: 0.3
  position: [2.92, 6.64]
  motion:
    type: orca
    goal: [13.7, 5.67]
    speed: 2.4704917855208555
    start_time: 36.299999999999955
- shape: disc
  radius: 0.3
  position: [2.39, 5.77]
  motion:
    type: orca
    goal: [13.62, 5.37]
    speed: 1.8853692121737315
    start_time: 36.299999999999955
- shape: disc
  radius: 0.3
  position: [2.61, 5.05]
  motion:
    type: orca
    goal: [13.54, 5.0]
    speed: 2.2818484579363925
    start_time: 36.299999999999955
- shape: disc
  radius: 0.3
  position: [0.54, 5.08]
  motion:
    type: orca
    goal: [13.45, 5.7]
    speed: 2.1643538329522207
    start_time: 37.099999999999966
- shape: disc
  radius: 0.3
  position: [13.59, 6.31]
  motion:
    type: orca
    goal: [-0.29, 2.64]
    speed: 2.397316209409166
    start_time: 37.099999999999966
- shape: disc
  radius: 0.3
  position: [12.51, 7.19]
  motion:
    type: orca
    goal: [-0.76, 3.35]
    speed: 2.2708870474790075
    start_time: 37.099999999999966
- shape: disc
  radius: 0.3
  position: [12.62, 6.95]
  motion:
    type: orca
    goal: [-7.58, 4.44]
    speed: 2.339113174945995
    start_time: 38.299999999999955
- shape: disc
  radius: 0.3
  position: [-1.72, 7.41]
  motion:
    type: orca
    goal: [13.77, 6.59]
    speed: 2.0926873747088415
    start_time: 38.299999999999955
- shape: disc
  radius: 0.3
  position: [-2.22, 6.66]
  motion:
    type: orca
    goal: [13.89, 6.52]
    speed: 1.9463273331857416
    start_time: 38.299999999999955
- shape: disc
  radius: 0.3
  position: [12.23, 6.63]
  motion:
    type: orca
    goal: [-7.69, 3.69]
    speed: 2.4272952922861357
    start_time: 38.69999999999999
- shape: disc
  radius: 0.3
  position: [12.7, 7.0]
  motion:
    type: orca
    goal: [-5.76, 4.6]
    speed: 2.5016483852125133
    start_time: 39.49999999999994
- shape: disc
  radius: 0.3
  position: [13.43, 6.56]
  motion:
    type: orca
    goal: [-6.0, 3.41]
    speed: 2.7821379101890176
    start_time: 39.89999999999998
- shape: disc
  radius: 0.3
  position: [-1.98, 5.1]
  motion:
    type: orca
    goal: [12.62, 5.96]
    speed: 1.678310452148354
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-2.16, 5.98]
  motion:
    type: orca
    goal: [12.82, 6.46]
    speed: 1.7413699838224659
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-2.07, 1.9]
  motion:
    type: orca
    goal: [12.95, 4.77]
    speed: 1.9321593073000394
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-1.85, 2.67]
  motion:
    type: orca
    goal: [13.41, 4.79]
    speed: 2.273073212945408
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-2.0, 3.25]
  motion:
    type: orca
    goal: [12.9, 5.6]
    speed: 1.6613217326140652
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-1.38, 3.89]
  motion:
    type: orca
    goal: [13.41, 6.07]
    speed: 1.8996329333699706
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [0.1, 3.41]
  motion:
    type: orca
    goal: [13.2, 5.03]
    speed: 2.366534985998278
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-0.92, 1.99]
  motion:
    type: orca
    goal: [13.32, 4.79]
    speed: 2.4318154609309572
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [-2.43, 4.2]
  motion:
    type: orca
    goal: [13.37, 5.38]
    speed: 3.329670560020698
    start_time: 40.299999999999955
- shape: disc
  radius: 0.3
  position: [13.18, 6.25]
  motion:
    type: orca
    goal: [-1.18, 4.74]
    speed: 2.44356914728473
    start_time: 41.099999999999966
- shape: disc
  radius: 0.3
  position: [12.96, 6.42]
  motion:
    type: orca
    goal: [2.57, 4.4]
    speed: 1.4861169349966188
    start_time: 42.299999999999955
- shape: disc
  radius: 0.3
  position: [-3.3, 5.59]
  motion:
    type: orca
    goal: [11.84, 5.63]
    speed: 2.3631876812685837
    start_time: 42.69999999999999
- shape: disc
  radius: 0.3
  position: [12.83, 7.07]
  motion:
    type: orca
    goal: [2.73, 5.27]
    speed: 1.6345176345660075
    start_time: 43.099999999999966
- shape: disc
  radius: 0.3
  position: [12.96, 6.32]
  motion:
    type: orca
    goal: [3.28, 6.6]
    speed: 1.6782852585714305
    start_time: 43.49999999999994
- shape: disc
  radius: 0.3
  position: [-3.05, 5.29]
  motion:
    type: orca
    goal: [11.59, 7.0]
    speed: 2.5282144655292607
    start_time: 43.49999999999994
- shape: disc
  radius: 0.3
  position: [12.51, 6.17]
  motion:
    type: orca
    goal: [1.31, 2.46]
    speed: 2.31666700724715
    start_time: 44.299999999999955
- shape: disc
  radius: 0.3
  position: [13.07, 6.21]
  motion:
    type: orca
    goal: [4.02, 5.24]
    speed: 2.103312298307525
    start_time: 45.099999999999966
