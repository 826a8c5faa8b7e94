name: paper-train5-s0 chosen (generation 14, individual 32), mean validation fitness
training:
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  fitness: 5.575321962497595
  distance: 5.862746681567503
validation:
  seeds:
  - 8
  - 9
  distance_mean: 5.637101200912591
  distance_sd: 0.27959152389048014
  distance_min: 5.439400138407351
  distance_max: 5.83480226341783
  fitness_mean: 5.361513291834902
test:
  seeds:
  - 5
  - 6
  - 7
  distance_mean: 5.780615074622219
  distance_sd: 0.0397058860255696
  distance_min: 5.736109694723572
  distance_max: 5.812407720291218
  fitness_mean: 5.49717084571689
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.610404473557447
  front_femur_range: 0.600998278793968
  front_femur_shift: 0.8686160898304216
  front_tibia_period: 1.0
  front_tibia_phase: 1.970542684631805
  front_tibia_range: 0.19889802660687522
  front_tibia_shift: 0.3222636508093395
  middle_femur_period: 1.0
  middle_femur_phase: 6.039429755700331
  middle_femur_range: 1.333136296866246
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.6360829568305153
  middle_tibia_range: 0.35871665880392867
  middle_tibia_shift: -0.0021401621981563534
  rear_femur_period: 1.0
  rear_femur_phase: 5.561648213410454
  rear_femur_range: 0.9518586198944908
  rear_femur_shift: 0.6224022179736619
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.365377652587978
  rear_tibia_range: 0.13884576060491557
  rear_tibia_shift: 0.639464766094738
genome:
- 1.0
- 5.610404473557447
- 0.600998278793968
- 0.8686160898304216
- 1.0
- 1.970542684631805
- 0.19889802660687522
- 0.3222636508093395
- 1.0
- 6.039429755700331
- 1.333136296866246
- 0.52
- 1.0
- 1.6360829568305153
- 0.35871665880392867
- -0.0021401621981563534
- 1.0
- 5.561648213410454
- 0.9518586198944908
- 0.6224022179736619
- 1.0
- 2.365377652587978
- 0.13884576060491557
- 0.639464766094738
