name: paper-ea-mu2-s0 chosen (generation 9, individual 5), mean validation fitness
training:
  seeds:
  - 0
  fitness: 1.3195477176329828
  distance: 1.3788638726673983
validation:
  seeds:
  - 4
  - 5
  distance_mean: 1.3181707598714176
  distance_sd: 0.006320889462160835
  distance_min: 1.3137012160695931
  distance_max: 1.3226403036732421
  fitness_mean: 1.2624505948628504
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 1.324153890693039
  distance_sd: 0.08138407539310283
  distance_min: 1.246195271297871
  distance_max: 1.4085777597359368
  fitness_mean: 1.2666350629663645
course: docs/runs/incline-probe/courses/probe-cells-mu-2.yaml
course_version: 1
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
  heading_gain: 1.0
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.610404473557447
  front_femur_range: 0.5405227240060279
  front_femur_shift: 1.0
  front_tibia_period: 1.0
  front_tibia_phase: 2.535362194503936
  front_tibia_range: 0.35
  front_tibia_shift: 0.33139927811474734
  middle_femur_period: 1.0
  middle_femur_phase: 5.457106843110881
  middle_femur_range: 0.33629958957573425
  middle_femur_shift: 0.47132789633769356
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.2115473392236464
  middle_tibia_range: 0.1852288021685107
  middle_tibia_shift: 0.37265736529378546
  rear_femur_period: 1.0
  rear_femur_phase: 5.4217929612423434
  rear_femur_range: 0.53
  rear_femur_shift: 0.7898185337519456
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.37973911473506
  rear_tibia_range: 0.4462988717606651
  rear_tibia_shift: 0.21386162610319975
genome:
- 1.0
- 5.610404473557447
- 0.5405227240060279
- 1.0
- 1.0
- 2.535362194503936
- 0.35
- 0.33139927811474734
- 1.0
- 5.457106843110881
- 0.33629958957573425
- 0.47132789633769356
- 1.0
- 1.2115473392236464
- 0.1852288021685107
- 0.37265736529378546
- 1.0
- 5.4217929612423434
- 0.53
- 0.7898185337519456
- 1.0
- 2.37973911473506
- 0.4462988717606651
- 0.21386162610319975
