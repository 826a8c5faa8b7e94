name: map-elites-bred-s0 chosen (generation 4, individual 15), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.779783182442835
  distance: 6.080051531881555
validation:
  seeds:
  - 4
  - 5
  distance_mean: 4.938419677213936
  distance_sd: 1.4556875391000768
  distance_min: 3.9090931470275145
  distance_max: 5.967746207400358
  fitness_mean: 4.697973167803334
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 5.261389302902841
  distance_sd: 1.272421374607608
  distance_min: 3.7924827988435874
  distance_max: 6.023974677277424
  fitness_mean: 5.0035694392398495
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.030413293921462
  front_femur_range: 0.5402433277539912
  front_femur_shift: 0.7426132404968171
  front_tibia_period: 2.0
  front_tibia_phase: 1.514858163475998
  front_tibia_range: 0.04753218585870228
  front_tibia_shift: 0.16447150117085146
  middle_femur_period: 1.0
  middle_femur_phase: 6.048939324992287
  middle_femur_range: 0.7506381994009389
  middle_femur_shift: 0.7167048496619255
  middle_tibia_period: 2.0
  middle_tibia_phase: 4.094165609348347
  middle_tibia_range: 0.058715295546067185
  middle_tibia_shift: 0.14179546697739553
  rear_femur_period: 1.0
  rear_femur_phase: 5.215757631132281
  rear_femur_range: 0.4851307367119758
  rear_femur_shift: 0.8922922842186292
  rear_tibia_period: 2.0
  rear_tibia_phase: 1.976507583127725
  rear_tibia_range: 0.2067201480114714
  rear_tibia_shift: 0.2868566961542822
genome:
- 1.0
- 6.030413293921462
- 0.5402433277539912
- 0.7426132404968171
- 2.0
- 1.514858163475998
- 0.04753218585870228
- 0.16447150117085146
- 1.0
- 6.048939324992287
- 0.7506381994009389
- 0.7167048496619255
- 2.0
- 4.094165609348347
- 0.058715295546067185
- 0.14179546697739553
- 1.0
- 5.215757631132281
- 0.4851307367119758
- 0.8922922842186292
- 2.0
- 1.976507583127725
- 0.2067201480114714
- 0.2868566961542822
