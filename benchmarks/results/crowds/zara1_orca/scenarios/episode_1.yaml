# crowds_zara01, episode 1 (seed 0, reactive orca): t0 = 19.1 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [11.7689010895093, 11.3864436051, -1.870063]
goal: [8.448731484301616, 0.62530411445]
dt: 0.1
time_limit: 33.785
seed: 1
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.7694327928999996, 7.007409709282499]
  motion:
    type: orca
    goal: [0.193417435746, 6.90824656251]
    speed: 0.23532816772339202
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.1171488018925, 3.3434447991325]
  motion:
    type: orca
    goal: [0.273604642513, 3.50638977739]
    speed: 0.6198103693498428
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [7.320502675544997, 4.884948445487501]
  motion:
    type: orca
    goal: [-0.0869220902753, 6.09704190328]
    speed: 1.2009245177308552
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [7.024904429077498, 4.3445033290375]
  motion:
    type: orca
    goal: [0.283496502666, 5.70826508955]
    speed: 1.28353479294751
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [13.585522826324997, 3.36194093361]
  motion:
    type: orca
    goal: [0.233405806575, 5.76315684348]
    speed: 1.3729472131685159
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [13.993825139024997, 4.076309379102501]
  motion:
    type: orca
    goal: [0.0648232537647, 5.92974138368]
    speed: 1.2515785663227845
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.261397666155, 7.2440409007]
  motion:
    type: orca
    goal: [14.7914879045, 4.43215114048]
    speed: 0.69519518177685
    start_time: 0.5
- shape: disc
  radius: 0.3
  position: [0.218041853572, 6.45622490185]
  motion:
    type: orca
    goal: [15.0926634764, 3.8316830844]
    speed: 0.7202075013975467
    start_time: 1.6999999999999993
- shape: disc
  radius: 0.3
  position: [0.352108128404, 6.93736305807]
  motion:
    type: orca
    goal: [0.0420930219251, 0.0]
    speed: 0.6982109951085528
    start_time: 4.099999999999998
- shape: disc
  radius: 0.3
  position: [0.270868596088, 8.29939453504]
  motion:
    type: orca
    goal: [15.2740844009, 4.62427227925]
    speed: 0.8551495921796487
    start_time: 5.300000000000001
- shape: disc
  radius: 0.3
  position: [0.163531390179, 6.4144594369]
  motion:
    type: orca
    goal: [0.147325576738, 2.33886603719]
    speed: 0.6676890058058816
    start_time: 6.099999999999998
- shape: disc
  radius: 0.3
  position: [13.9965611854, 10.9373013013]
  motion:
    type: orca
    goal: [0.507641844417, 5.19586249956]
    speed: 1.305451941216546
    start_time: 15.299999999999997
- shape: disc
  radius: 0.3
  position: [0.358632546802, 8.73709660771]
  motion:
    type: orca
    goal: [14.9939553399, 4.54455990614]
    speed: 1.1067722310164312
    start_time: 14.899999999999999
- shape: disc
  radius: 0.3
  position: [14.8630460418, 6.60514861687]
  motion:
    type: orca
    goal: [0.200783714583, 4.04027174935]
    speed: 1.2075946983744874
    start_time: 24.1
- shape: disc
  radius: 0.3
  position: [15.3130204461, 2.90854697911]
  motion:
    type: orca
    goal: [0.369576732502, 2.80425264663]
    speed: 1.291445778629166
    start_time: 24.5
- shape: disc
  radius: 0.3
  position: [15.0482553382, 3.43670111587]
  motion:
    type: orca
    goal: [0.231511620588, 3.46056709585]
    speed: 1.2808684013090963
    start_time: 24.9
- shape: disc
  radius: 0.3
  position: [0.411248824208, 3.28992533905]
  motion:
    type: orca
    goal: [15.155382079, 3.36939905235]
    speed: 1.4686167534072507
    start_time: 27.299999999999997
- shape: disc
  radius: 0.3
  position: [15.2267297512, 6.94738676966]
  motion:
    type: orca
    goal: [0.0721895326016, 9.15093270041]
    speed: 1.4157337463704494
    start_time: 32.9
