# crowds_zara01, episode 2 (seed 0, reactive orca): t0 = 37.7 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [6.341700192767094, 0.62530411445, 1.324236]
goal: [9.050074160717891, 11.3864436051]
dt: 0.1
time_limit: 33.29
seed: 2
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.453419430795, 7.6162308583575]
  motion:
    type: orca
    goal: [0.193417435746, 6.90824656251]
    speed: 0.23532816772339202
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.515282775475002, 5.094432084679999]
  motion:
    type: orca
    goal: [14.7914879045, 4.43215114048]
    speed: 0.69519518177685
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [10.970651688075002, 4.755117514437499]
  motion:
    type: orca
    goal: [15.0926634764, 3.8316830844]
    speed: 0.7202075013975467
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [9.587317138772502, 6.1731743793875]
  motion:
    type: orca
    goal: [15.2740844009, 4.62427227925]
    speed: 0.8551495921796487
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.847000756624999, 7.753102253487499]
  motion:
    type: orca
    goal: [0.507641844417, 5.19586249956]
    speed: 1.305451941216546
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.3655225996375018, 6.6627849585]
  motion:
    type: orca
    goal: [14.9939553399, 4.54455990614]
    speed: 1.1067722310164312
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.8630460418, 6.60514861687]
  motion:
    type: orca
    goal: [0.200783714583, 4.04027174935]
    speed: 1.2075946983744874
    start_time: 5.5
- shape: disc
  radius: 0.3
  position: [15.3130204461, 2.90854697911]
  motion:
    type: orca
    goal: [0.369576732502, 2.80425264663]
    speed: 1.291445778629166
    start_time: 5.899999999999999
- shape: disc
  radius: 0.3
  position: [15.0482553382, 3.43670111587]
  motion:
    type: orca
    goal: [0.231511620588, 3.46056709585]
    speed: 1.2808684013090963
    start_time: 6.299999999999997
- shape: disc
  radius: 0.3
  position: [0.411248824208, 3.28992533905]
  motion:
    type: orca
    goal: [15.155382079, 3.36939905235]
    speed: 1.4686167534072507
    start_time: 8.699999999999996
- shape: disc
  radius: 0.3
  position: [15.2267297512, 6.94738676966]
  motion:
    type: orca
    goal: [0.0721895326016, 9.15093270041]
    speed: 1.4157337463704494
    start_time: 14.299999999999997
- shape: disc
  radius: 0.3
  position: [0.117018600952, 4.89348053332]
  motion:
    type: orca
    goal: [14.8552588327, 3.81449957882]
    speed: 1.3240111936164505
    start_time: 24.299999999999997
- shape: disc
  radius: 0.3
  position: [0.119123252048, 5.75575838969]
  motion:
    type: orca
    goal: [14.9640692944, 4.67773207438]
    speed: 1.3311945269548329
    start_time: 24.299999999999997
- shape: disc
  radius: 0.3
  position: [15.0097402232, 4.55935681373]
  motion:
    type: orca
    goal: [0.376943011339, 4.13955422603]
    speed: 1.4700560276561858
    start_time: 24.699999999999996
- shape: disc
  radius: 0.3
  position: [14.6123820962, 3.77774596966]
  motion:
    type: orca
    goal: [0.257188363962, 3.2450572967]
    speed: 1.503410864015208
    start_time: 25.1
- shape: disc
  radius: 0.3
  position: [0.0391465103903, 4.02595216137]
  motion:
    type: orca
    goal: [14.8262146476, 3.79588411444]
    speed: 0.7434853894897846
    start_time: 28.700000000000003
- shape: disc
  radius: 0.3
  position: [-0.0164162785508, 4.84216867639]
  motion:
    type: orca
    goal: [14.9148204587, 4.63429599084]
    speed: 0.7288646669674106
    start_time: 28.700000000000003
