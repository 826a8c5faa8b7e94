name: paper-random5-s0 best (generation 1, individual 7)
result:
  fitness: 4.907579709581507
  distance: 5.160188684932959
  velocity: 0.09351442177367651
  stability: 0.1080091779039041
  instability: 0.08656509916129783
  elapsed: 57.50500000000001
  non_foot_load_share: 0.2824693811219676
  body_contact_time: 19.607499999999902
  peak_servo_temperature: 51.78182550284161
  heading: 1.328533752778907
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
  front_femur_phase: 6.0
  front_femur_range: 0.607426751314573
  front_femur_shift: 0.52
  front_tibia_period: 2.0
  front_tibia_phase: 1.96
  front_tibia_range: 0.35
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 6.0
  middle_femur_range: 0.53
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.8733757838560061
  middle_tibia_range: 0.35
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.8976141055839899
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.365377652587978
  rear_tibia_range: 0.5276116588409314
  rear_tibia_shift: 0.17
genome:
- 1.0
- 6.0
- 0.607426751314573
- 0.52
- 2.0
- 1.96
- 0.35
- 0.17
- 1.0
- 6.0
- 0.53
- 0.52
- 1.0
- 1.8733757838560061
- 0.35
- 0.17
- 1.0
- 6.0
- 0.8976141055839899
- 0.52
- 1.0
- 2.365377652587978
- 0.5276116588409314
- 0.17
