name: cmaes-s2 chosen (generation 18, individual 149), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.738030431605892
  distance: 6.034009780793146
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.898678194334652
  distance_sd: 0.002955965170651835
  distance_min: 5.896588011317532
  distance_max: 5.9007683773517705
  fitness_mean: 5.609265795781299
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.872421271948249
  distance_sd: 1.8517410162975663
  distance_min: 2.734531443297784
  distance_max: 5.973226849377141
  fitness_mean: 4.634825239107113
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.01061737963353
  front_femur_range: 1.6254072105416522
  front_femur_shift: 0.9084848568750807
  front_tibia_period: 1.0
  front_tibia_phase: 0.480224528345475
  front_tibia_range: 0.20586490274738578
  front_tibia_shift: 0.2913399364363918
  middle_femur_period: 1.0
  middle_femur_phase: 0.145189856060773
  middle_femur_range: 1.3232369091513494
  middle_femur_shift: 0.9999941759660178
  middle_tibia_period: 1.0
  middle_tibia_phase: 6.113180431600737
  middle_tibia_range: 0.0933909924689475
  middle_tibia_shift: 0.13458778508122604
  rear_femur_period: 1.0
  rear_femur_phase: 5.256859378067812
  rear_femur_range: 0.9057885231237781
  rear_femur_shift: 0.9168020875160325
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.4542949214267817
  rear_tibia_range: 0.21264160778574326
  rear_tibia_shift: 0.27587639271691367
genome:
- 1.0
- 6.01061737963353
- 1.6254072105416522
- 0.9084848568750807
- 1.0
- 0.480224528345475
- 0.20586490274738578
- 0.2913399364363918
- 1.0
- 0.145189856060773
- 1.3232369091513494
- 0.9999941759660178
- 1.0
- 6.113180431600737
- 0.0933909924689475
- 0.13458778508122604
- 1.0
- 5.256859378067812
- 0.9057885231237781
- 0.9168020875160325
- 1.0
- 1.4542949214267817
- 0.21264160778574326
- 0.27587639271691367
