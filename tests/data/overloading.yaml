# A random genome that stalls a servo into Overload's Alarm Shutdown on the paper course within 5 s (robot model 2,
# course version 2; found by a seeded random search: numpy default_rng(12), candidate 98 of uniform draws over
# the paper gene space, repaired and rounded to 4 decimals, each walked 6 s on seed 0 with this gait).
name: overloading
gait:
  frequency: 1.0
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 1.1968
  front_femur_range: 1.555
  front_femur_shift: -0.5058
  front_tibia_period: 2.0
  front_tibia_phase: 5.9835
  front_tibia_range: 0.6575
  front_tibia_shift: 0.5056
  middle_femur_period: 1.0
  middle_femur_phase: 3.0649
  middle_femur_range: 1.1136
  middle_femur_shift: -0.5133
  middle_tibia_period: 1.0
  middle_tibia_phase: 4.9867
  middle_tibia_range: 0.0285
  middle_tibia_shift: 0.7732
  rear_femur_period: 2.0
  rear_femur_phase: 3.6976
  rear_femur_range: 0.8532
  rear_femur_shift: -0.9606
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.4155
  rear_tibia_range: 0.8383
  rear_tibia_shift: -0.1823
genome:
- 1.0
- 1.1968
- 1.555
- -0.5058
- 2.0
- 5.9835
- 0.6575
- 0.5056
- 1.0
- 3.0649
- 1.1136
- -0.5133
- 1.0
- 4.9867
- 0.0285
- 0.7732
- 2.0
- 3.6976
- 0.8532
- -0.9606
- 1.0
- 1.4155
- 0.8383
- -0.1823
