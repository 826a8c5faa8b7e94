# PhantomX Mark II: joint -> AX-12A id, offset [rad] at the servo's centre (150 deg), direction (+1/-1).
# Ids follow the Interbotix PhantomX numbering (1 RF coxa, 2 LF coxa, 3 RF femur, ...).
# Directions assume right-side servos mirrored against left-side ones. CHECK ON YOUR ROBOT
# before enabling torque: command one joint a small +angle and see that it moves as
# docs/interfaces.md says (coxa +: foot forward, femur +: knee up, tibia +: foot out).
joints:
  j_c1_lf: {id: 2, offset: 0.0, direction: 1}
  j_thigh_lf: {id: 4, offset: 0.0, direction: 1}
  j_tibia_lf: {id: 6, offset: 0.0, direction: 1}
  j_c1_lm: {id: 14, offset: 0.0, direction: 1}
  j_thigh_lm: {id: 16, offset: 0.0, direction: 1}
  j_tibia_lm: {id: 18, offset: 0.0, direction: 1}
  j_c1_lr: {id: 8, offset: 0.0, direction: 1}
  j_thigh_lr: {id: 10, offset: 0.0, direction: 1}
  j_tibia_lr: {id: 12, offset: 0.0, direction: 1}
  j_c1_rf: {id: 1, offset: 0.0, direction: -1}
  j_thigh_rf: {id: 3, offset: 0.0, direction: -1}
  j_tibia_rf: {id: 5, offset: 0.0, direction: -1}
  j_c1_rm: {id: 13, offset: 0.0, direction: -1}
  j_thigh_rm: {id: 15, offset: 0.0, direction: -1}
  j_tibia_rm: {id: 17, offset: 0.0, direction: -1}
  j_c1_rr: {id: 7, offset: 0.0, direction: -1}
  j_thigh_rr: {id: 9, offset: 0.0, direction: -1}
  j_tibia_rr: {id: 11, offset: 0.0, direction: -1}
