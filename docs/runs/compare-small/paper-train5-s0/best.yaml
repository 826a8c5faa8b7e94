name: paper-train5-s0 best (generation 1, individual 1)
result:
  fitness: 5.3780946856539105
  distance: 5.654688080850832
  velocity: 0.12951027712834434
  stability: 0.1228201769123961
  instability: 0.07237880542880461
  elapsed: 44.30500000000001
  non_foot_load_share: 0.2362729599123913
  body_contact_time: 8.927500000000054
  peak_servo_temperature: 50.862755184800974
  heading: 1.304704155766724
  end_reason: yaw
  detail: mean fitness over 5 seeds; other figures their mean
  hottest_servo: j_thigh_lr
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
  front_femur_phase: 0.2647171363491321
  front_femur_range: 0.607426751314573
  front_femur_shift: 0.52
  front_tibia_period: 1.0
  front_tibia_phase: 1.96
  front_tibia_range: 0.35
  front_tibia_shift: 0.3222636508093395
  middle_femur_period: 1.0
  middle_femur_phase: 6.232375660799073
  middle_femur_range: 0.53
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.5924336001277886
  middle_tibia_range: 0.35
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 0.005408487959664754
  rear_femur_range: 0.8976141055839899
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.365377652587978
  rear_tibia_range: 0.5276116588409314
  rear_tibia_shift: 0.2937471235010321
genome:
- 1.0
- 0.2647171363491321
- 0.607426751314573
- 0.52
- 1.0
- 1.96
- 0.35
- 0.3222636508093395
- 1.0
- 6.232375660799073
- 0.53
- 0.52
- 1.0
- 1.5924336001277886
- 0.35
- 0.17
- 1.0
- 0.005408487959664754
- 0.8976141055839899
- 0.52
- 1.0
- 2.365377652587978
- 0.5276116588409314
- 0.2937471235010321
