name: paper-drag-s0 chosen (generation 1, individual 22), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.816922932841991
  distance: 6.113687764671024
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.530036718422984
  distance_sd: 0.024617682654697843
  distance_min: 5.512629388080748
  distance_max: 5.547444048765219
  fitness_mean: 5.2636788515552215
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.318939669638908
  distance_sd: 1.4202732291672704
  distance_min: 2.680417503328607
  distance_max: 5.198283016163325
  fitness_mean: 4.112112549607358
course: paper
course_version: 2
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0
  front_femur_range: 0.607426751314573
  front_femur_shift: 0.52
  front_tibia_period: 2.0
  front_tibia_phase: 2.5913468796900165
  front_tibia_range: 0.35
  front_tibia_shift: 0.3222636508093395
  middle_femur_period: 1.0
  middle_femur_phase: 6.232375660799073
  middle_femur_range: 0.53
  middle_femur_shift: 0.38525483463199606
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.8733757838560061
  middle_tibia_range: 0.35
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.8976141055839899
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.8127777875587943
  rear_tibia_range: 0.5276116588409314
  rear_tibia_shift: 0.17
genome:
- 1.0
- 6.0
- 0.607426751314573
- 0.52
- 2.0
- 2.5913468796900165
- 0.35
- 0.3222636508093395
- 1.0
- 6.232375660799073
- 0.53
- 0.38525483463199606
- 1.0
- 1.8733757838560061
- 0.35
- 0.17
- 1.0
- 6.0
- 0.8976141055839899
- 0.52
- 1.0
- 1.8127777875587943
- 0.5276116588409314
- 0.17
