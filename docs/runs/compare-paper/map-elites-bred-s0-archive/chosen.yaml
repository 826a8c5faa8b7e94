name: map-elites-bred-s0-archive chosen (generation 7, individual 118), mean validation
  fitness
training:
  seeds:
  - 0
  fitness: 5.677526591292794
  distance: 5.969218335122716
validation:
  seeds:
  - 4
  - 5
  distance_mean: 4.79078921546315
  distance_sd: 0.5019270357141095
  distance_min: 4.435873204848841
  distance_max: 5.145705226077459
  fitness_mean: 4.555576832971635
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 3.248184207187419
  distance_sd: 0.9260116692969098
  distance_min: 2.198088339006678
  distance_max: 3.9477933408507506
  fitness_mean: 3.09098639362662
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.012306456839663
  front_femur_range: 0.9061256610120267
  front_femur_shift: 0.9572863830615395
  front_tibia_period: 1.0
  front_tibia_phase: 4.530830301041068
  front_tibia_range: 0.3602241587640964
  front_tibia_shift: 0.3557767384994701
  middle_femur_period: 1.0
  middle_femur_phase: 5.01239347601959
  middle_femur_range: 0.966880028757495
  middle_femur_shift: 0.5760238222002212
  middle_tibia_period: 1.0
  middle_tibia_phase: 2.43566464594976
  middle_tibia_range: 0.19298330009657605
  middle_tibia_shift: 0.2805566222199112
  rear_femur_period: 1.0
  rear_femur_phase: 5.885279357993538
  rear_femur_range: 0.7159891901851045
  rear_femur_shift: 0.9945194307206355
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.1771688869984962
  rear_tibia_range: 0.4640900860495705
  rear_tibia_shift: 0.6370882621039966
genome:
- 1.0
- 6.012306456839663
- 0.9061256610120267
- 0.9572863830615395
- 1.0
- 4.530830301041068
- 0.3602241587640964
- 0.3557767384994701
- 1.0
- 5.01239347601959
- 0.966880028757495
- 0.5760238222002212
- 1.0
- 2.43566464594976
- 0.19298330009657605
- 0.2805566222199112
- 1.0
- 5.885279357993538
- 0.7159891901851045
- 0.9945194307206355
- 1.0
- 1.1771688869984962
- 0.4640900860495705
- 0.6370882621039966
