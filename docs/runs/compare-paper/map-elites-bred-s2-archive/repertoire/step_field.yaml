name: 'map-elites-bred-s2-archive: the archive''s best on step_field (0.233 m/s through
  it)'
obstacle_class: step_field
class_score: 0.23302798982188294
fitness: 5.643835650920659
distance: 5.933905554468919
behaviour:
  heading: 78.30124952621878
  belly: 0.14744842562432148
course: paper
generation: 6
individual: 69
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.27024681085300684
  front_femur_range: 0.6543593216067374
  front_femur_shift: 0.6897248404494287
  front_tibia_period: 1.0
  front_tibia_phase: 1.0956592298243457
  front_tibia_range: 0.125135372620063
  front_tibia_shift: 0.2981091187559828
  middle_femur_period: 1.0
  middle_femur_phase: 0.7087791595236145
  middle_femur_range: 0.8222747054233858
  middle_femur_shift: 0.4302619266882606
  middle_tibia_period: 1.0
  middle_tibia_phase: 5.529472786434446
  middle_tibia_range: 0.4569047984505084
  middle_tibia_shift: 0.2597175641549341
  rear_femur_period: 1.0
  rear_femur_phase: 5.2534290936055985
  rear_femur_range: 0.8497582943243922
  rear_femur_shift: 0.9486134403862114
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.8335222040028498
  rear_tibia_range: 0.6038150230905157
  rear_tibia_shift: -0.20327919018053076
genome:
- 1.0
- 0.27024681085300684
- 0.6543593216067374
- 0.6897248404494287
- 1.0
- 1.0956592298243457
- 0.125135372620063
- 0.2981091187559828
- 1.0
- 0.7087791595236145
- 0.8222747054233858
- 0.4302619266882606
- 1.0
- 5.529472786434446
- 0.4569047984505084
- 0.2597175641549341
- 1.0
- 5.2534290936055985
- 0.8497582943243922
- 0.9486134403862114
- 1.0
- 1.8335222040028498
- 0.6038150230905157
- -0.20327919018053076
