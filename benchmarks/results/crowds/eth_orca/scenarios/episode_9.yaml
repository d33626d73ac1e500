# biwi_eth, episode 9 (seed 0, reactive orca): t0 = 396.4 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [13.42, 1.2112072707290826, 2.649364]
goal: [-6.69, 11.99527454174091]
dt: 0.1
time_limit: 68.457
seed: 9
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [12.62, 4.76]
  motion:
    type: orca
    goal: [13.18, 5.24]
    speed: 1.4863842315647584
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.25, 3.84]
  motion:
    type: orca
    goal: [13.53, 5.0]
    speed: 1.4738643356153103
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-2.96, 0.51]
  motion:
    type: orca
    goal: [-2.96, 0.51]
    speed: 2.7520448495847156
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.87, 6.15]
  motion:
    type: orca
    goal: [0.15, 3.78]
    speed: 2.2455485363723278
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-1.38, 7.43]
  motion:
    type: orca
    goal: [13.94, 6.24]
    speed: 2.152111339397377
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-2.36, 6.64]
  motion:
    type: orca
    goal: [12.86, 4.03]
    speed: 0.8284696527012398
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-1.57, 5.57]
  motion:
    type: orca
    goal: [13.43, 5.4]
    speed: 1.9854023109840102
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-1.36, 4.73]
  motion:
    type: orca
    goal: [13.46, 5.1]
    speed: 2.1865840665563656
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-1.38, 8.19]
  motion:
    type: orca
    goal: [13.98, 5.64]
    speed: 3.2586468743747337
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-0.92, 9.05]
  motion:
    type: orca
    goal: [13.9, 6.27]
    speed: 3.1477178964760224
    start_time: 0.39999999999997726
- shape: disc
  radius: 0.3
  position: [-2.56, 5.74]
  motion:
    type: orca
    goal: [12.82, 6.72]
    speed: 2.81143960632545
    start_time: 0.7999999999999545
- shape: disc
  radius: 0.3
  position: [-2.59, 5.75]
  motion:
    type: orca
    goal: [13.49, 6.73]
    speed: 2.889876750487788
    start_time: 2.3999999999999773
- shape: disc
  radius: 0.3
  position: [4.12, 6.31]
  motion:
    type: orca
    goal: [13.23, 6.08]
    speed: 2.308005459304012
    start_time: 7.599999999999966
- shape: disc
  radius: 0.3
  position: [3.96, 5.35]
  motion:
    type: orca
    goal: [13.63, 5.39]
    speed: 2.427115730029815
    start_time: 7.599999999999966
- shape: disc
  radius: 0.3
  position: [2.31, 4.06]
  motion:
    type: orca
    goal: [13.41, 5.12]
    speed: 1.6195242505100902
    start_time: 7.599999999999966
- shape: disc
  radius: 0.3
  position: [2.11, 4.96]
  motion:
    type: orca
    goal: [13.44, 5.8]
    speed: 1.811763750964887
    start_time: 7.599999999999966
- shape: disc
  radius: 0.3
  position: [2.6, 5.47]
  motion:
    type: orca
    goal: [13.13, 5.87]
    speed: 2.0404092434791847
    start_time: 7.599999999999966
- shape: disc
  radius: 0.3
  position: [12.87, 7.34]
  motion:
    type: orca
    goal: [-1.88, 3.17]
    speed: 2.2277008136371554
    start_time: 11.599999999999966
- shape: disc
  radius: 0.3
  position: [2.92, 6.64]
  motion:
    type: orca
    goal: [13.7, 5.67]
    speed: 2.4704917855208555
    start_time: 11.599999999999966
- shape: disc
  radius: 0.3
  position: [2.39, 5.77]
  motion:
    type: orca
    goal: [13.62, 5.37]
    speed: 1.8853692121737315
    start_time: 11.599999999999966
- shape: disc
  radius: 0.3
  position: [2.61, 5.05]
  motion:
    type: orca
    goal: [13.54, 5.0]
    speed: 2.2818484579363925
    start_time: 11.599999999999966
- shape: disc
  radius: 0.3
  position: [0.54, 5.08]
  motion:
    type: orca
    goal: [13.45, 5.7]
    speed: 2.1643538329522207
    start_time: 12.399999999999977
- shape: disc
  radius: 0.3
  position: [13.59, 6.31]
  motion:
    type: orca
    goal: [-0.29, 2.64]
    speed: 2.397316209409166
    start_time: 12.399999999999977
- shape: disc
  radius: 0.3
  position: [12.51, 7.19]
  motion:
    type: orca
    goal: [-0.76, 3.35]
    speed: 2.2708870474790075
    start_time: 12.399999999999977
