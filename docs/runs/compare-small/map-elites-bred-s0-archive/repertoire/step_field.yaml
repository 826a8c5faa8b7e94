name: 'map-elites-bred-s0-archive: the archive''s best on step_field (0.222 m/s through
  it)'
obstacle_class: step_field
class_score: 0.22228155339805822
fitness: 5.551860265296213
distance: 5.83670485204756
behaviour:
  heading: 86.75680041253979
  belly: 0.12593632958801496
course: paper
generation: 0
individual: 21
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.187449562840808
  front_femur_range: 0.5283239804567041
  front_femur_shift: 0.6082401189430979
  front_tibia_period: 1.0
  front_tibia_phase: 1.514858163475998
  front_tibia_range: 0.3006319863875976
  front_tibia_shift: 0.1985827299333638
  middle_femur_period: 1.0
  middle_femur_phase: 5.9161499128178505
  middle_femur_range: 0.7506381994009389
  middle_femur_shift: 0.3264360270615889
  middle_tibia_period: 1.0
  middle_tibia_phase: 3.1408268979097063
  middle_tibia_range: 0.058715295546067185
  middle_tibia_shift: 0.14179546697739553
  rear_femur_period: 1.0
  rear_femur_phase: 5.521930596232185
  rear_femur_range: 0.4040163143735961
  rear_femur_shift: 0.47251686065309073
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.6387194736063884
  rear_tibia_range: 0.6605379479754198
  rear_tibia_shift: 0.22799480046770637
genome:
- 1.0
- 6.187449562840808
- 0.5283239804567041
- 0.6082401189430979
- 1.0
- 1.514858163475998
- 0.3006319863875976
- 0.1985827299333638
- 1.0
- 5.9161499128178505
- 0.7506381994009389
- 0.3264360270615889
- 1.0
- 3.1408268979097063
- 0.058715295546067185
- 0.14179546697739553
- 1.0
- 5.521930596232185
- 0.4040163143735961
- 0.47251686065309073
- 1.0
- 1.6387194736063884
- 0.6605379479754198
- 0.22799480046770637
