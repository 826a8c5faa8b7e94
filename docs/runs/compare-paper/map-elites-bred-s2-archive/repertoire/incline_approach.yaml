name: 'map-elites-bred-s2-archive: the archive''s best on incline_approach (0.116
  m/s through it)'
obstacle_class: incline_approach
class_score: 0.1156069364161849
fitness: 5.643897254726683
distance: 5.93370548366672
behaviour:
  heading: 75.67249091552401
  belly: 0.22124265323257855
course: paper
generation: 6
individual: 182
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.7303908005236215
  front_femur_range: 0.6329064656714517
  front_femur_shift: 0.8029407435611142
  front_tibia_period: 1.0
  front_tibia_phase: 1.7764098357326317
  front_tibia_range: 0.0
  front_tibia_shift: 0.13987853427064834
  middle_femur_period: 1.0
  middle_femur_phase: 6.111479008968839
  middle_femur_range: 0.6536348560754223
  middle_femur_shift: 0.49910340649614726
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.0135088020315803
  middle_tibia_range: 0.33470263651252113
  middle_tibia_shift: 0.18497981915865802
  rear_femur_period: 1.0
  rear_femur_phase: 5.864558727675752
  rear_femur_range: 0.32800826772397124
  rear_femur_shift: 0.7762269990367674
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.2973839031753889
  rear_tibia_range: 0.0953629166606658
  rear_tibia_shift: 0.6072187068959096
genome:
- 1.0
- 5.7303908005236215
- 0.6329064656714517
- 0.8029407435611142
- 1.0
- 1.7764098357326317
- 0.0
- 0.13987853427064834
- 1.0
- 6.111479008968839
- 0.6536348560754223
- 0.49910340649614726
- 1.0
- 1.0135088020315803
- 0.33470263651252113
- 0.18497981915865802
- 1.0
- 5.864558727675752
- 0.32800826772397124
- 0.7762269990367674
- 1.0
- 1.2973839031753889
- 0.0953629166606658
- 0.6072187068959096