- shape: disc
  radius: 0.3
  position: [12.62, 6.95]
  motion:
    type: orca
    goal: [-7.58, 4.44]
    speed: 2.339113174945995
    start_time: 13.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.72, 7.41]
  motion:
    type: orca
    goal: [13.77, 6.59]
    speed: 2.0926873747088415
    start_time: 13.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.22, 6.66]
  motion:
    type: orca
    goal: [13.89, 6.52]
    speed: 1.9463273331857416
    start_time: 13.599999999999966
- shape: disc
  radius: 0.3
  position: [12.23, 6.63]
  motion:
    type: orca
    goal: [-7.69, 3.69]
    speed: 2.4272952922861357
    start_time: 14.0
- shape: disc
  radius: 0.3
  position: [12.7, 7.0]
  motion:
    type: orca
    goal: [-5.76, 4.6]
    speed: 2.5016483852125133
    start_time: 14.799999999999955
- shape: disc
  radius: 0.3
  position: [13.43, 6.56]
  motion:
    type: orca
    goal: [-6.0, 3.41]
    speed: 2.7821379101890176
    start_time: 15.199999999999989
- shape: disc
  radius: 0.3
  position: [-1.98, 5.1]
  motion:
    type: orca
    goal: [12.62, 5.96]
    speed: 1.678310452148354
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.16, 5.98]
  motion:
    type: orca
    goal: [12.82, 6.46]
    speed: 1.7413699838224659
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.07, 1.9]
  motion:
    type: orca
    goal: [12.95, 4.77]
    speed: 1.9321593073000394
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.85, 2.67]
  motion:
    type: orca
    goal: [13.41, 4.79]
    speed: 2.273073212945408
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.0, 3.25]
  motion:
    type: orca
    goal: [12.9, 5.6]
    speed: 1.6613217326140652
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.38, 3.89]
  motion:
    type: orca
    goal: [13.41, 6.07]
    speed: 1.8996329333699706
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [0.1, 3.41]
  motion:
    type: orca
    goal: [13.2, 5.03]
    speed: 2.366534985998278
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-0.92, 1.99]
  motion:
    type: orca
    goal: [13.32, 4.79]
    speed: 2.4318154609309572
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.43, 4.2]
  motion:
    type: orca
    goal: [13.37, 5.38]
    speed: 3.329670560020698
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [13.18, 6.25]
  motion:
    type: orca
    goal: [-1.18, 4.74]
    speed: 2.44356914728473
    start_time: 16.399999999999977
- shape: disc
  radius: 0.3
  position: [12.96, 6.42]
  motion:
    type: orca
    goal: [2.57, 4.4]
    speed: 1.4861169349966188
    start_time: 17.599999999999966
- shape: disc
  radius: 0.3
  position: [-3.3, 5.59]
  motion:
    type: orca
    goal: [11.84, 5.63]
    speed: 2.3631876812685837
    start_time: 18.0
- shape: disc
  radius: 0.3
  position: [12.83, 7.07]
  motion:
    type: orca
    goal: [2.73, 5.27]
    speed: 1.6345176345660075
    start_time: 18.399999999999977
- shape: disc
  radius: 0.3
  position: [12.96, 6.32]
  motion:
    type: orca
    goal: [3.28, 6.6]
    speed: 1.6782852585714305
    start_time: 18.799999999999955
- shape: disc
  radius: 0.3
  position: [-3.05, 5.29]
  motion:
    type: orca
    goal: [11.59, 7.0]
    speed: 2.5282144655292607
    start_time: 18.799999999999955
- shape: disc
  radius: 0.3
  position: [12.51, 6.17]
  motion:
    type: orca
    goal: [1.31, 2.46]
    speed: 2.31666700724715
    start_time: 19.599999999999966
- shape: disc
  radius: 0.3
  position: [13.07, 6.21]
  motion:
    type: orca
    goal: [4.02, 5.24]
    speed: 2.103312298307525
    start_time: 20.399999999999977
- shape: disc
  radius: 0.3
  position: [13.74, 5.86]
  motion:
    type: orca
    goal: [13.78, 5.86]
    speed: 0.024999999999999113
    start_time: 20.799999999999955
- shape: disc
  radius: 0.3
  position: [-3.93, 5.63]
  motion:
    type: orca
    goal: [5.43, 7.08]
    speed: 2.6445906267503583
    start_time: 21.19999999999999
- shape: disc
  radius: 0.3
  position: [-3.81, 9.19]
  motion:
    type: orca
    goal: [-1.8, 8.98]
    speed: 0.674165505373836
    start_time: 21.19999999999999
- shape: disc
  radius: 0.3
  position: [13.52, 6.18]
  motion:
    type: orca
    goal: [6.2, 5.39]
    speed: 2.0747414927206815
    start_time: 21.19999999999999
