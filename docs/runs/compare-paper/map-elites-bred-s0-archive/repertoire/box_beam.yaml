name: 'map-elites-bred-s0-archive: the archive''s best on box_beam (0.201 m/s through
  it)'
obstacle_class: box_beam
class_score: 0.2011267605633801
fitness: 5.5955334781298705
distance: 5.882874255678524
behaviour:
  heading: 90.0
  belly: 0.18470188839380483
course: paper
generation: 0
individual: 43
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.092130863311575
  front_femur_range: 0.6311373965139601
  front_femur_shift: 0.3375800475347579
  front_tibia_period: 1.0
  front_tibia_phase: 2.0689315771486876
  front_tibia_range: 0.13889173797953855
  front_tibia_shift: 0.48068257338802445
  middle_femur_period: 1.0
  middle_femur_phase: 5.459692089241237
  middle_femur_range: 0.4302727499357562
  middle_femur_shift: 0.6741560467495136
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.804070709032032
  middle_tibia_range: 0.5283099591081235
  middle_tibia_shift: 0.17175628459315462
  rear_femur_period: 1.0
  rear_femur_phase: 6.224603217609513
  rear_femur_range: 0.5624687231951122
  rear_femur_shift: 1.0
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.3619565170983694
  rear_tibia_range: 0.3889636565267721
  rear_tibia_shift: 0.3971509806042133
genome:
- 1.0
- 6.092130863311575
- 0.6311373965139601
- 0.3375800475347579
- 1.0
- 2.0689315771486876
- 0.13889173797953855
- 0.48068257338802445
- 1.0
- 5.459692089241237
- 0.4302727499357562
- 0.6741560467495136
- 1.0
- 0.804070709032032
- 0.5283099591081235
- 0.17175628459315462
- 1.0
- 6.224603217609513
- 0.5624687231951122
- 1.0
- 1.0
- 1.3619565170983694
- 0.3889636565267721
- 0.3971509806042133
