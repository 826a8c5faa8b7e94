name: map-elites-bred-s2 chosen (generation 7, individual 136), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.760080953924005
  distance: 6.053230346705094
validation:
  seeds:
  - 4
  - 5
  distance_mean: 4.223616989208159
  distance_sd: 1.816403734097851
  distance_min: 2.939225591455002
  distance_max: 5.508008386961316
  fitness_mean: 4.020994677659418
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 1.8622628047684053
  distance_sd: 1.5158261226834697
  distance_min: 0.12484269709881285
  distance_max: 2.9147046231640337
  fitness_mean: 1.774809373795853
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.3130878916062487
  front_femur_range: 0.44256773239967523
  front_femur_shift: 0.46973831586541615
  front_tibia_period: 2.0
  front_tibia_phase: 2.3228443908267815
  front_tibia_range: 0.12049935149065003
  front_tibia_shift: -0.015686279808372366
  middle_femur_period: 1.0
  middle_femur_phase: 0.4661800487523653
  middle_femur_range: 0.7974510685845981
  middle_femur_shift: 0.49910340649614726
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.5142014399227799
  middle_tibia_range: 0.19536966836489933
  middle_tibia_shift: 0.31493208335464096
  rear_femur_period: 1.0
  rear_femur_phase: 4.515172892098044
  rear_femur_range: 0.2984759026454626
  rear_femur_shift: 0.7762269990367674
  rear_tibia_period: 1.0
  rear_tibia_phase: 0.520562676322574
  rear_tibia_range: 0.14732851704468475
  rear_tibia_shift: 0.7352201045430967
genome:
- 1.0
- 0.3130878916062487
- 0.44256773239967523
- 0.46973831586541615
- 2.0
- 2.3228443908267815
- 0.12049935149065003
- -0.015686279808372366
- 1.0
- 0.4661800487523653
- 0.7974510685845981
- 0.49910340649614726
- 1.0
- 0.5142014399227799
- 0.19536966836489933
- 0.31493208335464096
- 1.0
- 4.515172892098044
- 0.2984759026454626
- 0.7762269990367674
- 1.0
- 0.520562676322574
- 0.14732851704468475
- 0.7352201045430967
