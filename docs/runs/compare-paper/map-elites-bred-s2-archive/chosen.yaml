name: map-elites-bred-s2-archive chosen (generation 0, individual 39), mean validation
  fitness
training:
  seeds:
  - 0
  fitness: 5.7377129715989375
  distance: 6.031550431676686
validation:
  seeds:
  - 4
  - 5
  distance_mean: 4.6097197276661745
  distance_sd: 1.8435383590776746
  distance_min: 3.30614125258483
  distance_max: 5.9132982027475185
  fitness_mean: 4.385183799593394
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.93086207194296
  distance_sd: 0.7631638753709608
  distance_min: 4.481055699707223
  distance_max: 5.812023417090732
  fitness_mean: 4.690698631931035
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.67888147423288
  front_femur_range: 0.4625227090598493
  front_femur_shift: 0.5840770662319299
  front_tibia_period: 1.0
  front_tibia_phase: 2.4262596726021206
  front_tibia_range: 0.0
  front_tibia_shift: 0.23139548572164093
  middle_femur_period: 1.0
  middle_femur_phase: 6.259484132454585
  middle_femur_range: 0.7610077204055409
  middle_femur_shift: 0.30182969658812153
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.9208466983310889
  middle_tibia_range: 0.3586398142465117
  middle_tibia_shift: 0.24611944897265503
  rear_femur_period: 1.0
  rear_femur_phase: 5.558712419395525
  rear_femur_range: 0.24203100621898432
  rear_femur_shift: 0.6574250856373272
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.942580636946898
  rear_tibia_range: 0.229630365493209
  rear_tibia_shift: -0.005454081834771363
genome:
- 1.0
- 5.67888147423288
- 0.4625227090598493
- 0.5840770662319299
- 1.0
- 2.4262596726021206
- 0.0
- 0.23139548572164093
- 1.0
- 6.259484132454585
- 0.7610077204055409
- 0.30182969658812153
- 1.0
- 0.9208466983310889
- 0.3586398142465117
- 0.24611944897265503
- 1.0
- 5.558712419395525
- 0.24203100621898432
- 0.6574250856373272
- 1.0
- 2.942580636946898
- 0.229630365493209
- -0.005454081834771363
