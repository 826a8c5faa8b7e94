name: map-elites-bred-s1 chosen (generation 6, individual 69), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.747330248220771
  distance: 6.043846800676993
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.893895068011455
  distance_sd: 0.03324084624492883
  distance_min: 5.870390240219287
  distance_max: 5.917399895803624
  fitness_mean: 5.6045916480452185
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 4.170462465751844
  distance_sd: 1.518928117658341
  distance_min: 2.705124349143341
  distance_max: 5.737835531248941
  fitness_mean: 3.96768448528393
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 5.681589165892537
  front_femur_range: 0.8175161905948162
  front_femur_shift: 0.8956893343110472
  front_tibia_period: 1.0
  front_tibia_phase: 0.5786671868378956
  front_tibia_range: 0.0
  front_tibia_shift: 0.10880395524224279
  middle_femur_period: 1.0
  middle_femur_phase: 0.6487491287066476
  middle_femur_range: 1.2778712160732342
  middle_femur_shift: 1.0
  middle_tibia_period: 1.0
  middle_tibia_phase: 5.917740509774837
  middle_tibia_range: 0.9479751701711221
  middle_tibia_shift: 0.22299113382522945
  rear_femur_period: 1.0
  rear_femur_phase: 4.657163783590823
  rear_femur_range: 0.5038301827357521
  rear_femur_shift: 0.6894460019879556
  rear_tibia_period: 1.0
  rear_tibia_phase: 4.881211051681455
  rear_tibia_range: 0.03942556782711441
  rear_tibia_shift: 0.6865291565189966
genome:
- 1.0
- 5.681589165892537
- 0.8175161905948162
- 0.8956893343110472
- 1.0
- 0.5786671868378956
- 0.0
- 0.10880395524224279
- 1.0
- 0.6487491287066476
- 1.2778712160732342
- 1.0
- 1.0
- 5.917740509774837
- 0.9479751701711221
- 0.22299113382522945
- 1.0
- 4.657163783590823
- 0.5038301827357521
- 0.6894460019879556
- 1.0
- 4.881211051681455
- 0.03942556782711441
- 0.6865291565189966
