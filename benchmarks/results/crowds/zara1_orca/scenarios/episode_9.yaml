# crowds_zara01, episode 9 (seed 0, reactive orca): t0 = 288.9 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [14.4805506734, 3.1555991830950374, 2.606692]
goal: [0.860461632318, 11.225755802004045]
dt: 0.1
time_limit: 47.494
seed: 9
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [13.023423134825036, 4.019031027177496]
  motion:
    type: orca
    goal: [14.9091379008, 3.39350369213]
    speed: 1.3337977658112579
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [12.765866456900037, 5.08393105349249]
  motion:
    type: orca
    goal: [14.684992559, 4.48799753361]
    speed: 1.3365410945518197
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.459088591250039, 5.001772417447499]
  motion:
    type: orca
    goal: [14.9091379008, 4.39659083032]
    speed: 1.3096378678689393
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [11.418942371600037, 4.2661632497749995]
  motion:
    type: orca
    goal: [15.1574867301, 3.72476349413]
    speed: 1.3059373169040451
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.9893251075, 5.5822527153]
  motion:
    type: orca
    goal: [0.542579052615, 8.72707289612]
    speed: 0.8584530027281311
    start_time: 3.099999999999966
- shape: disc
  radius: 0.3
  position: [14.7700204633, 3.06152791072]
  motion:
    type: orca
    goal: [0.295282548805, 6.52400428497]
    speed: 0.9377538854520591
    start_time: 4.2999999999999545
- shape: disc
  radius: 0.3
  position: [14.6708913967, 4.59014392789]
  motion:
    type: orca
    goal: [0.210465109626, 7.04046409155]
    speed: 0.9881346651278341
    start_time: 4.699999999999989
- shape: disc
  radius: 0.3
  position: [14.9975332468, 5.39562075192]
  motion:
    type: orca
    goal: [0.294651153476, 7.92350535049]
    speed: 0.9439084141698012
    start_time: 4.2999999999999545
- shape: disc
  radius: 0.3
  position: [14.9219762724, 4.17654649499]
  motion:
    type: orca
    goal: [0.105232554813, 5.58463931329]
    speed: 1.1300836917933093
    start_time: 5.5
- shape: disc
  radius: 0.3
  position: [15.0061623163, 4.22427845493]
  motion:
    type: orca
    goal: [-0.0614558120107, 5.16889394219]
    speed: 1.218171676896269
    start_time: 11.099999999999966
- shape: disc
  radius: 0.3
  position: [0.0810290672058, 3.31307533962]
  motion:
    type: orca
    goal: [14.8167437176, 3.69922689556]
    speed: 1.277083806808541
    start_time: 16.299999999999955
- shape: disc
  radius: 0.3
  position: [15.1311785914, 4.62093104205]
  motion:
    type: orca
    goal: [0.368313941845, 8.95308372645]
    speed: 0.9819129112482756
    start_time: 17.899999999999977
- shape: disc
  radius: 0.3
  position: [14.9324995279, 3.51880008698]
  motion:
    type: orca
    goal: [0.030938371115, 7.79367441944]
    speed: 1.2043790746583427
    start_time: 19.099999999999966
- shape: disc
  radius: 0.3
  position: [0.140801158339, 2.85651914277]
  motion:
    type: orca
    goal: [15.1320204519, 3.01260265178]
    speed: 1.1048703792976728
    start_time: 21.5
- shape: disc
  radius: 0.3
  position: [-0.0492488356524, 3.81044236222]
  motion:
    type: orca
    goal: [15.1057123132, 4.21210680514]
    speed: 1.1168579099064009
    start_time: 21.899999999999977
- shape: disc
  radius: 0.3
  position: [8.84837413888, -0.159186086409]
  motion:
    type: orca
    goal: [14.963437899, 3.50829905579]
    speed: 1.1302060636303952
    start_time: 31.5
- shape: disc
  radius: 0.3
  position: [8.11700788293, -0.276845367668]
  motion:
    type: orca
    goal: [15.0909797555, 4.45816505865]
    speed: 1.2597376659663053
    start_time: 31.5
- shape: disc
  radius: 0.3
  position: [0.244560457385, 3.58825008869]
  motion:
    type: orca
    goal: [14.942180923, 4.08967432789]
    speed: 1.0857313701270443
    start_time: 45.5
- shape: disc
  radius: 0.3
  position: [15.2246251001, 6.5788960389]
  motion:
    type: orca
    goal: [0.0766092999037, 8.56287495392]
    speed: 1.2495843887572977
    start_time: 47.099999999999966
