name: paper-s0 chosen (generation 16, individual 23), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.7593800754143345
  distance: 6.056648651419773
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.7727059973391075
  distance_sd: 0.057801709374105614
  distance_min: 5.731834016676504
  distance_max: 5.813577978001712
  fitness_mean: 5.492980633127949
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 3.8232015441164013
  distance_sd: 2.312146828315489
  distance_min: 1.4090625387418216
  distance_max: 6.017678056468982
  fitness_mean: 3.6396069828434494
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
