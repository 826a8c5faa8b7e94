# Hand-tuned fast flat-surface tripod: low foot lift, quick steps.
# Tuned in this simulator: the best of a random search over feasible tripods for distance on
# `flat` in 34.8 s (python bench/tune_gaits.py flat), rounded. The paper's flat gait: 8.6 m
# in 34.8 s. Every leg uses the same genes.
name: flat_tripod
gait:
  frequency: 1.15
  coxa_amplitude: 0.57
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.26
  front_femur_range: 0.1
  front_femur_shift: 0.31
  front_tibia_period: 1.0
  front_tibia_phase: 6.05
  front_tibia_range: 0.2
  front_tibia_shift: 0.03
  middle_femur_period: 1.0
  middle_femur_phase: 0.26
  middle_femur_range: 0.1
  middle_femur_shift: 0.31
  middle_tibia_period: 1.0
  middle_tibia_phase: 6.05
  middle_tibia_range: 0.2
  middle_tibia_shift: 0.03
  rear_femur_period: 1.0
  rear_femur_phase: 0.26
  rear_femur_range: 0.1
  rear_femur_shift: 0.31
  rear_tibia_period: 1.0
  rear_tibia_phase: 6.05
  rear_tibia_range: 0.2
  rear_tibia_shift: 0.03
genome:
- 1.0
- 0.26
- 0.1
- 0.31
- 1.0
- 6.05
- 0.2
- 0.03
- 1.0
- 0.26
- 0.1
- 0.31
- 1.0
- 6.05
- 0.2
- 0.03
- 1.0
- 0.26
- 0.1
- 0.31
- 1.0
- 6.05
- 0.2
- 0.03
