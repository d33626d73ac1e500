# biwi_hotel, episode 6 (seed 0, reactive orca): t0 = 373.6 s in the recording; times below count from t0.
map: biwi_hotel_map.yaml
robot: {model: diff_drive, radius: 0.3, max_speed: 1.0, min_speed: -1.0, max_angular_speed: 4.0, max_accel: 20.0,
  max_decel: 20.0, max_angular_accel: 25.0}
start: [-1.055547214928636, 3.3099999999999996, -1.48281]
goal: [0.05771714600871203, -9.31]
dt: 0.1
time_limit: 38.007
seed: 6
goal_tolerance: 0.3
sensor: {type: lidar, beams: 360, fov: 6.283185307179586, range_min: 0.1, range_max: 10.0, noise_std: 0.0}
obstacles:
- shape: disc
  radius: 0.3
  position: [1.01, -2.3]
  motion:
    type: orca
    goal: [0.8, -8.61]
    speed: 1.2946403592339508
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [1.66, -2.04]
  motion:
    type: orca
    goal: [1.29, -8.06]
    speed: 1.2690524339001283
    start_time: 0.0
- shape: disc
  radius: 0.3
  position: [0.54, -7.41]
  motion:
    type: orca
    goal: [0.05, -6.05]
    speed: 0.47310980594798946
    start_time: 1.1999999999999886
- shape: disc
  radius: 0.3
  position: [-1.09, -6.72]
  motion:
    type: orca
    goal: [-1.11, -6.7]
    speed: 0.0070294727154691485
    start_time: 1.1999999999999886
- shape: disc
  radius: 0.3
  position: [1.17, -9.88]
  motion:
    type: orca
    goal: [2.01, 3.01]
    speed: 1.5528866180958072
    start_time: 2.3999999999999773
- shape: disc
  radius: 0.3
  position: [1.89, -9.65]
  motion:
    type: orca
    goal: [2.76, 3.23]
    speed: 1.5427090933891021
    start_time: 2.3999999999999773
- shape: disc
  radius: 0.3
  position: [-1.0, -4.77]
  motion:
    type: orca
    goal: [3.85, -3.55]
    speed: 1.431671969492873
    start_time: 2.8000000000000114
- shape: disc
  radius: 0.3
  position: [-1.06, -2.53]
  motion:
    type: orca
    goal: [-1.18, -2.51]
    speed: 0.03379312516832373
    start_time: 2.8000000000000114
- shape: disc
  radius: 0.3
  position: [-0.88, -1.08]
  motion:
    type: orca
    goal: [-0.95, -1.05]
    speed: 0.07691684635395434
    start_time: 2.8000000000000114
- shape: disc
  radius: 0.3
  position: [-0.11, -0.77]
  motion:
    type: orca
    goal: [0.81, -5.87]
    speed: 1.4626561906582884
    start_time: 2.8000000000000114
- shape: disc
  radius: 0.3
  position: [1.71, 2.67]
  motion:
    type: orca
    goal: [1.39, -9.67]
    speed: 1.6329885120471412
    start_time: 3.1999999999999886
- shape: disc
  radius: 0.3
  position: [3.91, -5.44]
  motion:
    type: orca
    goal: [4.02, -4.54]
    speed: 0.7575862930518396
    start_time: 3.1999999999999886
- shape: disc
  radius: 0.3
  position: [0.25, -5.95]
  motion:
    type: orca
    goal: [-0.09, -5.79]
    speed: 0.14945076558246606
    start_time: 4.800000000000011
- shape: disc
  radius: 0.3
  position: [-1.1, -0.45]
  motion:
    type: orca
    goal: [1.09, -9.65]
    speed: 1.3887775937110438
    start_time: 4.800000000000011
- shape: disc
  radius: 0.3
  position: [2.07, 3.85]
  motion:
    type: orca
    goal: [1.84, -8.56]
    speed: 1.644789607654357
    start_time: 4.800000000000011
- shape: disc
  radius: 0.3
  position: [0.45, 3.7]
  motion:
    type: orca
    goal: [0.42, -9.37]
    speed: 1.927997081275267
    start_time: 5.599999999999966
- shape: disc
  radius: 0.3
  position: [1.72, -8.94]
  motion:
    type: orca
    goal: [1.82, 2.96]
    speed: 1.423583167158682
    start_time: 6.399999999999977
- shape: disc
  radius: 0.3
  position: [2.24, -9.13]
  motion:
    type: orca
    goal: [2.24, 2.82]
    speed: 1.4269238587207098
    start_time: 6.399999999999977
- shape: disc
  radius: 0.3
  position: [2.07, 3.9]
  motion:
    type: orca
    goal: [1.45, -7.91]
    speed: 1.5690666446118693
    start_time: 6.399999999999977
- shape: disc
  radius: 0.3
  position: [0.8, -6.49]
  motion:
    type: orca
    goal: [0.49, -9.09]
    speed: 1.6382816019411761
    start_time: 6.800000000000011
- shape: disc
  radius: 0.3
  position: [-1.31, -2.43]
  motion:
    type: orca
    goal: [-1.7, -2.01]
    speed: 0.4986470901701311
    start_time: 6.800000000000011
- shape: disc
  radius: 0.3
  position: [-1.42, -3.51]
  motion:
    type: orca
    goal: [0.17, -4.87]
    speed: 0.31396498525116073
    start_time: 6.800000000000011
- shape: disc
  radius: 0.3
  position: [2.01, -9.81]
  motion:
    type: orca
    goal: [1.75, 2.94]
    speed: 1.395147599015424
    start_time: 8.399999999999977
