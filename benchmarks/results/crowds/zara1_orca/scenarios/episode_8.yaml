# crowds_zara01, episode 8 (seed 0, reactive orca): t0 = 151.2 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [0.860461632318, 8.974847297693941, -0.458837]
goal: [14.4805506734, 2.246511480563797]
dt: 0.1
time_limit: 45.574
seed: 8
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [7.17538698246, 4.67820939398]
  motion:
    type: orca
    goal: [-0.121648833364, 4.21592536194]
    speed: 1.0535459356124126
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.96092303575, 4.01258721258]
  motion:
    type: orca
    goal: [0.338848826497, 3.63550472903]
    speed: 1.1199510014325147
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.17299160209, 5.38583570013]
  motion:
    type: orca
    goal: [15.1248646381, 4.40470526351]
    speed: 1.2244129543526014
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [6.19946026913, 3.27441245207]
  motion:
    type: orca
    goal: [15.2275716116, 3.73550318511]
    speed: 1.381569716473592
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.28348578464, 6.62925325664]
  motion:
    type: orca
    goal: [0.268763944992, 6.29966407324]
    speed: 1.2068380967245154
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [8.75682181619, 6.10873623347]
  motion:
    type: orca
    goal: [0.0902895320294, 5.46698003204]
    speed: 1.231517406095612
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.28930926157, 4.02284958397]
  motion:
    type: orca
    goal: [15.1271797543, 4.71353104434]
    speed: 1.1916832703411195
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.09652322115, 3.5001846226]
  motion:
    type: orca
    goal: [15.0661448725, 3.94313721087]
    speed: 1.2057402706796605
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.11167670904, 2.95508564005]
  motion:
    type: orca
    goal: [15.1499099862, 3.34123719599]
    speed: 1.2083665250676257
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [15.2928157956, 2.79780883204]
  motion:
    type: orca
    goal: [10.9974333733, -0.219805675536]
    speed: 0.8414022614687484
    start_time: 0.799999999999983
- shape: disc
  radius: 0.3
  position: [15.0061623163, 3.3355093608]
  motion:
    type: orca
    goal: [10.7629752411, -0.334123719599]
    speed: 0.9535560223502747
    start_time: 3.1999999999999886
- shape: disc
  radius: 0.3
  position: [12.6228554149, 12.3427688618]
  motion:
    type: orca
    goal: [0.134276739941, 7.44857234906]
    speed: 0.8321161355206912
    start_time: 9.199999999999989
- shape: disc
  radius: 0.3
  position: [13.3811612049, 12.2842972109]
  motion:
    type: orca
    goal: [0.113861624307, 6.60514861687]
    speed: 0.8749535711268412
    start_time: 9.199999999999989
- shape: disc
  radius: 0.3
  position: [15.159170451, 6.89941614992]
  motion:
    type: orca
    goal: [-0.0420930219251, 6.74118470271]
    speed: 1.1342317177978654
    start_time: 21.19999999999999
- shape: disc
  radius: 0.3
  position: [0.0822918578636, 3.93263617968]
  motion:
    type: orca
    goal: [14.9308158071, 6.40682232331]
    speed: 0.968526816679265
    start_time: 22.799999999999983
- shape: disc
  radius: 0.3
  position: [0.638340677494, 2.78444388326]
  motion:
    type: orca
    goal: [15.4331960237, 3.20949698655]
    speed: 1.9477762448260798
    start_time: 23.19999999999999
- shape: disc
  radius: 0.3
  position: [5.12671960537, 4.55148104034]
  motion:
    type: orca
    goal: [15.159170451, 7.35859760456]
    speed: 0.8107557805975577
    start_time: 27.19999999999999
- shape: disc
  radius: 0.3
  position: [0.170055808577, 5.57366096251]
  motion:
    type: orca
    goal: [3.80331499604, 2.79566089384]
    speed: 1.2705290440365808
    start_time: 30.0
- shape: disc
  radius: 0.3
  position: [0.523847657858, 4.11091505006]
  motion:
    type: orca
    goal: [14.8403158099, 4.60613413447]
    speed: 1.3869430677687955
    start_time: 35.599999999999994
- shape: disc
  radius: 0.3
  position: [14.7205611625, 4.65171815621]
  motion:
    type: orca
    goal: [-0.1180709265, 3.3295428658]
    speed: 1.3897473048057165
    start_time: 38.79999999999998
- shape: disc
  radius: 0.3
  position: [15.0482553382, 5.17891765378]
  motion:
    type: orca
    goal: [0.159322087987, 4.76985475707]
    speed: 1.3822763870121484
    start_time: 38.79999999999998
- shape: disc
  radius: 0.3
  position: [15.2713483544, 4.35315474677]
  motion:
    type: orca
    goal: [0.133224414393, 8.03281153876]
    speed: 1.519451163931396
    start_time: 41.599999999999994
