# The paper's random step field alone, long enough for any 90 s trial.
name: step_field
description: Random step field (cells 0-7.6 cm high) from 0 m to 9 m.
length: 9.0          # [m]
width: 3.0           # [m]
wall_height: 0.3     # [m]
start_x: -0.3        # [m] all six feet on the floor, 3 cm before the first cells (version 2; was 0)
version: 2           # the course's revision (hex_sim.course.Course.version)
cell_size: 0.2       # [m]
surface: wood         # floor, steps and beams: painted plywood (friction from hex_sim.materials)
segments:
  - {kind: flat, start: -1.0, end: 0.0}
  - {kind: step_field, start: 0.0, end: 9.0, max_height: 0.076}
