# crowds_zara01, episode 3 (seed 0, reactive orca): t0 = 96.1 s in the recording; times below count from t0.
map: crowds_zara01_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [12.579382873425068, 0.62530411445, 2.169509]
goal: [5.23761532811684, 11.3864436051]
dt: 0.1
time_limit: 39.081
seed: 3
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [14.392393440375006, 4.530478977959999]
  motion:
    type: orca
    goal: [14.9697518523, 4.4118650575]
    speed: 0.6434438175144529
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.538929772950006, 3.5679043407649984]
  motion:
    type: orca
    goal: [15.0354169665, 3.42882534248]
    speed: 0.6726795367758471
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [14.9712251081, 4.48107639942]
  motion:
    type: orca
    goal: [0.119754647377, 3.61450266666]
    speed: 1.3383842416335887
    start_time: 4.699999999999989
- shape: disc
  radius: 0.3
  position: [14.7205611625, 5.03906301115]
  motion:
    type: orca
    goal: [-0.12375348446, 4.39563619112]
    speed: 1.3431975949355146
    start_time: 5.099999999999994
- shape: disc
  radius: 0.3
  position: [15.0358378968, 3.83574030099]
  motion:
    type: orca
    goal: [0.0667174397513, 7.1597939914]
    speed: 1.1112405332309183
    start_time: 18.69999999999999
- shape: disc
  radius: 0.3
  position: [15.0236309204, 4.25530422889]
  motion:
    type: orca
    goal: [0.269395340321, 6.89488161372]
    speed: 1.048917549361472
    start_time: 19.099999999999994
- shape: disc
  radius: 0.3
  position: [-0.0926046482352, 5.76124756508]
  motion:
    type: orca
    goal: [15.1263378939, 4.81400682002]
    speed: 1.2758228629324493
    start_time: 21.099999999999994
- shape: disc
  radius: 0.3
  position: [14.7361355807, 4.60207691787]
  motion:
    type: orca
    goal: [0.130488367968, 5.29872487324]
    speed: 1.667595588917468
    start_time: 25.099999999999994
- shape: disc
  radius: 0.3
  position: [0.300754641655, 4.86603465636]
  motion:
    type: orca
    goal: [14.869359995, 3.67011039999]
    speed: 1.3087749939831488
    start_time: 25.5
- shape: disc
  radius: 0.3
  position: [0.112809298759, 4.1629428864]
  motion:
    type: orca
    goal: [15.3342774222, 2.96439337224]
    speed: 1.3228618538346215
    start_time: 25.5
- shape: disc
  radius: 0.3
  position: [0.535212773778, 4.00256350099]
  motion:
    type: orca
    goal: [15.1440169631, 4.01020061459]
    speed: 1.307277146928264
    start_time: 29.099999999999994
- shape: disc
  radius: 0.3
  position: [0.447027892845, 3.27178719427]
  motion:
    type: orca
    goal: [15.3290157945, 3.20901966695]
    speed: 1.2421001462923538
    start_time: 29.099999999999994
- shape: disc
  radius: 0.3
  position: [0.294651153476, 3.43670111587]
  motion:
    type: orca
    goal: [14.9531251087, 3.03384337396]
    speed: 1.2649591807032614
    start_time: 31.5
- shape: disc
  radius: 0.3
  position: [14.7729669748, 3.58634081029]
  motion:
    type: orca
    goal: [0.325168594371, 6.77364243547]
    speed: 1.2906431863414534
    start_time: 32.3
- shape: disc
  radius: 0.3
  position: [14.9125053425, 4.46938206923]
  motion:
    type: orca
    goal: [0.624870910478, 7.27315739627]
    speed: 1.2230336507175035
    start_time: 32.3
- shape: disc
  radius: 0.3
  position: [0.429559288746, 3.24219337911]
  motion:
    type: orca
    goal: [15.1945285894, 2.57251398111]
    speed: 1.478416133207287
    start_time: 37.499999999999986
- shape: disc
  radius: 0.3
  position: [0.00820813927539, 4.07392278111]
  motion:
    type: orca
    goal: [15.2641925407, 2.85055264778]
    speed: 1.5332929559192492
    start_time: 38.7
- shape: disc
  radius: 0.3
  position: [0.272762782075, 6.79416717824]
  motion:
    type: orca
    goal: [14.9061913892, 3.29636915364]
    speed: 1.456277844282093
    start_time: 38.7
