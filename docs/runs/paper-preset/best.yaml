name: paper-preset best (generation 1, individual 153)
result:
  fitness: 5.747481234998537
  distance: 6.039605037052209
  velocity: 0.06710672263391343
  stability: 0.19712899597876937
  instability: 0.040728204394025275
  elapsed: 90.0
  end_reason: time_limit
  detail: 90 s
course: paper
seed: 0
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.121654980144792
  front_femur_range: 0.5955917457699981
  front_femur_shift: 1.0
  front_tibia_period: 1.0
  front_tibia_phase: 1.818200979099474
  front_tibia_range: 0.3189161482905463
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 6.0
  middle_femur_range: 0.53
  middle_femur_shift: 0.6849557430956493
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.9548798086679833
  middle_tibia_range: 0.46660110817456224
  middle_tibia_shift: 0.18626758146326378
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.38340350190057676
  rear_femur_shift: 0.6290712910890459
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.96
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17213167987319714
genome:
- 1.0
- 6.121654980144792
- 0.5955917457699981
- 1.0
- 1.0
- 1.818200979099474
- 0.3189161482905463
- 0.17
- 1.0
- 6.0
- 0.53
- 0.6849557430956493
- 1.0
- 0.9548798086679833
- 0.46660110817456224
- 0.18626758146326378
- 1.0
- 6.0
- 0.38340350190057676
- 0.6290712910890459
- 1.0
- 1.96
- 0.35
- 0.17213167987319714
