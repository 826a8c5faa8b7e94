name: paper-random5-s0 chosen (generation 1, individual 7), mean validation fitness
training:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  fitness: 4.907579709581507
  distance: 5.160188684932959
validation:
  seeds:
  - 8
  - 9
  distance_mean: 4.6008041211942174
  distance_sd: 0.4021903744443792
  distance_min: 4.31641258009664
  distance_max: 4.885195662291794
  fitness_mean: 4.375550266776001
test:
  seeds:
  - 5
  - 6
  - 7
  distance_mean: 3.4446226259619173
  distance_sd: 0.9268495828134209
  distance_min: 2.56386332296921
  distance_max: 4.411545188155265
  fitness_mean: 3.27816765320152
course: paper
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
