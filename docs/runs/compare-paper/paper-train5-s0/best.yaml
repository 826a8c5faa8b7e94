name: paper-train5-s0 best (generation 7, individual 28)
result:
  fitness: 5.592070468528041
  distance: 5.879868322911237
  velocity: 0.1166677480592819
  stability: 0.12391123524732313
  instability: 0.07159725854740256
  elapsed: 54.6
  non_foot_load_share: 0.23934693408887395
  body_contact_time: 5.70166666666668
  peak_servo_temperature: 55.60304763534375
  heading: 0.9329726974725677
  end_reason: backwards
  detail: mean fitness over 5 seeds; other figures their mean
  hottest_servo: j_thigh_rm
course: paper
seed: 0
training_seeds:
- 0
- 1
- 2
- 3
- 4
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.610404473557447
  front_femur_range: 0.600998278793968
  front_femur_shift: 0.8686160898304216
  front_tibia_period: 1.0
  front_tibia_phase: 2.535362194503936
  front_tibia_range: 0.19889802660687522
  front_tibia_shift: 0.3222636508093395
  middle_femur_period: 1.0
  middle_femur_phase: 5.56118749359535
  middle_femur_range: 1.0882221859040309
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.6360829568305153
  middle_tibia_range: 0.25414854409882137
  middle_tibia_shift: -0.0021401621981563534
  rear_femur_period: 1.0
  rear_femur_phase: 5.561648213410454
  rear_femur_range: 0.9518586198944908
  rear_femur_shift: 0.6224022179736619
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.365377652587978
  rear_tibia_range: 0.367343681081731
  rear_tibia_shift: 0.45859828202291164
genome:
- 1.0
- 5.610404473557447
- 0.600998278793968
- 0.8686160898304216
- 1.0
- 2.535362194503936
- 0.19889802660687522
- 0.3222636508093395
- 1.0
- 5.56118749359535
- 1.0882221859040309
- 0.52
- 1.0
- 1.6360829568305153
- 0.25414854409882137
- -0.0021401621981563534
- 1.0
- 5.561648213410454
- 0.9518586198944908
- 0.6224022179736619
- 1.0
- 2.365377652587978
- 0.367343681081731
- 0.45859828202291164
