name: 'map-elites-bred-s1-archive: the archive''s best on dual_beam (0.155 m/s through
  it)'
obstacle_class: dual_beam
class_score: 0.1552000000000001
fitness: 5.6625186713808695
distance: 5.953320747322463
behaviour:
  heading: 72.97757110016147
  belly: 0.04484236302418119
course: paper
generation: 0
individual: 39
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
