name: paper-train5-s1 best (generation 6, individual 32)
result:
  fitness: 5.6168719780234015
  distance: 5.904923136862168
  velocity: 0.10352801016443247
  stability: 0.14389996008682612
  instability: 0.060037697398300074
  elapsed: 68.825
  non_foot_load_share: 0.1153920265633674
  body_contact_time: 1.869999999999998
  peak_servo_temperature: 56.82499010950967
  heading: 0.09828533169563806
  end_reason: time_limit
  detail: mean fitness over 5 seeds; other figures their mean
  hottest_servo: j_thigh_rr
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
  front_femur_phase: 5.809150040371453
  front_femur_range: 0.8949892384676295
  front_femur_shift: 0.8008738854249777
  front_tibia_period: 1.0
  front_tibia_phase: 3.0787446205441293
  front_tibia_range: 0.6320668389937413
  front_tibia_shift: 0.3422363159302244
  middle_femur_period: 1.0
  middle_femur_phase: 6.023894391271273
  middle_femur_range: 0.7519246482082392
  middle_femur_shift: 0.3667223454392145
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.887273013380982
  middle_tibia_range: 0.5648241991337782
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 0.16102625517650182
  rear_femur_range: 0.5711924852642278
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.96
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17
genome:
- 1.0
- 5.809150040371453
- 0.8949892384676295
- 0.8008738854249777
- 1.0
- 3.0787446205441293
- 0.6320668389937413
- 0.3422363159302244
- 1.0
- 6.023894391271273
- 0.7519246482082392
- 0.3667223454392145
- 1.0
- 0.887273013380982
- 0.5648241991337782
- 0.17
- 1.0
- 0.16102625517650182
- 0.5711924852642278
- 0.52
- 1.0
- 1.96
- 0.35
- 0.17
