name: map-elites-bred-s1-archive chosen (generation 0, individual 39), mean validation
  fitness
training:
  seeds:
  - 0
  fitness: 5.6625186713808695
  distance: 5.953320747322463
validation:
  seeds:
  - 4
  - 5
  distance_mean: 3.428961482718254
  distance_sd: 0.2920124859051616
  distance_min: 3.222477473743573
  distance_max: 3.6354454916929346
  fitness_mean: 3.2646413794272244
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 2.800253857844448
  distance_sd: 0.9663487464885677
  distance_min: 1.716973838634643
  distance_max: 3.5736441637288365
  fitness_mean: 2.6665890361173488
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.233785289778906
  front_femur_range: 0.6536409833482832
  front_femur_shift: 0.15448275085381336
  front_tibia_period: 1.0
  front_tibia_phase: 1.9354289298222263
  front_tibia_range: 0.10339528818256831
  front_tibia_shift: 0.18516702248962114
  middle_femur_period: 1.0
  middle_femur_phase: 0.031238311377811547
  middle_femur_range: 0.6495656303974988
  middle_femur_shift: 0.7046668870213093
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.9239030697174706
  middle_tibia_range: 0.0
  middle_tibia_shift: 0.013753685515370595
  rear_femur_period: 1.0
  rear_femur_phase: 5.691575510104625
  rear_femur_range: 0.6429449754125198
  rear_femur_shift: 0.6753636209966847
  rear_tibia_period: 1.0
  rear_tibia_phase: 3.128161708489712
  rear_tibia_range: 0.18075939993624907
  rear_tibia_shift: 0.3522116665187651
genome:
- 1.0
- 6.233785289778906
- 0.6536409833482832
- 0.15448275085381336
- 1.0
- 1.9354289298222263
- 0.10339528818256831
- 0.18516702248962114
- 1.0
- 0.031238311377811547
- 0.6495656303974988
- 0.7046668870213093
- 1.0
- 1.9239030697174706
- 0.0
- 0.013753685515370595
- 1.0
- 5.691575510104625
- 0.6429449754125198
- 0.6753636209966847
- 1.0
- 3.128161708489712
- 0.18075939993624907
- 0.3522116665187651
