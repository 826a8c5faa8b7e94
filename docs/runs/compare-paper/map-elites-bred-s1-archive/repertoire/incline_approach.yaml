name: 'map-elites-bred-s1-archive: the archive''s best on incline_approach (0.061
  m/s through it)'
obstacle_class: incline_approach
class_score: 0.06060606060606061
fitness: 5.697733741363471
distance: 5.990830616533158
behaviour:
  heading: 42.87169655074442
  belly: 0.27251645721125256
course: paper
generation: 10
individual: 189
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0370756783235136
  front_femur_range: 0.7259830322357248
  front_femur_shift: 0.8956893343110472
  front_tibia_period: 1.0
  front_tibia_phase: 0.5786671868378956
  front_tibia_range: 0.0
  front_tibia_shift: 0.391669828939498
  middle_femur_period: 1.0
  middle_femur_phase: 0.6248547374353748
  middle_femur_range: 1.0088911586069471
  middle_femur_shift: 1.0
  middle_tibia_period: 1.0
  middle_tibia_phase: 5.761772923582078
  middle_tibia_range: 0.8456792808298292
  middle_tibia_shift: -0.1447804733930932
  rear_femur_period: 1.0
  rear_femur_phase: 4.657163783590823
  rear_femur_range: 0.22651258004737876
  rear_femur_shift: 0.6894460019879556
  rear_tibia_period: 1.0
  rear_tibia_phase: 4.881211051681455
  rear_tibia_range: 0.03942556782711441
  rear_tibia_shift: 0.4789102395323599
genome:
- 1.0
- 6.0370756783235136
- 0.7259830322357248
- 0.8956893343110472
- 1.0
- 0.5786671868378956
- 0.0
- 0.391669828939498
- 1.0
- 0.6248547374353748
- 1.0088911586069471
- 1.0
- 1.0
- 5.761772923582078
- 0.8456792808298292
- -0.1447804733930932
- 1.0
- 4.657163783590823
- 0.22651258004737876
- 0.6894460019879556
- 1.0
- 4.881211051681455
- 0.03942556782711441
- 0.4789102395323599
