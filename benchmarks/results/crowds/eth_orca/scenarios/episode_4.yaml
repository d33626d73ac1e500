# biwi_eth, episode 4 (seed 0, reactive orca): t0 = 342.2 s in the recording; times below count from t0.
map: biwi_eth_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-6.69, 1.1171626204060812, 0.129453]
goal: [13.42, 3.73509804636008]
dt: 0.1
time_limit: 60.839
seed: 4
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [-2.5549999999999935, 7.924999999999979]
  motion:
    type: orca
    goal: [-3.96, 7.92]
    speed: 0.6302545005528106
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.02000000000008, 5.669999999999992]
  motion:
    type: orca
    goal: [13.06, 5.59]
    speed: 2.712402971624028
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.645000000000071, 5.934999999999981]
  motion:
    type: orca
    goal: [12.3, 4.95]
    speed: 2.463908454099808
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.280000000000067, 6.9299999999999855]
  motion:
    type: orca
    goal: [11.79, 5.96]
    speed: 2.3530566903931587
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.490000000000067, 7.469999999999985]
  motion:
    type: orca
    goal: [12.22, 6.55]
    speed: 2.395544267097751
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [-1.5350000000001442, 1.019999999999892]
  motion:
    type: orca
    goal: [-4.58, -1.35]
    speed: 5.375942170687194
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [4.3450000000000735, 4.955000000000008]
  motion:
    type: orca
    goal: [10.73, 5.55]
    speed: 2.6147615580530563
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.495000000000085, 3.2600000000000113]
  motion:
    type: orca
    goal: [13.31, 5.34]
    speed: 2.8787568626098836
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [9.83, 7.07]
  motion:
    type: orca
    goal: [0.03, 8.91]
    speed: 2.5550949046763076
    start_time: 6.199999999999989
- shape: disc
  radius: 0.3
  position: [9.74, 7.75]
  motion:
    type: orca
    goal: [0.53, 9.5]
    speed: 2.4345232467420925
    start_time: 6.199999999999989
- shape: disc
  radius: 0.3
  position: [0.46, 4.97]
  motion:
    type: orca
    goal: [12.44, 6.02]
    speed: 2.5412921552787724
    start_time: 12.199999999999989
- shape: disc
  radius: 0.3
  position: [12.71, 4.95]
  motion:
    type: orca
    goal: [-4.6, -1.81]
    speed: 2.2823535734773848
    start_time: 13.399999999999977
- shape: disc
  radius: 0.3
  position: [13.43, 5.21]
  motion:
    type: orca
    goal: [-3.59, -0.24]
    speed: 2.1625491281324325
    start_time: 13.799999999999955
- shape: disc
  radius: 0.3
  position: [12.43, 6.04]
  motion:
    type: orca
    goal: [-4.47, 0.28]
    speed: 2.2810743327419547
    start_time: 14.199999999999989
- shape: disc
  radius: 0.3
  position: [12.76, 6.28]
  motion:
    type: orca
    goal: [-2.62, 11.08]
    speed: 2.4032000304386356
    start_time: 14.999999999999943
- shape: disc
  radius: 0.3
  position: [-1.31, 4.48]
  motion:
    type: orca
    goal: [11.92, 5.64]
    speed: 3.0262778222085087
    start_time: 15.399999999999977
- shape: disc
  radius: 0.3
  position: [13.26, 5.37]
  motion:
    type: orca
    goal: [-2.34, 0.54]
    speed: 2.293573404407024
    start_time: 15.399999999999977
- shape: disc
  radius: 0.3
  position: [12.01, 6.94]
  motion:
    type: orca
    goal: [-5.84, 6.95]
    speed: 2.885205861126098
    start_time: 16.19999999999999
- shape: disc
  radius: 0.3
  position: [12.87, 5.37]
  motion:
    type: orca
    goal: [-3.23, 3.22]
    speed: 2.391024407933942
    start_time: 16.599999999999966
