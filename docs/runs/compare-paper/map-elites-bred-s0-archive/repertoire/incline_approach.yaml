name: 'map-elites-bred-s0-archive: the archive''s best on incline_approach (0.108
  m/s through it)'
obstacle_class: incline_approach
class_score: 0.10810810810810853
fitness: 5.50637737012305
distance: 5.787740709342806
behaviour:
  heading: 5.251488824349634
  belly: 0.3172685185185115
course: paper
generation: 4
individual: 0
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.878733013017197
  front_femur_range: 0.6085293332640799
  front_femur_shift: 1.0
  front_tibia_period: 1.0
  front_tibia_phase: 3.4244762793197623
  front_tibia_range: 0.3962399498897715
  front_tibia_shift: 0.405200178977263
  middle_femur_period: 1.0
  middle_femur_phase: 6.033905757436325
  middle_femur_range: 0.6766558883261852
  middle_femur_shift: 0.5017827837388376
  middle_tibia_period: 1.0
  middle_tibia_phase: 2.312284823847745
  middle_tibia_range: 0.23287574627249838
  middle_tibia_shift: 0.05218775820945809
  rear_femur_period: 1.0
  rear_femur_phase: 0.6513083850981155
  rear_femur_range: 1.0243965990391324
  rear_femur_shift: 0.5167653547710487
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.9755333540969906
  rear_tibia_range: 0.17231198596523523
  rear_tibia_shift: -0.06137501810066137
genome:
- 1.0
- 5.878733013017197
- 0.6085293332640799
- 1.0
- 1.0
- 3.4244762793197623
- 0.3962399498897715
- 0.405200178977263
- 1.0
- 6.033905757436325
- 0.6766558883261852
- 0.5017827837388376
- 1.0
- 2.312284823847745
- 0.23287574627249838
- 0.05218775820945809
- 1.0
- 0.6513083850981155
- 1.0243965990391324
- 0.5167653547710487
- 1.0
- 1.9755333540969906
- 0.17231198596523523
- -0.06137501810066137
