name: map-elites-bred-s0-archive chosen (generation 2, individual 28), mean validation
  fitness
training:
  seeds:
  - 0
  fitness: 5.58001376196219
  distance: 5.867939491224368
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.659282274395992
  distance_sd: 0.020404727369156717
  distance_min: 5.644853953304999
  distance_max: 5.673710595486986
  fitness_mean: 5.381092700359639
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.7105427379976605
  distance_sd: 0.580127275782345
  distance_min: 4.3038792892238815
  distance_max: 5.374869349211082
  fitness_mean: 4.481250205266573
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.993845261951786
  front_femur_range: 0.7901262030965146
  front_femur_shift: 0.6477816171259538
  front_tibia_period: 1.0
  front_tibia_phase: 2.102879780296011
  front_tibia_range: 0.0
  front_tibia_shift: 0.32122480900279826
  middle_femur_period: 1.0
  middle_femur_phase: 5.44567541144741
  middle_femur_range: 0.8752890371400748
  middle_femur_shift: 0.9272421399528945
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.325704548905246
  middle_tibia_range: 0.3426483456424371
  middle_tibia_shift: 0.3198785064474108
  rear_femur_period: 1.0
  rear_femur_phase: 5.441813558773642
  rear_femur_range: 0.5620998020032664
  rear_femur_shift: 0.8027236178246204
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.1119472668436967
  rear_tibia_range: 0.2608777162303156
  rear_tibia_shift: 0.12331329358003673
genome:
- 1.0
- 5.993845261951786
- 0.7901262030965146
- 0.6477816171259538
- 1.0
- 2.102879780296011
- 0.0
- 0.32122480900279826
- 1.0
- 5.44567541144741
- 0.8752890371400748
- 0.9272421399528945
- 1.0
- 1.325704548905246
- 0.3426483456424371
- 0.3198785064474108
- 1.0
- 5.441813558773642
- 0.5620998020032664
- 0.8027236178246204
- 1.0
- 2.1119472668436967
- 0.2608777162303156
- 0.12331329358003673