- shape: disc
  radius: 0.3
  position: [13.35, 5.73]
  motion:
    type: orca
    goal: [7.41, 6.19]
    speed: 2.1364872743379686
    start_time: 22.0
- shape: disc
  radius: 0.3
  position: [13.8, 6.61]
  motion:
    type: orca
    goal: [13.8, 6.67]
    speed: 0.07499999999999844
    start_time: 22.799999999999955
- shape: disc
  radius: 0.3
  position: [12.95, 4.01]
  motion:
    type: orca
    goal: [13.01, 4.57]
    speed: 0.40945932751052555
    start_time: 23.19999999999999
- shape: disc
  radius: 0.3
  position: [-3.16, 2.26]
  motion:
    type: orca
    goal: [-2.29, 2.58]
    speed: 2.317460895031589
    start_time: 24.399999999999977
- shape: disc
  radius: 0.3
  position: [2.74, 2.62]
  motion:
    type: orca
    goal: [-2.32, -0.3]
    speed: 2.939333015874021
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [1.35, 2.72]
  motion:
    type: orca
    goal: [13.76, 5.71]
    speed: 2.4611289532828597
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [-1.52, 6.1]
  motion:
    type: orca
    goal: [-1.37, 5.91]
    speed: 0.1593781043763631
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [-2.77, 3.78]
  motion:
    type: orca
    goal: [-2.77, 3.83]
    speed: 0.013888888888888876
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [7.87, 4.33]
  motion:
    type: orca
    goal: [12.91, 5.29]
    speed: 1.8380444134292975
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [4.91, 6.78]
  motion:
    type: orca
    goal: [13.4, 5.2]
    speed: 2.4243264397943434
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [5.15, 7.64]
  motion:
    type: orca
    goal: [13.28, 5.88]
    speed: 2.3372836512744435
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [2.96, 7.39]
  motion:
    type: orca
    goal: [12.98, 5.86]
    speed: 2.315341519943074
    start_time: 30.399999999999977
- shape: disc
  radius: 0.3
  position: [12.9, 6.16]
  motion:
    type: orca
    goal: [-1.45, 8.46]
    speed: 1.9435658031190184
    start_time: 31.19999999999999
- shape: disc
  radius: 0.3
  position: [13.38, 5.92]
  motion:
    type: orca
    goal: [-1.06, 7.97]
    speed: 2.0500222906578434
    start_time: 31.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.48, 9.06]
  motion:
    type: orca
    goal: [13.95, 5.67]
    speed: 3.060350144033694
    start_time: 32.39999999999998
- shape: disc
  radius: 0.3
  position: [2.2, 8.37]
  motion:
    type: orca
    goal: [13.31, 5.69]
    speed: 3.247746407320191
    start_time: 34.39999999999998
- shape: disc
  radius: 0.3
  position: [1.47, 6.03]
  motion:
    type: orca
    goal: [14.19, 5.22]
    speed: 2.3215172511724598
    start_time: 34.799999999999955
- shape: disc
  radius: 0.3
  position: [0.51, 6.68]
  motion:
    type: orca
    goal: [12.82, 5.25]
    speed: 2.2403624380164513
    start_time: 34.799999999999955
- shape: disc
  radius: 0.3
  position: [0.52, 7.43]
  motion:
    type: orca
    goal: [12.52, 5.77]
    speed: 2.1812786892416605
    start_time: 34.799999999999955
- shape: disc
  radius: 0.3
  position: [1.31, 7.78]
  motion:
    type: orca
    goal: [13.05, 5.84]
    speed: 2.2994771335456092
    start_time: 34.799999999999955
- shape: disc
  radius: 0.3
  position: [0.84, 7.47]
  motion:
    type: orca
    goal: [13.29, 6.3]
    speed: 2.2413649712635393
    start_time: 36.0
- shape: disc
  radius: 0.3
  position: [0.34, 6.96]
  motion:
    type: orca
    goal: [13.5, 5.36]
    speed: 2.3735757230910344
    start_time: 36.0
- shape: disc
  radius: 0.3
  position: [-0.27, 2.74]
  motion:
    type: orca
    goal: [13.7, 5.3]
    speed: 2.232768007705075
    start_time: 36.0
- shape: disc
  radius: 0.3
  position: [-0.68, 3.47]
  motion:
    type: orca
    goal: [12.87, 6.38]
    speed: 2.172833152178508
    start_time: 36.0
- shape: disc
  radius: 0.3
  position: [-1.71, 10.7]
  motion:
    type: orca
    goal: [12.74, 5.62]
    speed: 2.7644826535962927
    start_time: 37.19999999999999
- shape: disc
  radius: 0.3
  position: [-1.87, 6.4]
  motion:
    type: orca
    goal: [12.92, 5.65]
    speed: 1.6878196767102618
    start_time: 37.599999999999966
