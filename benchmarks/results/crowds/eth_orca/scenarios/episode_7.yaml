# biwi_eth, episode 7 (seed 0, reactive orca): t0 = 385.1 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [8.93803356568921, -2.17, 1.539981]
goal: [9.38129354654318, 12.21]
dt: 0.1
time_limit: 43.16
seed: 7
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [-3.27, 8.07]
  motion:
    type: orca
    goal: [-2.62, 9.95]
    speed: 0.5186652686510812
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.217500000000097, 4.3775000000000235]
  motion:
    type: orca
    goal: [13.03, 5.0]
    speed: 3.2989986975210224
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [10.265000000000075, 5.457499999999998]
  motion:
    type: orca
    goal: [12.72, 5.52]
    speed: 2.7998753237580334
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [9.150000000000068, 6.349999999999988]
  motion:
    type: orca
    goal: [11.38, 5.91]
    speed: 2.6965590518306235
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.999999999999924, 6.7850000000000215]
  motion:
    type: orca
    goal: [-0.83, 7.11]
    speed: 2.873234234777131
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.07, 6.45]
  motion:
    type: orca
    goal: [13.48, 5.38]
    speed: 3.124733678569359
    start_time: 0.0999999999999659
- shape: disc
  radius: 0.3
  position: [0.95, 7.09]
  motion:
    type: orca
    goal: [13.48, 6.13]
    speed: 3.143042818122815
    start_time: 0.0999999999999659
- shape: disc
  radius: 0.3
  position: [1.76, 2.48]
  motion:
    type: orca
    goal: [13.1, 5.24]
    speed: 2.9253908190714535
    start_time: 2.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.11, 5.32]
  motion:
    type: orca
    goal: [13.18, 5.24]
    speed: 1.4863842315647584
    start_time: 2.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.38, 4.31]
  motion:
    type: orca
    goal: [13.53, 5.0]
    speed: 1.4738643356153103
    start_time: 2.099999999999966
- shape: disc
  radius: 0.3
  position: [12.66, 6.61]
  motion:
    type: orca
    goal: [-2.96, 0.51]
    speed: 2.7520448495847156
    start_time: 4.899999999999977
- shape: disc
  radius: 0.3
  position: [0.08, 9.05]
  motion:
    type: orca
    goal: [12.99, 6.22]
    speed: 3.0092912039196995
    start_time: 6.099999999999966
- shape: disc
  radius: 0.3
  position: [-2.62, -0.32]
  motion:
    type: orca
    goal: [-1.67, 1.2]
    speed: 0.8809536346944037
    start_time: 8.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.15, 0.11]
  motion:
    type: orca
    goal: [-3.17, 2.78]
    speed: 1.2524010922115025
    start_time: 8.099999999999966
- shape: disc
  radius: 0.3
  position: [12.83, 5.79]
  motion:
    type: orca
    goal: [0.15, 3.78]
    speed: 2.2455485363723278
    start_time: 9.699999999999989
- shape: disc
  radius: 0.3
  position: [-1.38, 7.43]
  motion:
    type: orca
    goal: [13.94, 6.24]
    speed: 2.152111339397377
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-2.36, 6.64]
  motion:
    type: orca
    goal: [12.86, 4.03]
    speed: 0.8284696527012398
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-1.57, 5.57]
  motion:
    type: orca
    goal: [13.43, 5.4]
    speed: 1.9854023109840102
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-1.36, 4.73]
  motion:
    type: orca
    goal: [13.46, 5.1]
    speed: 2.1865840665563656
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-1.38, 8.19]
  motion:
    type: orca
    goal: [13.98, 5.64]
    speed: 3.2586468743747337
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-0.92, 9.05]
  motion:
    type: orca
    goal: [13.9, 6.27]
    speed: 3.1477178964760224
    start_time: 11.699999999999989
- shape: disc
  radius: 0.3
  position: [-2.56, 5.74]
  motion:
    type: orca
    goal: [12.82, 6.72]
    speed: 2.81143960632545
    start_time: 12.099999999999966
- shape: disc
  radius: 0.3
  position: [-2.59, 5.75]
  motion:
    type: orca
    goal: [13.49, 6.73]
    speed: 2.889876750487788
    start_time: 13.699999999999989
- shape: disc
  radius: 0.3
  position: [4.12, 6.31]
  motion:
    type: orca
    goal: [13.23, 6.08]
    speed: 2.308005459304012
    start_time: 18.899999999999977
- shape: disc
  radius: 0.3
  position: [3.96, 5.35]
  motion:
    type: orca
    goal: [13.63, 5.39]
    speed: 2.427115730029815
    start_time: 18.899999999999977
