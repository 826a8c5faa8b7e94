name: paper-train5-s2 best (generation 19, individual 8)
result:
  fitness: 5.571066720742866
  distance: 5.856961367653388
  velocity: 0.1376781928617574
  stability: 0.13906842944296005
  instability: 0.06849328015012254
  elapsed: 54.825
  non_foot_load_share: 0.3393224376037392
  body_contact_time: 6.696666666666681
  peak_servo_temperature: 54.48004408283625
  heading: 0.9599620899195122
  end_reason: yaw
  detail: mean fitness over 5 seeds; other figures their mean
  hottest_servo: j_thigh_lm
course: paper
seed: 0
training_seeds:
- 0
- 1
- 2
- 3
- 4
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.800843824431104
  front_femur_range: 0.6776970365980342
  front_femur_shift: 0.9567813390854631
  front_tibia_period: 2.0
  front_tibia_phase: 2.754525818697534
  front_tibia_range: 0.45966775965183937
  front_tibia_shift: 0.48933567238974424
  middle_femur_period: 1.0
  middle_femur_phase: 6.0
  middle_femur_range: 0.8663245423276934
  middle_femur_shift: 0.8051971174977399
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.6866648521097747
  middle_tibia_range: 0.21607652149301948
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.4515082767376012
  rear_femur_shift: 0.7168238298062992
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.2333524987347493
  rear_tibia_range: 0.39918087708111466
  rear_tibia_shift: 0.36601904105253424
genome:
- 1.0
- 5.800843824431104
- 0.6776970365980342
- 0.9567813390854631
- 2.0
- 2.754525818697534
- 0.45966775965183937
- 0.48933567238974424
- 1.0
- 6.0
- 0.8663245423276934
- 0.8051971174977399
- 1.0
- 1.6866648521097747
- 0.21607652149301948
- 0.17
- 1.0
- 6.0
- 0.4515082767376012
- 0.7168238298062992
- 1.0
- 1.2333524987347493
- 0.39918087708111466
- 0.36601904105253424
