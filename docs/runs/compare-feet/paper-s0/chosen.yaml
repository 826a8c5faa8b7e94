name: paper-s0 chosen (generation 1, individual 21), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.913329366883533
  distance: 6.217263591508756
validation:
  seeds:
  - 4
  - 5
  distance_mean: 6.107446054241715
  distance_sd: 0.12967271751710632
  distance_min: 6.015753596350481
  distance_max: 6.199138512132948
  fitness_mean: 5.811805925396531
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 3.188043235372204
  distance_sd: 1.0276985112374402
  distance_min: 2.501138326806712
  distance_max: 4.369520429708086
  fitness_mean: 3.0350242557578704
course: paper
course_version: 2
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.769346616445354
  front_femur_range: 0.53
  front_femur_shift: 0.5474800458242102
  front_tibia_period: 2.0
  front_tibia_phase: 1.3509773268782017
  front_tibia_range: 0.35
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 6.010671513615094
  middle_femur_range: 0.53
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.96
  middle_tibia_range: 0.3055301043635175
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.53
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.96
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17
genome:
- 1.0
- 0.769346616445354
- 0.53
- 0.5474800458242102
- 2.0
- 1.3509773268782017
- 0.35
- 0.17
- 1.0
- 6.010671513615094
- 0.53
- 0.52
- 1.0
- 1.96
- 0.3055301043635175
- 0.17
- 1.0
- 6.0
- 0.53
- 0.52
- 1.0
- 1.96
- 0.35
- 0.17
