# crowds_zara01, episode 5 (seed 0, reactive orca): t0 = 45.3 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [8.320852603960383, 0.62530411445, 1.74164]
goal: [6.464285704724791, 11.3864436051]
dt: 0.1
time_limit: 32.76
seed: 5
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.3219313535600001, 6.922864475235]
  motion:
    type: orca
    goal: [0.193417435746, 6.90824656251]
    speed: 0.23532816772339202
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.1620804232949973, 4.9505798904075]
  motion:
    type: orca
    goal: [0.507641844417, 5.19586249956]
    speed: 1.305451941216546
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.030897325700003, 5.46441443919]
  motion:
    type: orca
    goal: [14.9939553399, 4.54455990614]
    speed: 1.1067722310164312
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.239966764199998, 6.229796416869999]
  motion:
    type: orca
    goal: [0.200783714583, 4.04027174935]
    speed: 1.2075946983744874
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.965808311049997, 2.8789531639424997]
  motion:
    type: orca
    goal: [0.369576732502, 2.80425264663]
    speed: 1.291445778629166
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [13.076407726149997, 3.521186684975]
  motion:
    type: orca
    goal: [0.231511620588, 3.46056709585]
    speed: 1.2808684013090963
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.411248824208, 3.28992533905]
  motion:
    type: orca
    goal: [15.155382079, 3.36939905235]
    speed: 1.4686167534072507
    start_time: 1.0999999999999943
- shape: disc
  radius: 0.3
  position: [15.2267297512, 6.94738676966]
  motion:
    type: orca
    goal: [0.0721895326016, 9.15093270041]
    speed: 1.4157337463704494
    start_time: 6.699999999999996
- shape: disc
  radius: 0.3
  position: [0.117018600952, 4.89348053332]
  motion:
    type: orca
    goal: [14.8552588327, 3.81449957882]
    speed: 1.3240111936164505
    start_time: 16.699999999999996
- shape: disc
  radius: 0.3
  position: [0.119123252048, 5.75575838969]
  motion:
    type: orca
    goal: [14.9640692944, 4.67773207438]
    speed: 1.3311945269548329
    start_time: 16.699999999999996
- shape: disc
  radius: 0.3
  position: [15.0097402232, 4.55935681373]
  motion:
    type: orca
    goal: [0.376943011339, 4.13955422603]
    speed: 1.4700560276561858
    start_time: 17.099999999999994
- shape: disc
  radius: 0.3
  position: [14.6123820962, 3.77774596966]
  motion:
    type: orca
    goal: [0.257188363962, 3.2450572967]
    speed: 1.503410864015208
    start_time: 17.5
- shape: disc
  radius: 0.3
  position: [0.0391465103903, 4.02595216137]
  motion:
    type: orca
    goal: [14.8262146476, 3.79588411444]
    speed: 0.7434853894897846
    start_time: 21.1
- shape: disc
  radius: 0.3
  position: [-0.0164162785508, 4.84216867639]
  motion:
    type: orca
    goal: [14.9148204587, 4.63429599084]
    speed: 0.7288646669674106
    start_time: 21.1
- shape: disc
  radius: 0.3
  position: [0.20814999342, 7.03067903976]
  motion:
    type: orca
    goal: [14.9697518523, 4.4118650575]
    speed: 0.6434438175144529
    start_time: 27.499999999999993
- shape: disc
  radius: 0.3
  position: [0.1683720877, 5.76745271988]
  motion:
    type: orca
    goal: [15.0354169665, 3.42882534248]
    speed: 0.6726795367758471
    start_time: 28.699999999999996