- shape: disc
  radius: 0.3
  position: [2.78, -9.95]
  motion:
    type: orca
    goal: [2.49, 2.87]
    speed: 1.4034802999437501
    start_time: 8.399999999999977
- shape: disc
  radius: 0.3
  position: [0.94, 4.05]
  motion:
    type: orca
    goal: [0.93, -9.81]
    speed: 1.400519846248242
    start_time: 10.0
- shape: disc
  radius: 0.3
  position: [-0.12, -5.85]
  motion:
    type: orca
    goal: [-1.44, -5.68]
    speed: 0.12648454482826504
    start_time: 10.800000000000011
- shape: disc
  radius: 0.3
  position: [3.5, 0.27]
  motion:
    type: orca
    goal: [3.65, -3.92]
    speed: 1.1768375511054479
    start_time: 11.599999999999966
- shape: disc
  radius: 0.3
  position: [1.26, 3.88]
  motion:
    type: orca
    goal: [4.0, -7.19]
    speed: 1.5558840970738004
    start_time: 12.800000000000011
- shape: disc
  radius: 0.3
  position: [-0.48, 2.56]
  motion:
    type: orca
    goal: [0.04, 3.09]
    speed: 0.9315465162767387
    start_time: 13.199999999999989
- shape: disc
  radius: 0.3
  position: [-1.01, 2.77]
  motion:
    type: orca
    goal: [-0.49, 3.3]
    speed: 0.9281642972226921
    start_time: 13.199999999999989
- shape: disc
  radius: 0.3
  position: [3.72, 2.7]
  motion:
    type: orca
    goal: [3.05, 0.33]
    speed: 0.42084365795702217
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [3.94, 0.86]
  motion:
    type: orca
    goal: [4.12, 1.53]
    speed: 0.872219535824786
    start_time: 15.599999999999966
- shape: disc
  radius: 0.3
  position: [0.36, -5.16]
  motion:
    type: orca
    goal: [0.95, -9.26]
    speed: 0.8389342635171883
    start_time: 17.19999999999999
- shape: disc
  radius: 0.3
  position: [1.41, -10.01]
  motion:
    type: orca
    goal: [4.19, -5.09]
    speed: 1.4336276451118195
    start_time: 18.0
- shape: disc
  radius: 0.3
  position: [2.85, -10.05]
  motion:
    type: orca
    goal: [1.16, -3.83]
    speed: 0.9685474302865815
    start_time: 19.19999999999999
- shape: disc
  radius: 0.3
  position: [2.95, 0.43]
  motion:
    type: orca
    goal: [1.7, 2.59]
    speed: 0.7296562719022166
    start_time: 22.399999999999977
- shape: disc
  radius: 0.3
  position: [3.58, 3.17]
  motion:
    type: orca
    goal: [3.51, 2.52]
    speed: 1.6343959128679757
    start_time: 25.599999999999966
- shape: disc
  radius: 0.3
  position: [1.09, -3.46]
  motion:
    type: orca
    goal: [0.24, 3.06]
    speed: 0.93471760436483
    start_time: 26.399999999999977
- shape: disc
  radius: 0.3
  position: [3.4, 0.88]
  motion:
    type: orca
    goal: [2.82, -9.24]
    speed: 1.5164612481365733
    start_time: 27.19999999999999
- shape: disc
  radius: 0.3
  position: [3.85, -6.02]
  motion:
    type: orca
    goal: [3.78, 2.56]
    speed: 1.3478191930787946
    start_time: 28.0
- shape: disc
  radius: 0.3
  position: [-0.94, -0.96]
  motion:
    type: orca
    goal: [-1.76, -1.4]
    speed: 0.1468548941743444
    start_time: 28.399999999999977
- shape: disc
  radius: 0.3
  position: [1.5, 4.07]
  motion:
    type: orca
    goal: [1.77, -9.18]
    speed: 1.1936451990172048
    start_time: 28.80000000000001
- shape: disc
  radius: 0.3
  position: [0.5, 4.18]
  motion:
    type: orca
    goal: [1.13, -8.44]
    speed: 1.1985608763200035
    start_time: 29.19999999999999
- shape: disc
  radius: 0.3
  position: [3.95, -6.52]
  motion:
    type: orca
    goal: [2.3, 2.81]
    speed: 1.543488323528743
    start_time: 29.599999999999966
- shape: disc
  radius: 0.3
  position: [1.62, -9.94]
  motion:
    type: orca
    goal: [1.58, 1.69]
    speed: 1.23687126756347
    start_time: 29.599999999999966
- shape: disc
  radius: 0.3
  position: [1.72, 3.87]
  motion:
    type: orca
    goal: [1.68, -8.56]
    speed: 1.2121337315443266
    start_time: 30.80000000000001
- shape: disc
  radius: 0.3
  position: [0.93, -9.76]
  motion:
    type: orca
    goal: [1.76, 3.75]
    speed: 1.4277215615398477
    start_time: 36.80000000000001
- shape: disc
  radius: 0.3
  position: [2.75, -9.51]
  motion:
    type: orca
    goal: [3.47, 2.91]
    speed: 0.9647415768158267
    start_time: 36.80000000000001
- shape: disc
  radius: 0.3
  position: [3.52, -10.01]
  motion:
    type: orca
    goal: [3.05, 2.94]
    speed: 1.0086404895412537
    start_time: 36.80000000000001
- shape: disc
  radius: 0.3
  position: [-1.11, -6.76]
  motion:
    type: orca
    goal: [-1.2, -6.7]
    speed: 0.017616340150765096
    start_time: 36.80000000000001
