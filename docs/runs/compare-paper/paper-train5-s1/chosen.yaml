name: paper-train5-s1 chosen (generation 17, individual 1), mean validation fitness
training:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  fitness: 5.604157539155885
  distance: 5.89172772982954
validation:
  seeds:
  - 8
  - 9
  distance_mean: 5.879939721376127
  distance_sd: 0.039162119896043075
  distance_min: 5.852247920831995
  distance_max: 5.90763152192026
  fitness_mean: 5.592903114407742
test:
  seeds:
  - 5
  - 6
  - 7
  distance_mean: 5.546997824160065
  distance_sd: 0.5781066799188901
  distance_min: 4.879725224178383
  distance_max: 5.89699845585455
  fitness_mean: 5.2772980509456175
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.809150040371453
  front_femur_range: 0.8949892384676295
  front_femur_shift: 0.8008738854249777
  front_tibia_period: 1.0
  front_tibia_phase: 3.826868065422084
  front_tibia_range: 0.6320668389937413
  front_tibia_shift: 0.3422363159302244
  middle_femur_period: 1.0
  middle_femur_phase: 6.269481980500772
  middle_femur_range: 1.006950462791946
  middle_femur_shift: 0.42425489497797103
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.887273013380982
  middle_tibia_range: 0.5321514662869666
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 0.18859489352759357
  rear_femur_range: 0.5711924852642278
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.2582828660741554
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.15594264606311928
genome:
- 1.0
- 5.809150040371453
- 0.8949892384676295
- 0.8008738854249777
- 1.0
- 3.826868065422084
- 0.6320668389937413
- 0.3422363159302244
- 1.0
- 6.269481980500772
- 1.006950462791946
- 0.42425489497797103
- 1.0
- 0.887273013380982
- 0.5321514662869666
- 0.17
- 1.0
- 0.18859489352759357
- 0.5711924852642278
- 0.52
- 1.0
- 2.2582828660741554
- 0.35
- 0.15594264606311928
