name: probe-smooth-mu-1
description: paper's incline (45 deg, smooth) after 1 m of floor (bench/incline_probe.py)
length: 3.1999999999999993
width: 3.0
wall_height: 0.3
start_x: -0.3
cell_size: 0.2
surface: wood
friction: 1.0
segments:
- kind: flat
  start: -1.0
  end: 1.0
- kind: incline
  start: 1.0
  end: 3.1999999999999993
  angle_deg: 45.0
  max_height: 0.0
