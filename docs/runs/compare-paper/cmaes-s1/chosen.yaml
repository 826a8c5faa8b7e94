name: cmaes-s1 chosen (generation 18, individual 196), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.765008178510199
  distance: 6.062824119058617
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.857297275333684
  distance_sd: 0.12375810045096074
  distance_min: 5.769787083278043
  distance_max: 5.944807467389324
  fitness_mean: 5.569214346139438
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.364202103831363
  distance_sd: 2.6273237059624592
  distance_min: 1.3306310928728788
  distance_max: 5.911237353384764
  fitness_mean: 4.151344257497193
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.2623329526062301
  front_femur_range: 1.1755461575078607
  front_femur_shift: 0.9982669492187053
  front_tibia_period: 1.0
  front_tibia_phase: 2.130418084248665
  front_tibia_range: 0.010567827287128052
  front_tibia_shift: 0.28509822501273563
  middle_femur_period: 1.0
  middle_femur_phase: 0.05861595562487534
  middle_femur_range: 1.2317423942397263
  middle_femur_shift: 0.6964555165095356
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.46396117024668476
  middle_tibia_range: 0.21769030458977184
  middle_tibia_shift: 0.20320682756879216
  rear_femur_period: 1.0
  rear_femur_phase: 4.124782786181073
  rear_femur_range: 0.44033751816979927
  rear_femur_shift: 0.6830613031661537
  rear_tibia_period: 1.0
  rear_tibia_phase: 0.7036408446050796
  rear_tibia_range: 0.37057857844669134
  rear_tibia_shift: 0.4568245217011031
genome:
- 1.0
- 0.2623329526062301
- 1.1755461575078607
- 0.9982669492187053
- 1.0
- 2.130418084248665
- 0.010567827287128052
- 0.28509822501273563
- 1.0
- 0.05861595562487534
- 1.2317423942397263
- 0.6964555165095356
- 1.0
- 0.46396117024668476
- 0.21769030458977184
- 0.20320682756879216
- 1.0
- 4.124782786181073
- 0.44033751816979927
- 0.6830613031661537
- 1.0
- 0.7036408446050796
- 0.37057857844669134
- 0.4568245217011031
