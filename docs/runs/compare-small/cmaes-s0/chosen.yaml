name: cmaes-s0 chosen (generation 3, individual 28), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.714384130429776
  distance: 6.009618570170651
validation:
  seeds:
  - 4
  - 5
  distance_mean: 6.002254426968772
  distance_sd: 0.013267358364673727
  distance_min: 5.99287298790068
  distance_max: 6.011635866036865
  fitness_mean: 5.706559719134354
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 5.861734454480902
  distance_sd: 0.007834343337660176
  distance_min: 5.8539070828071065
  distance_max: 5.869575750920003
  fitness_mean: 5.574107982379739
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.73500907967545
  front_femur_range: 0.5032903619196831
  front_femur_shift: 0.6025844059057011
  front_tibia_period: 1.0
  front_tibia_phase: 1.8585494100328552
  front_tibia_range: 0.1359092660043985
  front_tibia_shift: 0.386482268911603
  middle_femur_period: 1.0
  middle_femur_phase: 5.283164530036248
  middle_femur_range: 0.8342080638738644
  middle_femur_shift: 0.6280759669716216
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.6226217925005119
  middle_tibia_range: 0.3602749165752858
  middle_tibia_shift: 0.18381189402337172
  rear_femur_period: 1.0
  rear_femur_phase: 5.220946775585227
  rear_femur_range: 0.45840643357850436
  rear_femur_shift: 0.9164762381726876
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.488182964404401
  rear_tibia_range: 0.057753655554916364
  rear_tibia_shift: -0.003298673053901524
genome:
- 1.0
- 5.73500907967545
- 0.5032903619196831
- 0.6025844059057011
- 1.0
- 1.8585494100328552
- 0.1359092660043985
- 0.386482268911603
- 1.0
- 5.283164530036248
- 0.8342080638738644
- 0.6280759669716216
- 1.0
- 0.6226217925005119
- 0.3602749165752858
- 0.18381189402337172
- 1.0
- 5.220946775585227
- 0.45840643357850436
- 0.9164762381726876
- 1.0
- 2.488182964404401
- 0.057753655554916364
- -0.003298673053901524
