name: cmaes-s0 chosen (generation 7, individual 1), mean validation fitness
training:
  seeds:
  - 0
  fitness: 1.26200693182669
  distance: 1.3213108853823443
validation:
  seeds:
  - 4
  - 5
  distance_mean: 1.2604278329833745
  distance_sd: 0.010004005970257131
  distance_min: 1.253353932522775
  distance_max: 1.267501733443974
  fitness_mean: 1.203618851252838
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 1.1775530007507256
  distance_sd: 0.07935696697837784
  distance_min: 1.0983075999127656
  distance_max: 1.257021065298179
  fitness_mean: 1.127773567120138
course: docs/runs/incline-probe/courses/probe-cells-mu-course.yaml
course_version: 1
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
  heading_gain: 1.0
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.177664627841058
  front_femur_range: 0.39819403761227884
  front_femur_shift: 0.9607283361076298
  front_tibia_period: 1.0
  front_tibia_phase: 2.6098699543408137
  front_tibia_range: 0.03887438514513143
  front_tibia_shift: 0.8744652208395447
  middle_femur_period: 1.0
  middle_femur_phase: 5.673948153160372
  middle_femur_range: 0.7527126360625305
  middle_femur_shift: 0.34810265862487166
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.694774035454494
  middle_tibia_range: 0.2805878338842272
  middle_tibia_shift: 0.2343977775329691
  rear_femur_period: 1.0
  rear_femur_phase: 5.851114202412625
  rear_femur_range: 0.3853091638961872
  rear_femur_shift: 0.7433301588497232
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.237686937444859
  rear_tibia_range: 0.36363005005051674
  rear_tibia_shift: -0.055735750362355674
genome:
- 1.0
- 5.177664627841058
- 0.39819403761227884
- 0.9607283361076298
- 1.0
- 2.6098699543408137
- 0.03887438514513143
- 0.8744652208395447
- 1.0
- 5.673948153160372
- 0.7527126360625305
- 0.34810265862487166
- 1.0
- 1.694774035454494
- 0.2805878338842272
- 0.2343977775329691
- 1.0
- 5.851114202412625
- 0.3853091638961872
- 0.7433301588497232
- 1.0
- 1.237686937444859
- 0.36363005005051674
- -0.055735750362355674
