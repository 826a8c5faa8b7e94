name: 'map-elites-bred-s2-archive: the archive''s best on box_beam (0.177 m/s through
  it)'
obstacle_class: box_beam
class_score: 0.17739130434782596
fitness: 5.54688291144471
distance: 5.83254841321577
behaviour:
  heading: 90.0
  belly: 0.061068702290076285
course: paper
generation: 9
individual: 153
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.8534196869856933
  front_femur_range: 1.048069869113014
  front_femur_shift: 0.809322447200298
  front_tibia_period: 1.0
  front_tibia_phase: 5.398709457772505
  front_tibia_range: 0.6643650847406167
  front_tibia_shift: 0.22934810598782174
  middle_femur_period: 1.0
  middle_femur_phase: 5.708705299105295
  middle_femur_range: 0.5376341620703003
  middle_femur_shift: 0.490042068825024
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.0585826675064112
  middle_tibia_range: 1.1077629462737015
  middle_tibia_shift: -0.026408725316109827
  rear_femur_period: 1.0
  rear_femur_phase: 4.695548909395385
  rear_femur_range: 0.2875675084536502
  rear_femur_shift: 0.5992250647030986
  rear_tibia_period: 1.0
  rear_tibia_phase: 5.148330855661379
  rear_tibia_range: 0.8345512191100307
  rear_tibia_shift: 0.3238128029343128
genome:
- 1.0
- 0.8534196869856933
- 1.048069869113014
- 0.809322447200298
- 1.0
- 5.398709457772505
- 0.6643650847406167
- 0.22934810598782174
- 1.0
- 5.708705299105295
- 0.5376341620703003
- 0.490042068825024
- 1.0
- 1.0585826675064112
- 1.1077629462737015
- -0.026408725316109827
- 1.0
- 4.695548909395385
- 0.2875675084536502
- 0.5992250647030986
- 1.0
- 5.148330855661379
- 0.8345512191100307
- 0.3238128029343128
