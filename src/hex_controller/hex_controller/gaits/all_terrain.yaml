# Hand-tuned all-terrain seed: the evolution's starting point (PAPER.md). High femur lift
# (0.53 rad range) to clear 7.6 cm steps, slower cycle.
# Tuned in this simulator: the best of a random search over feasible tripods for distance on
# `step_field` (2 seeds, 45 s) (python bench/tune_gaits.py step_field), rounded.
name: all_terrain
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.0
  front_femur_range: 0.53
  front_femur_shift: 0.52
  front_tibia_period: 1.0
  front_tibia_phase: 1.96
  front_tibia_range: 0.35
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 6.0
  middle_femur_range: 0.53
  middle_femur_shift: 0.52
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.96
  middle_tibia_range: 0.35
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 6.0
  rear_femur_range: 0.53
  rear_femur_shift: 0.52
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.96
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17
genome:
- 1.0
- 6.0
- 0.53
- 0.52
- 1.0
- 1.96
- 0.35
- 0.17
- 1.0
- 6.0
- 0.53
- 0.52
- 1.0
- 1.96
- 0.35
- 0.17
- 1.0
- 6.0
- 0.53
- 0.52
- 1.0
- 1.96
- 0.35
- 0.17