- shape: disc
  radius: 0.3
  position: [2.31, 4.06]
  motion:
    type: orca
    goal: [13.41, 5.12]
    speed: 1.6195242505100902
    start_time: 18.899999999999977
- shape: disc
  radius: 0.3
  position: [2.11, 4.96]
  motion:
    type: orca
    goal: [13.44, 5.8]
    speed: 1.811763750964887
    start_time: 18.899999999999977
- shape: disc
  radius: 0.3
  position: [2.6, 5.47]
  motion:
    type: orca
    goal: [13.13, 5.87]
    speed: 2.0404092434791847
    start_time: 18.899999999999977
- shape: disc
  radius: 0.3
  position: [12.87, 7.34]
  motion:
    type: orca
    goal: [-1.88, 3.17]
    speed: 2.2277008136371554
    start_time: 22.899999999999977
- shape: disc
  radius: 0.3
  position: [2.92, 6.64]
  motion:
    type: orca
    goal: [13.7, 5.67]
    speed: 2.4704917855208555
    start_time: 22.899999999999977
- shape: disc
  radius: 0.3
  position: [2.39, 5.77]
  motion:
    type: orca
    goal: [13.62, 5.37]
    speed: 1.8853692121737315
    start_time: 22.899999999999977
- shape: disc
  radius: 0.3
  position: [2.61, 5.05]
  motion:
    type: orca
    goal: [13.54, 5.0]
    speed: 2.2818484579363925
    start_time: 22.899999999999977
- shape: disc
  radius: 0.3
  position: [0.54, 5.08]
  motion:
    type: orca
    goal: [13.45, 5.7]
    speed: 2.1643538329522207
    start_time: 23.69999999999999
- shape: disc
  radius: 0.3
  position: [13.59, 6.31]
  motion:
    type: orca
    goal: [-0.29, 2.64]
    speed: 2.397316209409166
    start_time: 23.69999999999999
- shape: disc
  radius: 0.3
  position: [12.51, 7.19]
  motion:
    type: orca
    goal: [-0.76, 3.35]
    speed: 2.2708870474790075
    start_time: 23.69999999999999
- shape: disc
  radius: 0.3
  position: [12.62, 6.95]
  motion:
    type: orca
    goal: [-7.58, 4.44]
    speed: 2.339113174945995
    start_time: 24.899999999999977
- shape: disc
  radius: 0.3
  position: [-1.72, 7.41]
  motion:
    type: orca
    goal: [13.77, 6.59]
    speed: 2.0926873747088415
    start_time: 24.899999999999977
- shape: disc
  radius: 0.3
  position: [-2.22, 6.66]
  motion:
    type: orca
    goal: [13.89, 6.52]
    speed: 1.9463273331857416
    start_time: 24.899999999999977
- shape: disc
  radius: 0.3
  position: [12.23, 6.63]
  motion:
    type: orca
    goal: [-7.69, 3.69]
    speed: 2.4272952922861357
    start_time: 25.30000000000001
- shape: disc
  radius: 0.3
  position: [12.7, 7.0]
  motion:
    type: orca
    goal: [-5.76, 4.6]
    speed: 2.5016483852125133
    start_time: 26.099999999999966
- shape: disc
  radius: 0.3
  position: [13.43, 6.56]
  motion:
    type: orca
    goal: [-6.0, 3.41]
    speed: 2.7821379101890176
    start_time: 26.5
- shape: disc
  radius: 0.3
  position: [-1.98, 5.1]
  motion:
    type: orca
    goal: [12.62, 5.96]
    speed: 1.678310452148354
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-2.16, 5.98]
  motion:
    type: orca
    goal: [12.82, 6.46]
    speed: 1.7413699838224659
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-2.07, 1.9]
  motion:
    type: orca
    goal: [12.95, 4.77]
    speed: 1.9321593073000394
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-1.85, 2.67]
  motion:
    type: orca
    goal: [13.41, 4.79]
    speed: 2.273073212945408
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-2.0, 3.25]
  motion:
    type: orca
    goal: [12.9, 5.6]
    speed: 1.6613217326140652
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-1.38, 3.89]
  motion:
    type: orca
    goal: [13.41, 6.07]
    speed: 1.8996329333699706
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [0.1, 3.41]
  motion:
    type: orca
    goal: [13.2, 5.03]
    speed: 2.366534985998278
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-0.92, 1.99]
  motion:
    type: orca
    goal: [13.32, 4.79]
    speed: 2.4318154609309572
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [-2.43, 4.2]
  motion:
    type: orca
    goal: [13.37, 5.38]
    speed: 3.329670560020698
    start_time: 26.899999999999977
- shape: disc
  radius: 0.3
  position: [13.18, 6.25]
  motion:
    type: orca
    goal: [-1.18, 4.74]
    speed: 2.44356914728473
    start_time: 27.69999999999999
