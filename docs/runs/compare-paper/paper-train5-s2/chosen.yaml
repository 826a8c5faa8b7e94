name: paper-train5-s2 chosen (generation 10, individual 10), mean validation fitness
training:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  fitness: 5.545046178922331
  distance: 5.829753579633232
validation:
  seeds:
  - 8
  - 9
  distance_mean: 5.792875420271759
  distance_sd: 0.1085558196921817
  distance_min: 5.716114864030153
  distance_max: 5.869635976513365
  fitness_mean: 5.510957357371213
test:
  seeds:
  - 5
  - 6
  - 7
  distance_mean: 5.153933084620583
  distance_sd: 1.0910438948256505
  distance_min: 3.8964081155948733
  distance_max: 5.848650058320989
  fitness_mean: 4.903089163290041
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.650465968950469
  front_femur_range: 0.6776970365980342
  front_femur_shift: 0.9635105313016824
  front_tibia_period: 2.0
  front_tibia_phase: 3.0057768080425595
  front_tibia_range: 0.6246446779445897
  front_tibia_shift: 0.5341697810303204
  middle_femur_period: 1.0
  middle_femur_phase: 6.0
  middle_femur_range: 0.8663245423276934
  middle_femur_shift: 0.6912444469806515
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.96
  middle_tibia_range: 0.4911987669433627
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.53
  rear_femur_shift: 0.8377290487264777
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.2333524987347493
  rear_tibia_range: 0.39918087708111466
  rear_tibia_shift: 0.36601904105253424
genome:
- 1.0
- 5.650465968950469
- 0.6776970365980342
- 0.9635105313016824
- 2.0
- 3.0057768080425595
- 0.6246446779445897
- 0.5341697810303204
- 1.0
- 6.0
- 0.8663245423276934
- 0.6912444469806515
- 1.0
- 1.96
- 0.4911987669433627
- 0.17
- 1.0
- 6.0
- 0.53
- 0.8377290487264777
- 1.0
- 1.2333524987347493
- 0.39918087708111466
- 0.36601904105253424
