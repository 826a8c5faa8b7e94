name: paper-s0 chosen (generation 4, individual 12), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.497054548354838
  distance: 5.777516200240994
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.360930314883787
  distance_sd: 0.5683056354906383
  distance_min: 4.959077546241827
  distance_max: 5.762783083525748
  fitness_mean: 5.09925241168956
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 3.9921063497870786
  distance_sd: 2.4806691892858406
  distance_min: 1.1747546014861132
  distance_max: 5.848684525149765
  fitness_mean: 3.7988112437313313
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.954054989413835
  front_femur_range: 0.7178858583018859
  front_femur_shift: 0.52
  front_tibia_period: 1.0
  front_tibia_phase: 1.96
  front_tibia_range: 0.09690019947110468
  front_tibia_shift: 0.13588877123748766
  middle_femur_period: 1.0
  middle_femur_phase: 0.25951977983450725
  middle_femur_range: 0.4823729014219387
  middle_femur_shift: 0.8407971355575501
  middle_tibia_period: 2.0
  middle_tibia_phase: 2.4524897170211095
  middle_tibia_range: 0.18678607758086452
  middle_tibia_shift: -0.0015152470256428185
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.5387969592633883
  rear_femur_shift: 0.654489557208383
  rear_tibia_period: 2.0
  rear_tibia_phase: 2.440741032381872
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17
genome:
- 1.0
- 5.954054989413835
- 0.7178858583018859
- 0.52
- 1.0
- 1.96
- 0.09690019947110468
- 0.13588877123748766
- 1.0
- 0.25951977983450725
- 0.4823729014219387
- 0.8407971355575501
- 2.0
- 2.4524897170211095
- 0.18678607758086452
- -0.0015152470256428185
- 1.0
- 6.0
- 0.5387969592633883
- 0.654489557208383
- 2.0
- 2.440741032381872
- 0.35
- 0.17
