name: paper-feet-s0 chosen (generation 5, individual 26), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.943760528187427
  distance: 6.2509141703465545
validation:
  seeds:
  - 4
  - 5
  distance_mean: 4.528155699981024
  distance_sd: 1.5107999125775324
  distance_min: 3.4598588367814074
  distance_max: 5.59645256318064
  fitness_mean: 4.307830212572968
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.726244408045475
  distance_sd: 1.0667734682937293
  distance_min: 3.5839057312051463
  distance_max: 5.696540785391152
  fitness_mean: 4.4959853161854
course: paper
course_version: 2
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0
  front_femur_range: 0.6679023061025132
  front_femur_shift: 0.52
  front_tibia_period: 2.0
  front_tibia_phase: 2.5913468796900165
  front_tibia_range: 0.26759172089749395
  front_tibia_shift: 0.3222636508093395
  middle_femur_period: 1.0
  middle_femur_phase: 6.104080650484469
  middle_femur_range: 1.0882221859040309
  middle_femur_shift: 0.38525483463199606
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.8733757838560061
  middle_tibia_range: 0.24596757042823186
  middle_tibia_shift: -0.0021401621981563534
  rear_femur_period: 1.0
  rear_femur_phase: 5.561648213410454
  rear_femur_range: 0.9518586198944908
  rear_femur_shift: 0.535277180339642
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.365377652587978
  rear_tibia_range: 0.2015583138475312
  rear_tibia_shift: 0.17
genome:
- 1.0
- 6.0
- 0.6679023061025132
- 0.52
- 2.0
- 2.5913468796900165
- 0.26759172089749395
- 0.3222636508093395
- 1.0
- 6.104080650484469
- 1.0882221859040309
- 0.38525483463199606
- 1.0
- 1.8733757838560061
- 0.24596757042823186
- -0.0021401621981563534
- 1.0
- 5.561648213410454
- 0.9518586198944908
- 0.535277180339642
- 1.0
- 2.365377652587978
- 0.2015583138475312
- 0.17
