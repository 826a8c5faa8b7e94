name: cmaes-s0 chosen (generation 9, individual 27), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.828209127818571
  distance: 6.126787690505184
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.909999165457106
  distance_sd: 0.10294333709636941
  distance_min: 5.83720723371829
  distance_max: 5.982791097195921
  fitness_mean: 5.62092094558104
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.901238069480894
  distance_sd: 1.5857327733048354
  distance_min: 3.0710505739081753
  distance_max: 5.86489854064849
  fitness_mean: 4.6622823832676845
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.038977356818295956
  front_femur_range: 1.0472186658470464
  front_femur_shift: 0.9982647354071905
  front_tibia_period: 1.0
  front_tibia_phase: 0.8142550284404004
  front_tibia_range: 0.42489938103711805
  front_tibia_shift: 0.2844225142681469
  middle_femur_period: 1.0
  middle_femur_phase: 5.658687320400213
  middle_femur_range: 0.6488370061699357
  middle_femur_shift: 0.37127336212058415
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.35560924060208765
  middle_tibia_range: 0.2633831687023037
  middle_tibia_shift: 0.26328155902710826
  rear_femur_period: 1.0
  rear_femur_phase: 6.18529458468983
  rear_femur_range: 0.8854610199914995
  rear_femur_shift: 0.4413914385200539
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.8883036529798665
  rear_tibia_range: 0.26131480677492747
  rear_tibia_shift: 0.6020711716458396
genome:
- 1.0
- 0.038977356818295956
- 1.0472186658470464
- 0.9982647354071905
- 1.0
- 0.8142550284404004
- 0.42489938103711805
- 0.2844225142681469
- 1.0
- 5.658687320400213
- 0.6488370061699357
- 0.37127336212058415
- 1.0
- 0.35560924060208765
- 0.2633831687023037
- 0.26328155902710826
- 1.0
- 6.18529458468983
- 0.8854610199914995
- 0.4413914385200539
- 1.0
- 1.8883036529798665
- 0.26131480677492747
- 0.6020711716458396
