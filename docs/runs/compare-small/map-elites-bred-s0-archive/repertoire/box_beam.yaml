name: 'map-elites-bred-s0-archive: the archive''s best on box_beam (0.165 m/s through
  it)'
obstacle_class: box_beam
class_score: 0.16508670520231206
fitness: 4.674257122748511
distance: 4.908213002753522
behaviour:
  heading: 0.01186512709103774
  belly: 0.7799537037036907
course: paper
generation: 2
individual: 0
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.076358304507627
  front_femur_range: 0.5402433277539912
  front_femur_shift: 0.7426132404968171
  front_tibia_period: 1.0
  front_tibia_phase: 1.6026482744214217
  front_tibia_range: 0.44752069053511895
  front_tibia_shift: 0.026128797064862486
  middle_femur_period: 1.0
  middle_femur_phase: 5.519644392784967
  middle_femur_range: 0.5973844245761128
  middle_femur_shift: 0.9234805458682107
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.4739121672367244
  middle_tibia_range: 0.09143445377495531
  middle_tibia_shift: -0.15569921876699855
  rear_femur_period: 1.0
  rear_femur_phase: 0.45770627118793
  rear_femur_range: 0.7112719046512023
  rear_femur_shift: 0.6406855264088311
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.4957665507458529
  rear_tibia_range: 0.2067201480114714
  rear_tibia_shift: 0.2868566961542822
genome:
- 1.0
- 6.076358304507627
- 0.5402433277539912
- 0.7426132404968171
- 1.0
- 1.6026482744214217
- 0.44752069053511895
- 0.026128797064862486
- 1.0
- 5.519644392784967
- 0.5973844245761128
- 0.9234805458682107
- 1.0
- 0.4739121672367244
- 0.09143445377495531
- -0.15569921876699855
- 1.0
- 0.45770627118793
- 0.7112719046512023
- 0.6406855264088311
- 1.0
- 1.4957665507458529
- 0.2067201480114714
- 0.2868566961542822
