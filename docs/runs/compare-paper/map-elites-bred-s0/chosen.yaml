name: map-elites-bred-s0 chosen (generation 5, individual 19), mean validation fitness
training:
  seeds:
  - 0
  fitness: 5.787497465404852
  distance: 6.084296971476065
validation:
  seeds:
  - 4
  - 5
  distance_mean: 5.116651857475302
  distance_sd: 0.9198593934935899
  distance_min: 4.46621304259784
  distance_max: 5.767090672352764
  fitness_mean: 4.868075494203558
test:
  seeds:
  - 1
  - 2
  - 3
  distance_mean: 3.8715243858879624
  distance_sd: 0.5433987825923208
  distance_min: 3.3380099085647084
  distance_max: 4.424295546916469
  fitness_mean: 3.684627499714118
course: paper
gait:
  frequency: 0.8
  coxa_amplitude: 0.5
genes:
  front_femur_period: 1.0
  front_femur_phase: 6.092130863311575
  front_femur_range: 0.6311373965139601
  front_femur_shift: 0.7085064338259145
  front_tibia_period: 1.0
  front_tibia_phase: 2.468140459795568
  front_tibia_range: 0.3337709820796862
  front_tibia_shift: 0.5302387990115516
  middle_femur_period: 1.0
  middle_femur_phase: 5.5688375196892075
  middle_femur_range: 0.6358979007855474
  middle_femur_shift: 0.35879204561438205
  middle_tibia_period: 1.0
  middle_tibia_phase: 6.170916485459531
  middle_tibia_range: 0.5721073708972256
  middle_tibia_shift: 1.0
  rear_femur_period: 1.0
  rear_femur_phase: 5.001915263957719
  rear_femur_range: 0.8096498955500899
  rear_femur_shift: 0.8005721353684219
  rear_tibia_period: 1.0
  rear_tibia_phase: 1.3619565170983694
  rear_tibia_range: 0.7171152768643991
  rear_tibia_shift: 0.11077482775090303
genome:
- 1.0
- 6.092130863311575
- 0.6311373965139601
- 0.7085064338259145
- 1.0
- 2.468140459795568
- 0.3337709820796862
- 0.5302387990115516
- 1.0
- 5.5688375196892075
- 0.6358979007855474
- 0.35879204561438205
- 1.0
- 6.170916485459531
- 0.5721073708972256
- 1.0
- 1.0
- 5.001915263957719
- 0.8096498955500899
- 0.8005721353684219
- 1.0
- 1.3619565170983694
- 0.7171152768643991
- 0.11077482775090303