- shape: disc
  radius: 0.3
  position: [12.86, 4.81]
  motion:
    type: orca
    goal: [-3.08, 2.5]
    speed: 2.373407322102204
    start_time: 16.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.58, 4.48]
  motion:
    type: orca
    goal: [13.77, 5.49]
    speed: 2.945188371223288
    start_time: 17.399999999999977
- shape: disc
  radius: 0.3
  position: [13.12, 4.75]
  motion:
    type: orca
    goal: [-1.09, 0.97]
    speed: 2.842418247414467
    start_time: 17.399999999999977
- shape: disc
  radius: 0.3
  position: [-1.57, 4.84]
  motion:
    type: orca
    goal: [12.91, 5.28]
    speed: 3.023538185361198
    start_time: 18.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.81, 5.16]
  motion:
    type: orca
    goal: [13.6, 4.99]
    speed: 2.7425971949923516
    start_time: 19.799999999999955
- shape: disc
  radius: 0.3
  position: [-3.33, 4.78]
  motion:
    type: orca
    goal: [14.42, 5.44]
    speed: 2.978551011088138
    start_time: 20.999999999999943
- shape: disc
  radius: 0.3
  position: [-3.41, -1.97]
  motion:
    type: orca
    goal: [13.32, 5.31]
    speed: 3.11535781311832
    start_time: 21.399999999999977
- shape: disc
  radius: 0.3
  position: [-3.15, 5.55]
  motion:
    type: orca
    goal: [12.79, 5.58]
    speed: 2.515215493501695
    start_time: 22.19999999999999
- shape: disc
  radius: 0.3
  position: [-3.28, 4.75]
  motion:
    type: orca
    goal: [13.68, 5.26]
    speed: 2.6579019795368057
    start_time: 22.19999999999999
- shape: disc
  radius: 0.3
  position: [12.68, 6.64]
  motion:
    type: orca
    goal: [-3.61, 7.14]
    speed: 2.580370819500184
    start_time: 25.799999999999955
- shape: disc
  radius: 0.3
  position: [12.89, 6.34]
  motion:
    type: orca
    goal: [-4.07, 6.45]
    speed: 2.849768980806561
    start_time: 26.19999999999999
- shape: disc
  radius: 0.3
  position: [13.32, 5.77]
  motion:
    type: orca
    goal: [-4.26, 7.54]
    speed: 2.970194238758823
    start_time: 26.19999999999999
- shape: disc
  radius: 0.3
  position: [10.78, 6.43]
  motion:
    type: orca
    goal: [-2.22, -0.28]
    speed: 2.64118202006444
    start_time: 29.799999999999955
- shape: disc
  radius: 0.3
  position: [-4.26, 8.11]
  motion:
    type: orca
    goal: [-2.62, 9.95]
    speed: 0.5186652686510812
    start_time: 29.799999999999955
- shape: disc
  radius: 0.3
  position: [-6.49, 5.93]
  motion:
    type: orca
    goal: [12.52, 6.05]
    speed: 2.9851369053891754
    start_time: 29.799999999999955
- shape: disc
  radius: 0.3
  position: [-6.57, 4.94]
  motion:
    type: orca
    goal: [12.67, 5.2]
    speed: 3.021483565379239
    start_time: 29.799999999999955
- shape: disc
  radius: 0.3
  position: [-2.37, 4.43]
  motion:
    type: orca
    goal: [13.57, 4.79]
    speed: 2.8689523662074374
    start_time: 33.799999999999955
- shape: disc
  radius: 0.3
  position: [12.45, 4.75]
  motion:
    type: orca
    goal: [-3.16, 0.42]
    speed: 3.145449300272869
    start_time: 33.799999999999955
- shape: disc
  radius: 0.3
  position: [-2.45, 0.24]
  motion:
    type: orca
    goal: [13.5, 5.21]
    speed: 2.8484484953167324
    start_time: 34.599999999999966
- shape: disc
  radius: 0.3
  position: [-3.28, -2.0]
  motion:
    type: orca
    goal: [13.03, 5.0]
    speed: 3.2989986975210224
    start_time: 37.799999999999955
