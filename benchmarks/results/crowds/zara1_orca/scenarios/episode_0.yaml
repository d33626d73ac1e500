# crowds_zara01, episode 0 (seed 0, reactive orca): t0 = 265.8 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [4.534980695882816, 0.62530411445, 1.852687]
goal: [1.4185246766558763, 11.3864436051]
dt: 0.1
time_limit: 33.61
seed: 0
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [13.19195307135, 3.536938231755]
  motion:
    type: orca
    goal: [15.1856890548, 3.39207173333]
    speed: 1.3174392165369229
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [13.231730977049999, 2.7482869236000003]
  motion:
    type: orca
    goal: [14.6281669794, 2.70234491216]
    speed: 1.318336506754338
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.431968919485001, 5.709577718445001]
  motion:
    type: orca
    goal: [0.175948831647, 5.4108949791]
    speed: 1.0053472658359148
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.770502048314999, 4.786322283255]
  motion:
    type: orca
    goal: [0.315697664438, 4.62785217624]
    speed: 1.0835660226495811
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [9.358436332050001, 5.469366630035]
  motion:
    type: orca
    goal: [0.350845337746, 5.14980115822]
    speed: 1.0556645894027
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [5.479353896545, 6.031649118155]
  motion:
    type: orca
    goal: [14.9659634804, 6.31255170242]
    speed: 1.1593201547519878
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [5.77905621265, 6.695242691260001]
  motion:
    type: orca
    goal: [15.1244437079, 7.04762388554]
    speed: 1.2161761798299333
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [5.434103897975, 4.15626041201]
  motion:
    type: orca
    goal: [14.88851232, 5.45122848525]
    speed: 1.1961723103994792
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.46075806174, 4.62439160915]
  motion:
    type: orca
    goal: [14.9120844123, 4.29969495164]
    speed: 1.1647050860304793
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [2.11128074721, 3.909844168805]
  motion:
    type: orca
    goal: [15.1808483573, 3.50519647839]
    speed: 1.1884077578607595
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.9867995262, 3.72213823633]
  motion:
    type: orca
    goal: [0.282865107337, 2.77895470786]
    speed: 1.3796789301771442
    start_time: 5.0
- shape: disc
  radius: 0.3
  position: [0.708425559, 3.95363824205]
  motion:
    type: orca
    goal: [14.9430227834, 4.51067021458]
    speed: 1.1547996869926231
    start_time: 6.599999999999966
- shape: disc
  radius: 0.3
  position: [0.160374413535, 3.22477121373]
  motion:
    type: orca
    goal: [14.9851158053, 3.62762895564]
    speed: 1.2382200325827117
    start_time: 6.599999999999966
- shape: disc
  radius: 0.3
  position: [0.231511620588, 3.17417533619]
  motion:
    type: orca
    goal: [14.9091379008, 3.39350369213]
    speed: 1.3337977658112579
    start_time: 13.399999999999977
- shape: disc
  radius: 0.3
  position: [-0.0498802309813, 4.26675989928]
  motion:
    type: orca
    goal: [14.684992559, 4.48799753361]
    speed: 1.3365410945518197
    start_time: 13.399999999999977
- shape: disc
  radius: 0.3
  position: [0.403672080262, 3.90757690071]
  motion:
    type: orca
    goal: [14.9091379008, 4.39659083032]
    speed: 1.3096378678689393
    start_time: 14.600000000000023
- shape: disc
  radius: 0.3
  position: [0.148798832505, 3.28586812245]
  motion:
    type: orca
    goal: [15.1574867301, 3.72476349413]
    speed: 1.3059373169040451
    start_time: 14.600000000000023
- shape: disc
  radius: 0.3
  position: [14.9893251075, 5.5822527153]
  motion:
    type: orca
    goal: [0.542579052615, 8.72707289612]
    speed: 0.8584530027281311
    start_time: 26.19999999999999
- shape: disc
  radius: 0.3
  position: [14.7700204633, 3.06152791072]
  motion:
    type: orca
    goal: [0.295282548805, 6.52400428497]
    speed: 0.9377538854520591
    start_time: 27.399999999999977
- shape: disc
  radius: 0.3
  position: [14.6708913967, 4.59014392789]
  motion:
    type: orca
    goal: [0.210465109626, 7.04046409155]
    speed: 0.9881346651278341
    start_time: 27.80000000000001
- shape: disc
  radius: 0.3
  position: [14.9975332468, 5.39562075192]
  motion:
    type: orca
    goal: [0.294651153476, 7.92350535049]
    speed: 0.9439084141698012
    start_time: 27.399999999999977
- shape: disc
  radius: 0.3
  position: [14.9219762724, 4.17654649499]
  motion:
    type: orca
    goal: [0.105232554813, 5.58463931329]
    speed: 1.1300836917933093
    start_time: 28.600000000000023
