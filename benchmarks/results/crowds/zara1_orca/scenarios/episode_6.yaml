# crowds_zara01, episode 6 (seed 0, reactive orca): t0 = 168.6 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [14.4805506734, 8.467580750417266, -2.75484]
goal: [0.860461632318, 2.920602870726488]
dt: 0.1
time_limit: 44.119
seed: 6
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [12.615068205849994, 6.706340371944991]
  motion:
    type: orca
    goal: [0.134276739941, 7.44857234906]
    speed: 0.8321161355206912
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [13.466715271949996, 6.6654102162949895]
  motion:
    type: orca
    goal: [0.113861624307, 6.60514861687]
    speed: 0.8749535711268412
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [15.159170451, 6.89941614992]
  motion:
    type: orca
    goal: [-0.0420930219251, 6.74118470271]
    speed: 1.1342317177978654
    start_time: 3.799999999999983
- shape: disc
  radius: 0.3
  position: [0.0822918578636, 3.93263617968]
  motion:
    type: orca
    goal: [14.9308158071, 6.40682232331]
    speed: 0.968526816679265
    start_time: 5.399999999999977
- shape: disc
  radius: 0.3
  position: [0.638340677494, 2.78444388326]
  motion:
    type: orca
    goal: [15.4331960237, 3.20949698655]
    speed: 1.9477762448260798
    start_time: 5.799999999999983
- shape: disc
  radius: 0.3
  position: [5.12671960537, 4.55148104034]
  motion:
    type: orca
    goal: [15.159170451, 7.35859760456]
    speed: 0.8107557805975577
    start_time: 9.799999999999983
- shape: disc
  radius: 0.3
  position: [0.170055808577, 5.57366096251]
  motion:
    type: orca
    goal: [3.80331499604, 2.79566089384]
    speed: 1.2705290440365808
    start_time: 12.599999999999994
- shape: disc
  radius: 0.3
  position: [0.523847657858, 4.11091505006]
  motion:
    type: orca
    goal: [14.8403158099, 4.60613413447]
    speed: 1.3869430677687955
    start_time: 18.19999999999999
- shape: disc
  radius: 0.3
  position: [14.7205611625, 4.65171815621]
  motion:
    type: orca
    goal: [-0.1180709265, 3.3295428658]
    speed: 1.3897473048057165
    start_time: 21.399999999999977
- shape: disc
  radius: 0.3
  position: [15.0482553382, 5.17891765378]
  motion:
    type: orca
    goal: [0.159322087987, 4.76985475707]
    speed: 1.3822763870121484
    start_time: 21.399999999999977
- shape: disc
  radius: 0.3
  position: [15.2713483544, 4.35315474677]
  motion:
    type: orca
    goal: [0.133224414393, 8.03281153876]
    speed: 1.519451163931396
    start_time: 24.19999999999999
- shape: disc
  radius: 0.3
  position: [15.0240518506, 3.88943875593]
  motion:
    type: orca
    goal: [0.323063943275, 5.23929858311]
    speed: 0.6054367520571121
    start_time: 31.399999999999977
- shape: disc
  radius: 0.3
  position: [14.9165041796, 7.48460997881]
  motion:
    type: orca
    goal: [0.219936039559, 7.50799863919]
    speed: 0.657252764612461
    start_time: 32.599999999999994
- shape: disc
  radius: 0.3
  position: [15.1440169631, 7.37029193475]
  motion:
    type: orca
    goal: [0.0751360441363, 6.86767439655]
    speed: 0.6976909317454645
    start_time: 32.99999999999997
- shape: disc
  radius: 0.3
  position: [0.182683715155, 3.93024958168]
  motion:
    type: orca
    goal: [15.1387553354, 4.89968568812]
    speed: 1.1211744323169004
    start_time: 33.79999999999998
- shape: disc
  radius: 0.3
  position: [0.00294651153476, 3.85602638397]
  motion:
    type: orca
    goal: [14.8889332502, 2.60401707467]
    speed: 1.1485378964928976
    start_time: 34.99999999999997
- shape: disc
  radius: 0.3
  position: [15.1680099856, 6.98676563661]
  motion:
    type: orca
    goal: [0.18541976158, 4.11067639026]
    speed: 0.8678680838948833
    start_time: 34.99999999999997
- shape: disc
  radius: 0.3
  position: [15.0693018492, 6.10969087266]
  motion:
    type: orca
    goal: [0.313172083123, 3.53073307696]
    speed: 0.8939814056119226
    start_time: 35.39999999999998
- shape: disc
  radius: 0.3
  position: [0.147325576738, 6.73020635192]
  motion:
    type: orca
    goal: [15.0693018492, 3.60376297567]
    speed: 1.1218250107751242
    start_time: 36.599999999999994
- shape: disc
  radius: 0.3
  position: [0.189418598663, 5.79943313304]
  motion:
    type: orca
    goal: [15.0537274311, 2.5846856309]
    speed: 1.1744191145402647
    start_time: 37.39999999999998
- shape: disc
  radius: 0.3
  position: [0.341163942703, 2.90735368011]
  motion:
    type: orca
    goal: [15.0396262687, 3.12501141745]
    speed: 0.8777574216640169
    start_time: 36.19999999999999
- shape: disc
  radius: 0.3
  position: [0.414195335743, 3.61235472846]
  motion:
    type: orca
    goal: [15.1183402197, 3.20329183175]
    speed: 1.1545219381502574
    start_time: 42.99999999999997
