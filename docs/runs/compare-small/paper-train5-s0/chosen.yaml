name: paper-train5-s0 chosen (generation 1, individual 1), mean validation fitness
training:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  fitness: 5.3780946856539105
  distance: 5.654688080850832
validation:
  seeds:
  - 8
  - 9
  distance_mean: 5.396129602999019
  distance_sd: 0.4795006540201704
  distance_min: 5.057071438957972
  distance_max: 5.735187767040066
  fitness_mean: 5.133361742790263
test:
  seeds:
  - 5
  - 6
  - 7
  distance_mean: 5.750037973007907
  distance_sd: 0.0780543185470893
  distance_min: 5.692519963990185
  distance_max: 5.838890534765682
  fitness_mean: 5.468662985434285
course: paper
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
