# Provisional tripod: femur lifts in the coxa's forward swing, tibia reaches out in stance.
# Hand tuning in this simulator is tracked in the controller/listener issue.
name: tripod
gait:
  frequency: 1.0
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 0.0
  front_femur_range: 0.4
  front_femur_shift: 0.5
  front_tibia_period: 1.0
  front_tibia_phase: 3.14159
  front_tibia_range: 0.2
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 0.0
  middle_femur_range: 0.4
  middle_femur_shift: 0.5
  middle_tibia_period: 1.0
  middle_tibia_phase: 3.14159
  middle_tibia_range: 0.2
  middle_tibia_shift: 0.17
  rear_femur_period: 1.0
  rear_femur_phase: 0.0
  rear_femur_range: 0.4
  rear_femur_shift: 0.5
  rear_tibia_period: 1.0
  rear_tibia_phase: 3.14159
  rear_tibia_range: 0.2
  rear_tibia_shift: 0.17