- shape: disc
  radius: 0.3
  position: [12.48, 3.54]
  motion:
    type: orca
    goal: [13.91, 4.93]
    speed: 1.2863607548766578
    start_time: 41.599999999999966
- shape: disc
  radius: 0.3
  position: [6.99, 5.34]
  motion:
    type: orca
    goal: [-0.11, 4.8]
    speed: 5.93451238668316
    start_time: 52.0
- shape: disc
  radius: 0.3
  position: [10.18, 4.29]
  motion:
    type: orca
    goal: [-2.32, 7.45]
    speed: 2.0121052087036317
    start_time: 52.0
- shape: disc
  radius: 0.3
  position: [12.0, 4.35]
  motion:
    type: orca
    goal: [-1.29, 0.44]
    speed: 1.7678361634673159
    start_time: 52.0
- shape: disc
  radius: 0.3
  position: [11.16, 4.54]
  motion:
    type: orca
    goal: [-2.25, 1.87]
    speed: 2.0647086289142638
    start_time: 53.19999999999999
- shape: disc
  radius: 0.3
  position: [11.11, 5.18]
  motion:
    type: orca
    goal: [-3.29, 2.54]
    speed: 2.205183132273061
    start_time: 53.19999999999999
- shape: disc
  radius: 0.3
  position: [11.59, 6.21]
  motion:
    type: orca
    goal: [-2.39, 3.24]
    speed: 2.1499285418170775
    start_time: 53.19999999999999
- shape: disc
  radius: 0.3
  position: [13.14, 5.14]
  motion:
    type: orca
    goal: [-1.86, 1.2]
    speed: 2.337784635417867
    start_time: 53.19999999999999
- shape: disc
  radius: 0.3
  position: [-1.54, 0.75]
  motion:
    type: orca
    goal: [13.96, 5.0]
    speed: 2.2510687838872268
    start_time: 54.799999999999955
- shape: disc
  radius: 0.3
  position: [-1.8, 0.98]
  motion:
    type: orca
    goal: [12.65, 5.1]
    speed: 2.242657685229401
    start_time: 54.799999999999955
- shape: disc
  radius: 0.3
  position: [-2.8, 1.84]
  motion:
    type: orca
    goal: [13.39, 5.69]
    speed: 2.2122536594621085
    start_time: 54.799999999999955
- shape: disc
  radius: 0.3
  position: [-3.58, 0.19]
  motion:
    type: orca
    goal: [13.71, 5.9]
    speed: 2.216667304401487
    start_time: 54.799999999999955
- shape: disc
  radius: 0.3
  position: [-2.76, -0.13]
  motion:
    type: orca
    goal: [13.89, 5.4]
    speed: 2.237952271958853
    start_time: 54.799999999999955
- shape: disc
  radius: 0.3
  position: [-4.33, 5.52]
  motion:
    type: orca
    goal: [12.53, 6.17]
    speed: 3.263187536142105
    start_time: 55.19999999999999
- shape: disc
  radius: 0.3
  position: [-4.43, 4.56]
  motion:
    type: orca
    goal: [13.4, 6.59]
    speed: 2.4859940428451788
    start_time: 56.0
- shape: disc
  radius: 0.3
  position: [13.33, 5.77]
  motion:
    type: orca
    goal: [-0.62, 2.09]
    speed: 2.8298534992003277
    start_time: 58.39999999999998
- shape: disc
  radius: 0.3
  position: [11.96, 5.27]
  motion:
    type: orca
    goal: [-0.19, 1.44]
    speed: 2.9773377154086758
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-2.96, 5.37]
  motion:
    type: orca
    goal: [11.12, 4.6]
    speed: 2.2090805620068354
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-4.03, 5.21]
  motion:
    type: orca
    goal: [12.52, 4.8]
    speed: 2.5893753723327313
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-4.14, 5.88]
  motion:
    type: orca
    goal: [11.03, 5.57]
    speed: 2.3758153783243494
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-3.5, 6.64]
  motion:
    type: orca
    goal: [12.19, 5.98]
    speed: 2.4578291786524433
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-3.49, 7.54]
  motion:
    type: orca
    goal: [12.41, 6.54]
    speed: 2.4961364983356167
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [-2.36, 7.3]
  motion:
    type: orca
    goal: [-2.7, 8.17]
    speed: 2.335192711533809
    start_time: 59.19999999999999
- shape: disc
  radius: 0.3
  position: [9.53, 6.24]
  motion:
    type: orca
    goal: [-4.84, -2.62]
    speed: 3.039136904300322
    start_time: 68.0
- shape: disc
  radius: 0.3
  position: [11.65, 6.69]
  motion:
    type: orca
    goal: [-2.23, 0.69]
    speed: 2.72383982348412
    start_time: 68.0