- shape: disc
  radius: 0.3
  position: [-0.71, 5.6]
  motion:
    type: orca
    goal: [12.72, 5.52]
    speed: 2.7998753237580334
    start_time: 38.99999999999994
- shape: disc
  radius: 0.3
  position: [-1.46, 6.86]
  motion:
    type: orca
    goal: [11.38, 5.91]
    speed: 2.6965590518306235
    start_time: 38.99999999999994
- shape: disc
  radius: 0.3
  position: [12.81, 6.56]
  motion:
    type: orca
    goal: [-0.83, 7.11]
    speed: 2.873234234777131
    start_time: 42.599999999999966
- shape: disc
  radius: 0.3
  position: [1.07, 6.45]
  motion:
    type: orca
    goal: [13.48, 5.38]
    speed: 3.124733678569359
    start_time: 42.99999999999994
- shape: disc
  radius: 0.3
  position: [0.95, 7.09]
  motion:
    type: orca
    goal: [13.48, 6.13]
    speed: 3.143042818122815
    start_time: 42.99999999999994
- shape: disc
  radius: 0.3
  position: [1.76, 2.48]
  motion:
    type: orca
    goal: [13.1, 5.24]
    speed: 2.9253908190714535
    start_time: 44.99999999999994
- shape: disc
  radius: 0.3
  position: [-3.11, 5.32]
  motion:
    type: orca
    goal: [13.18, 5.24]
    speed: 1.4863842315647584
    start_time: 44.99999999999994
- shape: disc
  radius: 0.3
  position: [-3.38, 4.31]
  motion:
    type: orca
    goal: [13.53, 5.0]
    speed: 1.4738643356153103
    start_time: 44.99999999999994
- shape: disc
  radius: 0.3
  position: [12.66, 6.61]
  motion:
    type: orca
    goal: [-2.96, 0.51]
    speed: 2.7520448495847156
    start_time: 47.799999999999955
- shape: disc
  radius: 0.3
  position: [0.08, 9.05]
  motion:
    type: orca
    goal: [12.99, 6.22]
    speed: 3.0092912039196995
    start_time: 48.99999999999994
- shape: disc
  radius: 0.3
  position: [-2.62, -0.32]
  motion:
    type: orca
    goal: [-1.67, 1.2]
    speed: 0.8809536346944037
    start_time: 50.99999999999994
- shape: disc
  radius: 0.3
  position: [-3.15, 0.11]
  motion:
    type: orca
    goal: [-3.17, 2.78]
    speed: 1.2524010922115025
    start_time: 50.99999999999994
- shape: disc
  radius: 0.3
  position: [12.83, 5.79]
  motion:
    type: orca
    goal: [0.15, 3.78]
    speed: 2.2455485363723278
    start_time: 52.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.38, 7.43]
  motion:
    type: orca
    goal: [13.94, 6.24]
    speed: 2.152111339397377
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.36, 6.64]
  motion:
    type: orca
    goal: [12.86, 4.03]
    speed: 0.8284696527012398
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.57, 5.57]
  motion:
    type: orca
    goal: [13.43, 5.4]
    speed: 1.9854023109840102
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.36, 4.73]
  motion:
    type: orca
    goal: [13.46, 5.1]
    speed: 2.1865840665563656
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-1.38, 8.19]
  motion:
    type: orca
    goal: [13.98, 5.64]
    speed: 3.2586468743747337
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-0.92, 9.05]
  motion:
    type: orca
    goal: [13.9, 6.27]
    speed: 3.1477178964760224
    start_time: 54.599999999999966
- shape: disc
  radius: 0.3
  position: [-2.56, 5.74]
  motion:
    type: orca
    goal: [12.82, 6.72]
    speed: 2.81143960632545
    start_time: 54.99999999999994
- shape: disc
  radius: 0.3
  position: [-2.59, 5.75]
  motion:
    type: orca
    goal: [13.49, 6.73]
    speed: 2.889876750487788
    start_time: 56.599999999999966
