# crowds_zara01, episode 7 (seed 0, reactive orca): t0 = 275.9 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [11.445007067509708, 0.62530411445, 1.542906]
goal: [11.745217928155128, 11.3864436051]
dt: 0.1
time_limit: 32.296
seed: 7
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [14.324044896025033, 4.323023947062499]
  motion:
    type: orca
    goal: [14.9120844123, 4.29969495164]
    speed: 1.1647050860304793
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.034497521425033, 3.535685267807497]
  motion:
    type: orca
    goal: [15.1808483573, 3.50519647839]
    speed: 1.1884077578607595
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [7.647144525687461, 2.650615400564999]
  motion:
    type: orca
    goal: [0.282865107337, 2.77895470786]
    speed: 1.3796789301771442
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [3.9567440609575297, 4.1607949482025015]
  motion:
    type: orca
    goal: [14.9430227834, 4.51067021458]
    speed: 1.1547996869926231
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [4.154739112837534, 3.262300467232505]
  motion:
    type: orca
    goal: [14.9851158053, 3.62762895564]
    speed: 1.2382200325827117
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.231511620588, 3.17417533619]
  motion:
    type: orca
    goal: [14.9091379008, 3.39350369213]
    speed: 1.3337977658112579
    start_time: 3.2999999999999545
- shape: disc
  radius: 0.3
  position: [-0.0498802309813, 4.26675989928]
  motion:
    type: orca
    goal: [14.684992559, 4.48799753361]
    speed: 1.3365410945518197
    start_time: 3.2999999999999545
- shape: disc
  radius: 0.3
  position: [0.403672080262, 3.90757690071]
  motion:
    type: orca
    goal: [14.9091379008, 4.39659083032]
    speed: 1.3096378678689393
    start_time: 4.5
- shape: disc
  radius: 0.3
  position: [0.148798832505, 3.28586812245]
  motion:
    type: orca
    goal: [15.1574867301, 3.72476349413]
    speed: 1.3059373169040451
    start_time: 4.5
- shape: disc
  radius: 0.3
  position: [14.9893251075, 5.5822527153]
  motion:
    type: orca
    goal: [0.542579052615, 8.72707289612]
    speed: 0.8584530027281311
    start_time: 16.099999999999966
- shape: disc
  radius: 0.3
  position: [14.7700204633, 3.06152791072]
  motion:
    type: orca
    goal: [0.295282548805, 6.52400428497]
    speed: 0.9377538854520591
    start_time: 17.299999999999955
- shape: disc
  radius: 0.3
  position: [14.6708913967, 4.59014392789]
  motion:
    type: orca
    goal: [0.210465109626, 7.04046409155]
    speed: 0.9881346651278341
    start_time: 17.69999999999999
- shape: disc
  radius: 0.3
  position: [14.9975332468, 5.39562075192]
  motion:
    type: orca
    goal: [0.294651153476, 7.92350535049]
    speed: 0.9439084141698012
    start_time: 17.299999999999955
- shape: disc
  radius: 0.3
  position: [14.9219762724, 4.17654649499]
  motion:
    type: orca
    goal: [0.105232554813, 5.58463931329]
    speed: 1.1300836917933093
    start_time: 18.5
- shape: disc
  radius: 0.3
  position: [15.0061623163, 4.22427845493]
  motion:
    type: orca
    goal: [-0.0614558120107, 5.16889394219]
    speed: 1.218171676896269
    start_time: 24.099999999999966
- shape: disc
  radius: 0.3
  position: [0.0810290672058, 3.31307533962]
  motion:
    type: orca
    goal: [14.8167437176, 3.69922689556]
    speed: 1.277083806808541
    start_time: 29.299999999999955
- shape: disc
  radius: 0.3
  position: [15.1311785914, 4.62093104205]
  motion:
    type: orca
    goal: [0.368313941845, 8.95308372645]
    speed: 0.9819129112482756
    start_time: 30.899999999999977
- shape: disc
  radius: 0.3
  position: [14.9324995279, 3.51880008698]
  motion:
    type: orca
    goal: [0.030938371115, 7.79367441944]
    speed: 1.2043790746583427
    start_time: 32.099999999999966
