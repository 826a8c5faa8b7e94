name: paper-ea-s0 chosen (generation 4, individual 3), mean validation fitness
training:
  seeds:
  - 0
  fitness: 1.2330857109087014
  distance: 1.2875446484335755
validation:
  seeds:
  - 4
  - 5
  distance_mean: 1.2428006682623767
  distance_sd: 0.02964393045551822
  distance_min: 1.2218392440162573
  distance_max: 1.263762092508496
  fitness_mean: 1.1903219678592312
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 1.2201655363945827
  distance_sd: 0.019909161809089818
  distance_min: 1.2001635126301862
  distance_max: 1.2399805183163168
  fitness_mean: 1.167627626736544
course: docs/runs/incline-probe/courses/probe-cells-mu-course.yaml
course_version: 1
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
  heading_gain: 1.0
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.119844899692655
  front_femur_range: 0.6549340959548645
  front_femur_shift: 1.0
  front_tibia_period: 1.0
  front_tibia_phase: 0.8132945483921832
  front_tibia_range: 0.35
  front_tibia_shift: 0.17
  middle_femur_period: 1.0
  middle_femur_phase: 5.790653956440244
  middle_femur_range: 0.5531897281525731
  middle_femur_shift: 0.6084176967745942
  middle_tibia_period: 1.0
  middle_tibia_phase: 1.96
  middle_tibia_range: 0.5862236838589492
  middle_tibia_shift: 0.10591034856077651
  rear_femur_period: 1.0
  rear_femur_phase: 5.575015207920467
  rear_femur_range: 0.5572710785777036
  rear_femur_shift: 0.5471865204610861
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.7039917018526891
  rear_tibia_range: 0.35
  rear_tibia_shift: 0.17
genome:
- 1.0
- 6.119844899692655
- 0.6549340959548645
- 1.0
- 1.0
- 0.8132945483921832
- 0.35
- 0.17
- 1.0
- 5.790653956440244
- 0.5531897281525731
- 0.6084176967745942
- 1.0
- 1.96
- 0.5862236838589492
- 0.10591034856077651
- 1.0
- 5.575015207920467
- 0.5572710785777036
- 0.5471865204610861
- 1.0
- 1.7039917018526891
- 0.35
- 0.17
