# pure aluminium at 300 K
name: aluminium
density: 2702.0
heat_capacity: 903.0
conductivity: 237.0
sources:
  - "Incropera, DeWitt, Bergman & Lavine, Fundamentals of Heat and Mass Transfer, 6th ed. (2007), Table A.1 (aluminum, pure, 300 K)"
