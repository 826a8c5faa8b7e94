name: 'map-elites-bred-s1-archive: the archive''s best on step_field (0.219 m/s through
  it)'
obstacle_class: step_field
class_score: 0.21935329341317364
fitness: 5.525144857719616
distance: 5.807465772381223
behaviour:
  heading: 90.0
  belly: 0.12168933428775974
course: paper
generation: 7
individual: 43
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.710444388505335
  front_femur_range: 0.8178343681158208
  front_femur_shift: 0.6559147193217167
  front_tibia_period: 1.0
  front_tibia_phase: 1.5121940754671177
  front_tibia_range: 0.27156721584246873
  front_tibia_shift: 0.344846058024191
  middle_femur_period: 1.0
  middle_femur_phase: 0.5745458474506411
  middle_femur_range: 1.0905373591894043
  middle_femur_shift: 0.8525731677344612
  middle_tibia_period: 1.0
  middle_tibia_phase: 0.29773272206600776
  middle_tibia_range: 0.7397680214234281
  middle_tibia_shift: 0.27594379974040284
  rear_femur_period: 1.0
  rear_femur_phase: 0.6807919500006461
  rear_femur_range: 1.0248005386397887
  rear_femur_shift: 1.0
  rear_tibia_period: 1.0
  rear_tibia_phase: 2.829624898974669
  rear_tibia_range: 0.4017672961934865
  rear_tibia_shift: -0.015318637356385723
genome:
- 1.0
- 5.710444388505335
- 0.8178343681158208
- 0.6559147193217167
- 1.0
- 1.5121940754671177
- 0.27156721584246873
- 0.344846058024191
- 1.0
- 0.5745458474506411
- 1.0905373591894043
- 0.8525731677344612
- 1.0
- 0.29773272206600776
- 0.7397680214234281
- 0.27594379974040284
- 1.0
- 0.6807919500006461
- 1.0248005386397887
- 1.0
- 1.0
- 2.829624898974669
- 0.4017672961934865
- -0.015318637356385723
