name: paper-preset-graph chosen (generation 21, individual 37), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.782079514535002
  distance: 6.080131179832423
validation:
  seeds:
  - 11
  - 12
  - 13
  - 14
  - 15
  distance_mean: 5.401742830996026
  distance_sd: 1.1224098073497972
  distance_min: 3.39466750100692
  distance_max: 5.939137735913068
  fitness_mean: 5.136335264102186
test:
  seeds:
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  - 10
  distance_mean: 5.072079418906659
  distance_sd: 1.2773686385403444
  distance_min: 2.531014035128092
  distance_max: 6.053833854930967
  fitness_mean: 4.824235658558097
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.3889690436118496
  front_femur_range: 0.6681393043093982
  front_femur_shift: 0.9669932153198243
  front_tibia_period: 1.0
  front_tibia_phase: 0.3504265202609873
  front_tibia_range: 0.4709601952894189
  front_tibia_shift: 0.3139000671108795
  middle_femur_period: 1.0
  middle_femur_phase: 0.09565099517674813
  middle_femur_range: 0.8925539867921806
  middle_femur_shift: 0.8104639942886882
  middle_tibia_period: 2.0
  middle_tibia_phase: 3.1625968408039795
  middle_tibia_range: 0.2727271518597066
  middle_tibia_shift: 0.1347493267450549
  rear_femur_period: 1.0
  rear_femur_phase: 5.026165076681742
  rear_femur_range: 0.6673209473364771
  rear_femur_shift: 1.0
  rear_tibia_period: 1.0
  rear_tibia_phase: 0.8802311919365948
  rear_tibia_range: 0.33584903848190273
  rear_tibia_shift: -0.19176337024808998
genome:
- 1.0
- 0.3889690436118496
- 0.6681393043093982
- 0.9669932153198243
- 1.0
- 0.3504265202609873
- 0.4709601952894189
- 0.3139000671108795
- 1.0
- 0.09565099517674813
- 0.8925539867921806
- 0.8104639942886882
- 2.0
- 3.1625968408039795
- 0.2727271518597066
- 0.1347493267450549
- 1.0
- 5.026165076681742
- 0.6673209473364771
- 1.0
- 1.0
- 0.8802311919365948
- 0.33584903848190273
- -0.19176337024808998
