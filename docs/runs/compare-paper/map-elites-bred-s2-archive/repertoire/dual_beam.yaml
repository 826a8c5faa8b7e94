name: 'map-elites-bred-s2-archive: the archive''s best on dual_beam (0.172 m/s through
  it)'
obstacle_class: dual_beam
class_score: 0.17244444444444454
fitness: 5.520457461878626
distance: 5.804330623483341
behaviour:
  heading: 74.63020102477762
  belly: 0.04429678848283491
course: paper
generation: 0
individual: 95
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.5832874162024887
  front_femur_range: 0.5447850387915295
  front_femur_shift: 0.8852501987019015
  front_tibia_period: 1.0
  front_tibia_phase: 2.103219958557866
  front_tibia_range: 0.41451079996569473
  front_tibia_shift: 0.3339538638276749
  middle_femur_period: 1.0
  middle_femur_phase: 6.094762338078129
  middle_femur_range: 0.5491477576211244
  middle_femur_shift: 0.5362605813684329
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.8708104940652055
  middle_tibia_range: 0.4408236985069
  middle_tibia_shift: 0.23826580089693938
  rear_femur_period: 1.0
  rear_femur_phase: 0.11499136003097456
  rear_femur_range: 0.7132438024571587
  rear_femur_shift: 0.2870405158742675
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.8974892841198727
  rear_tibia_range: 0.5243381596048636
  rear_tibia_shift: 0.2892347158768471
genome:
- 1.0
- 0.5832874162024887
- 0.5447850387915295
- 0.8852501987019015
- 1.0
- 2.103219958557866
- 0.41451079996569473
- 0.3339538638276749
- 1.0
- 6.094762338078129
- 0.5491477576211244
- 0.5362605813684329
- 1.0
- 0.8708104940652055
- 0.4408236985069
- 0.23826580089693938
- 1.0
- 0.11499136003097456
- 0.7132438024571587
- 0.2870405158742675
- 1.0
- 2.8974892841198727
- 0.5243381596048636
- 0.2892347158768471
