name: 'map-elites-bred-s0-archive: the archive''s best on dual_beam (0.165 m/s through
  it)'
obstacle_class: dual_beam
class_score: 0.16510638297872346
fitness: 5.632620900789289
distance: 5.922615527650155
behaviour:
  heading: 61.3366177238933
  belly: 0.043936853869796025
course: paper
generation: 10
individual: 171
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.413507507436974
  front_femur_range: 0.8098435319164982
  front_femur_shift: 0.06347104929277769
  front_tibia_period: 1.0
  front_tibia_phase: 1.8259775571189734
  front_tibia_range: 0.08474893671224012
  front_tibia_shift: 0.4176195943033969
  middle_femur_period: 1.0
  middle_femur_phase: 5.795384760911082
  middle_femur_range: 0.6358979007855474
  middle_femur_shift: 0.3963903683831205
  middle_tibia_period: 1.0
  middle_tibia_phase: 6.265472677214219
  middle_tibia_range: 0.4829006644070576
  middle_tibia_shift: 0.9599043861272827
  rear_femur_period: 1.0
  rear_femur_phase: 5.403887462166252
  rear_femur_range: 0.8096498955500899
  rear_femur_shift: 0.8005721353684219
  rear_tibia_period: 1.0
  rear_tibia_phase: 0.3584230675928937
  rear_tibia_range: 0.0
  rear_tibia_shift: 0.2410441128699119
genome:
- 1.0
- 5.413507507436974
- 0.8098435319164982
- 0.06347104929277769
- 1.0
- 1.8259775571189734
- 0.08474893671224012
- 0.4176195943033969
- 1.0
- 5.795384760911082
- 0.6358979007855474
- 0.3963903683831205
- 1.0
- 6.265472677214219
- 0.4829006644070576
- 0.9599043861272827
- 1.0
- 5.403887462166252
- 0.8096498955500899
- 0.8005721353684219
- 1.0
- 0.3584230675928937
- 0.0
- 0.2410441128699119
