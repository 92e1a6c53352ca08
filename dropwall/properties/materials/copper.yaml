# pure copper at 300 K
name: copper
density: 8933.0
heat_capacity: 385.0
conductivity: 401.0
sources:
  - "Incropera, DeWitt, Bergman & Lavine, Fundamentals of Heat and Mass Transfer, 6th ed. (2007), Table A.1 (copper, pure, 300 K)"