- shape: disc
  radius: 0.3
  position: [12.96, 6.42]
  motion:
    type: orca
    goal: [2.57, 4.4]
    speed: 1.4861169349966188
    start_time: 28.899999999999977
- shape: disc
  radius: 0.3
  position: [-3.3, 5.59]
  motion:
    type: orca
    goal: [11.84, 5.63]
    speed: 2.3631876812685837
    start_time: 29.30000000000001
- shape: disc
  radius: 0.3
  position: [12.83, 7.07]
  motion:
    type: orca
    goal: [2.73, 5.27]
    speed: 1.6345176345660075
    start_time: 29.69999999999999
- shape: disc
  radius: 0.3
  position: [12.96, 6.32]
  motion:
    type: orca
    goal: [3.28, 6.6]
    speed: 1.6782852585714305
    start_time: 30.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.05, 5.29]
  motion:
    type: orca
    goal: [11.59, 7.0]
    speed: 2.5282144655292607
    start_time: 30.099999999999966
- shape: disc
  radius: 0.3
  position: [12.51, 6.17]
  motion:
    type: orca
    goal: [1.31, 2.46]
    speed: 2.31666700724715
    start_time: 30.899999999999977
- shape: disc
  radius: 0.3
  position: [13.07, 6.21]
  motion:
    type: orca
    goal: [4.02, 5.24]
    speed: 2.103312298307525
    start_time: 31.69999999999999
- shape: disc
  radius: 0.3
  position: [13.74, 5.86]
  motion:
    type: orca
    goal: [13.78, 5.86]
    speed: 0.024999999999999113
    start_time: 32.099999999999966
- shape: disc
  radius: 0.3
  position: [-3.93, 5.63]
  motion:
    type: orca
    goal: [5.43, 7.08]
    speed: 2.6445906267503583
    start_time: 32.5
- shape: disc
  radius: 0.3
  position: [-3.81, 9.19]
  motion:
    type: orca
    goal: [-1.8, 8.98]
    speed: 0.674165505373836
    start_time: 32.5
- shape: disc
  radius: 0.3
  position: [13.52, 6.18]
  motion:
    type: orca
    goal: [6.2, 5.39]
    speed: 2.0747414927206815
    start_time: 32.5
- shape: disc
  radius: 0.3
  position: [13.35, 5.73]
  motion:
    type: orca
    goal: [7.41, 6.19]
    speed: 2.1364872743379686
    start_time: 33.30000000000001
- shape: disc
  radius: 0.3
  position: [13.8, 6.61]
  motion:
    type: orca
    goal: [13.8, 6.67]
    speed: 0.07499999999999844
    start_time: 34.099999999999966
- shape: disc
  radius: 0.3
  position: [12.95, 4.01]
  motion:
    type: orca
    goal: [13.01, 4.57]
    speed: 0.40945932751052555
    start_time: 34.5
- shape: disc
  radius: 0.3
  position: [-3.16, 2.26]
  motion:
    type: orca
    goal: [-2.29, 2.58]
    speed: 2.317460895031589
    start_time: 35.69999999999999
- shape: disc
  radius: 0.3
  position: [2.74, 2.62]
  motion:
    type: orca
    goal: [-2.32, -0.3]
    speed: 2.939333015874021
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [1.35, 2.72]
  motion:
    type: orca
    goal: [13.76, 5.71]
    speed: 2.4611289532828597
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [-1.52, 6.1]
  motion:
    type: orca
    goal: [-1.37, 5.91]
    speed: 0.1593781043763631
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [-2.77, 3.78]
  motion:
    type: orca
    goal: [-2.77, 3.83]
    speed: 0.013888888888888876
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [7.87, 4.33]
  motion:
    type: orca
    goal: [12.91, 5.29]
    speed: 1.8380444134292975
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [4.91, 6.78]
  motion:
    type: orca
    goal: [13.4, 5.2]
    speed: 2.4243264397943434
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [5.15, 7.64]
  motion:
    type: orca
    goal: [13.28, 5.88]
    speed: 2.3372836512744435
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [2.96, 7.39]
  motion:
    type: orca
    goal: [12.98, 5.86]
    speed: 2.315341519943074
    start_time: 41.69999999999999
- shape: disc
  radius: 0.3
  position: [12.9, 6.16]
  motion:
    type: orca
    goal: [-1.45, 8.46]
    speed: 1.9435658031190184
    start_time: 42.5
- shape: disc
  radius: 0.3
  position: [13.38, 5.92]
  motion:
    type: orca
    goal: [-1.06, 7.97]
    speed: 2.0500222906578434
    start_time: 42.89999999999998
