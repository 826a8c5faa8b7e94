# The obstacle course of Vice, Sukthankar and Douglas (FLAIRS), about 8.2 m x 3 m.
# What the paper leaves open is chosen here and marked "chosen".
name: paper
description: >
  Random step field (0-3 m), a box beam, more step field, a dual box beam at
  4.75 m and 5.2 m, then a 45-degree inclined random step field up to 8.2 m.
length: 8.2          # [m] the trial ends when the base passes the top of the incline
width: 3.0           # [m] between the walls
wall_height: 0.3     # [m] chosen
start_x: -0.3        # [m] chosen: all six feet on the floor, 3 cm before the first cells (version 2; was 0)
version: 2           # the course's revision (hex_sim.course.Course.version)
cell_size: 0.2       # [m] chosen: step-field cell edge
surface: wood         # floor, steps and beams: painted plywood (friction from hex_sim.materials)
segments:
  - {kind: flat, start: -1.0, end: 0.0}                  # chosen: room behind the start
  - {kind: step_field, start: 0.0, end: 3.0, max_height: 0.076}
  - {kind: beam, at: 3.057, depth: 0.114, height: 0.114}   # right after the first field
  - {kind: step_field, start: 3.114, end: 4.693, max_height: 0.076}  # "about 1.5 m more"
  - {kind: beam, at: 4.75, depth: 0.114, height: 0.114}    # dual beam, first
  - {kind: beam, at: 5.2, depth: 0.114, height: 0.114}     # dual beam, second
  - {kind: flat, start: 5.257, end: 6.0}                 # chosen: floor up to the incline
  - {kind: incline, start: 6.0, end: 8.2, angle_deg: 45, max_height: 0.076}  # start chosen: "at 6.2 m just starting to climb"
