name: paper-preset-2 best (generation 18, individual 89)
result:
  fitness: 5.755099737327529
  distance: 6.049379991438383
  velocity: 0.12544074632324279
  stability: 0.1637749092213215
  instability: 0.05105941409185114
  elapsed: 48.225
  end_reason: roll
  detail: roll 45.1 deg beyond 45
course: paper
seed: 0
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0
  front_femur_range: 0.4784333197541081
  front_femur_shift: 0.8155085425691517
  front_tibia_period: 2.0
  front_tibia_phase: 0.6444554204825916
  front_tibia_range: 0.4681938104757473
  front_tibia_shift: 0.2950114754883891
  middle_femur_period: 1.0
  middle_femur_phase: 6.02360359236601
  middle_femur_range: 0.5793239561381772
  middle_femur_shift: 0.5289786942469178
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.6838431846710489
  middle_tibia_range: 0.18282205550774128
  middle_tibia_shift: 0.4104051298095863
  rear_femur_period: 1.0
  rear_femur_phase: 5.5948397840414374
  rear_femur_range: 0.5815054259211473
  rear_femur_shift: 0.3790616745891391
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.3214683783462284
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.3048891135935149
genome:
- 1.0
- 6.0
- 0.4784333197541081
- 0.8155085425691517
- 2.0
- 0.6444554204825916
- 0.4681938104757473
- 0.2950114754883891
- 1.0
- 6.02360359236601
- 0.5793239561381772
- 0.5289786942469178
- 1.0
- 0.6838431846710489
- 0.18282205550774128
- 0.4104051298095863
- 1.0
- 5.5948397840414374
- 0.5815054259211473
- 0.3790616745891391
- 1.0
- 2.3214683783462284
- 0.35
- 0.3048891135935149
