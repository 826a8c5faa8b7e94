name: paper-mujoco chosen (generation 16, individual 23), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.7593800754143345
  distance: 6.056648651419773
validation:
  seeds:
  - 11
  - 12
  - 13
  - 14
  - 15
  distance_mean: 5.318510458670004
  distance_sd: 1.4390572167791746
  distance_min: 2.744354550594936
  distance_max: 5.9765582627022065
  fitness_mean: 5.059796878810155
test:
  seeds:
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  - 10
  distance_mean: 5.242691140860457
  distance_sd: 1.4679012709581503
  distance_min: 1.4090625387418216
  distance_max: 6.017678056468982
  fitness_mean: 4.988116845601215
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0
  front_femur_range: 0.53
  front_femur_shift: 0.9642851571072263
  front_tibia_period: 1.0
  front_tibia_phase: 1.96
  front_tibia_range: 0.21935564083386863
  front_tibia_shift: 0.3863403189754273
  middle_femur_period: 1.0
  middle_femur_phase: 5.866515039444239
  middle_femur_range: 0.6469385996743005
  middle_femur_shift: 0.4601223417454152
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.9764268451503457
  middle_tibia_range: 0.35
  middle_tibia_shift: 0.23742970684388984
  rear_femur_period: 1.0
  rear_femur_phase: 6.022696630770241
  rear_femur_range: 0.30824980446997485
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.9463155970933064
  rear_tibia_range: 0.3119998200994524
  rear_tibia_shift: 0.18726403263300773
genome:
- 1.0
- 6.0
- 0.53
- 0.9642851571072263
- 1.0
- 1.96
- 0.21935564083386863
- 0.3863403189754273
- 1.0
- 5.866515039444239
- 0.6469385996743005
- 0.4601223417454152
- 1.0
- 0.9764268451503457
- 0.35
- 0.23742970684388984
- 1.0
- 6.022696630770241
- 0.30824980446997485
- 0.52
- 1.0
- 1.9463155970933064
- 0.3119998200994524
- 0.18726403263300773
